// In-plane elastic moduli of the 3D spring networks (`spring/linear` with E, h: Van Gelder's
// stiffnesses, docs/method/structure.md (S.3a)–(S.3b); `spring/wlc-pow`, (S.35)–(S.38)), measured
// on an equilateral triangular lattice under homogeneous strain. Van Gelder's k_e is a sum over the
// edge's triangles, so the energy is a sum of identical per-triangle terms and W = energy / area
// holds exactly for any patch; the homogeneous strain is also the relaxed one because this lattice
// has one node per cell (on an irregular mesh such as an icosphere it is not, and the moduli differ
// by a few %). Small strain ε of an edge of direction t stretches it by tᵀεt; the three directions
// 60° apart satisfy Σ t_i t_j t_k t_l = 3/8 (δ_ij δ_kl + δ_ik δ_jl + δ_il δ_jk), so with k_e =
// (√3/2) E h (ν = 0) the energy density is W = λ/2 (tr ε)² + μ ε:ε with λ = μ = 3 E h / 8: a 2D
// Young's modulus E h, Poisson ratio 1/3, shear modulus G_s = 3 E h / 8 and area modulus K_s = λ +
// μ = 3 E h / 4 (the moduli a capsule's capillary number needs).
#include "meshes.hpp"
#include "velum/structure/membrane.hpp"
#include "velum/structure/terms.hpp"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <memory>
#include <vector>

namespace velum::structure {
namespace {

struct Lattice {
  std::shared_ptr<const mesh::Topology<3>> topo;
  std::vector<Vec3> x;
  double area = 0.0;
};

// nx × ny rhombic patch of equilateral triangles of side a (2 nx ny triangles).
Lattice lattice(int nx, int ny, double a) {
  auto m = testing::equilateral_patch(nx, ny, a);
  return {m.topo, m.x, 2.0 * nx * ny * (std::sqrt(3.0) / 4.0) * a * a};
}

// Energy density of the lattice under x -> (I + ε) x, ε = [[exx, exy], [exy, eyy]].
double density(const Lattice& l, const ForceTerm<3>& term, double exx, double eyy, double exy) {
  std::vector<Vec3> y = l.x;
  for (auto& p : y) {
    const double px = p[0], py = p[1];
    p[0] = px + exx * px + exy * py;
    p[1] = py + exy * px + eyy * py;
  }
  return term.energy(y) / l.area;
}
} // namespace

TEST(LatticeModuli, VanGelderSpringsGiveYoungsModulusEhPoissonOneThirdOnAnEquilateralLattice) {
  const Lattice l = lattice(7, 5, 0.3);
  Membrane<3> rest(l.topo, l.x);
  const double E = 40.0, h = 0.05, Eh = E * h;
  const auto springs = make_term<3>("spring/linear", rest, {{"E", E}, {"h", h}});
  const double mu = 3.0 * Eh / 8.0, lambda = 3.0 * Eh / 8.0;
  const double e = 1e-5; // strains small enough that the geometric nonlinearity is O(1e-5)
  // Pure shear (tr ε = 0, ε:ε = 2 e²): W = 2 μ e².
  EXPECT_NEAR(density(l, *springs, 0.0, 0.0, e) / (2.0 * mu * e * e), 1.0, 1e-4);
  EXPECT_NEAR(density(l, *springs, e, -e, 0.0) / (2.0 * mu * e * e), 1.0, 1e-4);
  // Isotropic dilation (tr ε = 2e): W = 2 (λ + μ) e², the area modulus K_s = λ + μ = 3Eh/4.
  EXPECT_NEAR(density(l, *springs, e, e, 0.0) / (2.0 * (lambda + mu) * e * e), 1.0, 1e-4);
  // Uniaxial stress: the lateral strain that minimises W is −ν e with ν = 1/3, and there
  // W = Eh e²/2 (Young's modulus E h). Scan the lateral strain around −e/3.
  double best = 1e300, best_ey = 0.0;
  for (int k = -50; k <= 50; ++k) {
    const double ey = -e / 3.0 + k * e * 1e-3;
    const double w = density(l, *springs, e, ey, 0.0);
    if (w < best) {
      best = w;
      best_ey = ey;
    }
  }
  EXPECT_NEAR(best_ey / e, -1.0 / 3.0, 2e-3);
  EXPECT_NEAR(best / (0.5 * Eh * e * e), 1.0, 1e-4);
}

TEST(LatticeModuli, ThePoissonKeyScalesTheLatticeButItsPoissonRatioStaysOneThird) {
  // (S.3b) with ν > 0 stiffens every equilateral edge alike: the lattice stays a central-force
  // network (Poisson ratio 1/3 whatever ν), with Young's modulus E h [1/(1+ν) + 2ν/(3(1−ν²))],
  // which is E h only at ν = 1/3.
  const Lattice l = lattice(6, 6, 0.25);
  Membrane<3> rest(l.topo, l.x);
  const double E = 10.0, h = 0.1, Eh = E * h, e = 1e-5;
  for (double nu : {0.2, 1.0 / 3.0, 0.45}) {
    const auto springs = make_term<3>("spring/linear", rest, {{"E", E}, {"h", h}, {"nu", nu}});
    const double Y = Eh * (1.0 / (1.0 + nu) + 2.0 * nu / (3.0 * (1.0 - nu * nu)));
    const double mu = 3.0 * Y / 8.0;
    EXPECT_NEAR(density(l, *springs, 0.0, 0.0, e) / (2.0 * mu * e * e), 1.0, 1e-4) << nu;
    EXPECT_NEAR(density(l, *springs, e, e, 0.0) / (2.0 * (2.0 * mu) * e * e), 1.0, 1e-4) << nu;
  }
}

} // namespace velum::structure

namespace velum::structure {
namespace {
// Fedosov, Caswell & Karniadakis (2010), as the Mirheo group's parameter tools write it
// (wlc_to_shear_modulus): a spring force-free at l0 has k_p = ks l0^(m+1) (6 l_m² − 9 l_m l0 +
// 4 l0²)/(4 l_m³ − 8 l0 l_m² + 4 l0² l_m), l_m = l0/x0, and the network's linear shear modulus
// μ0 = √3 ks/(4 l0) [x0/(2(1−x0)³) − 1/(4(1−x0)²) + 1/4] + √3 k_p (m+1)/(4 l0^(m+1)); written
// here independently of the code's (S.36)–(S.37).
double fedosov_mu0(double ks, double l0, double x0, double m) {
  const double lm = l0 / x0;
  const double kp = ks * std::pow(l0, m + 1.0) * (6.0 * lm * lm - 9.0 * lm * l0 + 4.0 * l0 * l0) /
                    (4.0 * lm * lm * lm - 8.0 * l0 * lm * lm + 4.0 * l0 * l0 * lm);
  const double r = 1.0 - x0;
  return std::sqrt(3.0) * ks / (4.0 * l0) * (x0 / (2.0 * r * r * r) - 1.0 / (4.0 * r * r) + 0.25) +
         std::sqrt(3.0) * kp * (m + 1.0) / (4.0 * std::pow(l0, m + 1.0));
}
} // namespace

TEST(LatticeModuli, WlcPowSpringsGiveFedosovsShearModulusAndAreaModulusTwiceIt) {
  // Force-free springs: the network is a central-force lattice of stiffness U''(l0), so μ =
  // (√3/4) U''(l0) (Fedosov's μ0) and K = 2 μ (Poisson ratio 1/3) at small strain.
  const double a = 0.3;
  const Lattice l = lattice(7, 5, a);
  Membrane<3> rest(l.topo, l.x);
  const double e = 1e-5;
  for (double x0 : {1.0 / 2.2, 0.3, 0.6})
    for (double m : {2.0, 1.0, 3.5}) {
      SCOPED_TRACE(fmt::format("x0 {}, m {}", x0, m));
      const double ks = 0.7;
      const auto t = make_term<3>("spring/wlc-pow", rest, {{"ks", ks}, {"x0", x0}, {"m", m}});
      const double mu = fedosov_mu0(ks, a, x0, m);
      EXPECT_NEAR(density(l, *t, 0.0, 0.0, e) / (2.0 * mu * e * e), 1.0, 1e-4);
      EXPECT_NEAR(density(l, *t, e, -e, 0.0) / (2.0 * mu * e * e), 1.0, 1e-4);
      EXPECT_NEAR(density(l, *t, e, e, 0.0) / (2.0 * (2.0 * mu) * e * e), 1.0, 1e-4);
      // mu0 given: ks from (S.38), the lattice's shear modulus is mu0.
      const double mu0 = 6.3;
      const auto g = make_term<3>("spring/wlc-pow", rest, {{"mu0", mu0}, {"x0", x0}, {"m", m}});
      EXPECT_NEAR(density(l, *g, 0.0, 0.0, e) / (2.0 * mu0 * e * e), 1.0, 1e-4);
      EXPECT_NEAR(density(l, *g, e, -e, 0.0) / (2.0 * mu0 * e * e), 1.0, 1e-4);
    }
}

} // namespace velum::structure
