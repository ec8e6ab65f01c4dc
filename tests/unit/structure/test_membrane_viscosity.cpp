// `damping/membrane` (docs/method/structure.md (S.41)–(S.42)): the power it takes is
// −Σ_e γ_C (Δv·ê)² exactly, it has no net force or torque, it takes nothing from a rigid motion,
// and on an equilateral lattice in simple shear it dissipates η_m γ̇² per unit area, the 2D
// Newtonian membrane's rate (the calibration γ_C = 4 η_m/√3).
#include "meshes.hpp"
#include "velum/structure/forces/membrane_viscosity.hpp"
#include "velum/structure/terms.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace velum::structure {
namespace {

std::vector<Vec3> velocity_forces(const ForceTerm<3>& t, const std::vector<Vec3>& x,
                                  const std::vector<Vec3>& v) {
  std::vector<Vec3> f(x.size(), Vec3{});
  t.add_velocity_forces(x, v, f);
  return f;
}

TEST(MembraneViscosity, PowerIsMinusTheSumOverEdgesAndMomentumAndTorqueAreKept) {
  auto ico = testing::icosphere(2, 1.3);
  Membrane<3> rest(ico.topo, ico.x);
  const double eta_m = 0.7;
  const auto term = make_term<3>("damping/membrane", rest, {{"eta_m", eta_m}});
  const auto x = testing::perturbed<3>(ico.x, 0.05, 3);
  const auto v = testing::perturbed<3>(std::vector<Vec3>(x.size(), Vec3{}), 1.0, 8);
  const auto f = velocity_forces(*term, x, v);

  const double gamma_c = 4.0 * eta_m / std::sqrt(3.0);
  double expected = 0.0;
  for (const auto& e : ico.topo->edges()) {
    const Vec3 d = x[e.a] - x[e.b];
    const double rate = dot(v[e.a] - v[e.b], d) / norm(d);
    expected -= gamma_c * rate * rate;
  }
  double power = 0.0, scale = 0.0, tscale = 0.0;
  Vec3 net{}, torque{};
  for (std::size_t i = 0; i < x.size(); ++i) {
    power += dot(f[i], v[i]);
    net += f[i];
    torque += cross(x[i], f[i]);
    scale += norm(f[i]);
    tscale += norm(f[i]) * norm(x[i]);
  }
  ASSERT_LT(expected, 0.0);
  EXPECT_NEAR(power / expected, 1.0, 1e-13);
  EXPECT_LT(norm(net), 1e-13 * scale);
  EXPECT_LT(norm(torque), 1e-13 * tscale);
}

TEST(MembraneViscosity, ARigidMotionFeelsNoForce) {
  auto ico = testing::icosphere(2, 1.0);
  Membrane<3> rest(ico.topo, ico.x);
  const auto term = make_term<3>("damping/membrane", rest, {{"eta_m", 2.0}});
  const auto x = testing::perturbed<3>(ico.x, 0.05, 5);
  const Vec3 u{{0.3, -1.2, 0.7}}, omega{{1.1, 0.4, -2.3}};
  std::vector<Vec3> v(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) v[i] = u + cross(omega, x[i]);
  double fmax = 0.0;
  for (const auto& fi : velocity_forces(*term, x, v)) fmax = std::max(fmax, norm(fi));
  // A relative deformation rate of 1 would give forces of order γ_C |v| ≈ 5.
  EXPECT_LT(fmax, 1e-13);
}

TEST(MembraneViscosity, SimpleShearOfAnEquilateralLatticeDissipatesEtaGammaDotSquared) {
  const int nx = 40, ny = 40;
  const double a = 0.2;
  const auto patch = testing::equilateral_patch(nx, ny, a);
  const auto& x = patch.x;
  Membrane<3> rest(patch.topo, x);
  const double eta_m = 0.45, shear = 3.0;
  const auto term = make_term<3>("damping/membrane", rest, {{"eta_m", eta_m}});
  std::vector<Vec3> v(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) v[i] = Vec3{{shear * x[i][1], 0.0, 0.0}};
  const auto f = velocity_forces(*term, x, v);
  double dissipation = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) dissipation -= dot(f[i], v[i]);
  // Edges at 60° and 120° stretch at ±(√3/4) γ̇ a each, horizontal ones not: the patch has
  // (nx + 1) ny + nx ny inclined edges, each dissipating γ_C (3/16) γ̇² a².
  const double gamma_c = 4.0 * eta_m / std::sqrt(3.0);
  const double exact = gamma_c * 3.0 / 16.0 * shear * shear * a * a * ((nx + 1) * ny + nx * ny);
  EXPECT_NEAR(dissipation / exact, 1.0, 1e-12);
  // Per unit area the interior's rate is η_m γ̇²; the patch's boundary adds 1/(2 nx).
  const double area = nx * ny * std::sqrt(3.0) / 2.0 * a * a;
  EXPECT_NEAR(dissipation / area / (eta_m * shear * shear), 1.0 + 0.5 / nx, 1e-12);
}

TEST(MembraneViscosity, ItsDampingRateBoundsTheLargestEigenvalueOfTheDampingMatrix) {
  // (S.43) max_damping_rate is a Gershgorin bound on M⁻¹Γ: the power iteration's largest
  // eigenvalue (Γ v = −F(v); unequal masses) lies below it, and not far below.
  auto ico = testing::icosphere(2, 1.0);
  Membrane<3> rest(ico.topo, ico.x);
  const double eta_m = 0.3;
  const auto term = make_term<3>("damping/membrane", rest, {{"eta_m", eta_m}});
  std::vector<double> m(ico.x.size());
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = 1.0 + 0.5 * static_cast<double>(i % 3);
  const double bound = term->max_damping_rate(m);
  auto v = testing::perturbed<3>(std::vector<Vec3>(ico.x.size(), Vec3{}), 1.0, 11);
  double lambda = 0.0;
  for (int it = 0; it < 2000; ++it) {
    std::vector<Vec3> f(v.size(), Vec3{});
    term->add_velocity_forces(ico.x, v, f);
    double n2 = 0.0, vv = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      f[i] = f[i] * (-1.0 / m[i]); // M⁻¹Γ v
      vv += dot(v[i], v[i]);
      n2 += dot(f[i], f[i]);
    }
    lambda = std::sqrt(n2 / vv);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = f[i] / std::sqrt(n2);
  }
  EXPECT_LE(lambda, bound);
  EXPECT_GT(lambda, 0.25 * bound);
  // damping/viscous: γ / min m exactly.
  const auto damping = make_term<3>("damping/viscous", rest, {{"gamma", 0.6}});
  EXPECT_DOUBLE_EQ(damping->max_damping_rate(m), 0.6);
}

} // namespace
} // namespace velum::structure
