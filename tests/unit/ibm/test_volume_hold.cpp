// The volume hold of a membrane moved with the fluid (docs/method/ibm.md (I.31)): after the
// corrected move the enclosed volume (2D: area) is the target to round-off, and the correction
// changes neither the nodes' mean velocity nor their angular momentum.
#include "velum/core/error.hpp"
#include "velum/ibm/volume_hold.hpp"
#include "velum/mesh/generators.hpp"
#include "velum/structure/forces/area_volume.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <type_traits>
#include <vector>

using namespace velum;

namespace {

template <int Dim>
std::vector<Vec<Dim>> random_velocities(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<Vec<Dim>> u(n);
  for (auto& v : u)
    for (int k = 0; k < Dim; ++k) v[k] = d(gen);
  return u;
}

template <int Dim>
std::vector<Vec<Dim>> moved(std::span<const Vec<Dim>> x, std::span<const Vec<Dim>> u, double dt) {
  std::vector<Vec<Dim>> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = x[i] + dt * u[i];
  return y;
}

template <int Dim>
void check_hold(const mesh::Mesh<Dim>& m, double target_factor) {
  const auto& topo = *m.topology;
  const std::span<const Vec<Dim>> x(m.points);
  const double v0 = structure::enclosed_volume<Dim>(topo, x, nullptr);
  const double target = target_factor * v0;
  const double dt = 0.01;
  auto u = random_velocities<Dim>(x.size(), 7);
  const auto u0 = u;
  const double drift =
      structure::enclosed_volume<Dim>(topo, moved<Dim>(x, u0, dt), nullptr) / target - 1.0;
  ibm::VolumeHoldWork<Dim> w;
  const double lambda = ibm::hold_volume<Dim>(topo, x, target, dt, u, w);
  const double after =
      structure::enclosed_volume<Dim>(topo, moved<Dim>(x, u, dt), nullptr) / target - 1.0;
  std::cout << Dim << "D: volume off by " << drift << " uncorrected, " << after
            << " corrected (lambda " << lambda << ")\n";
  EXPECT_GT(std::abs(drift), 1e-5); // the random velocities change the volume
  EXPECT_LT(std::abs(after), 1e-14);
  // Σ δu = 0 and Σ x_mid × δu = 0: the correction lies along g at the midpoint of the move.
  Vec<Dim> du_sum{};
  double scale = 0.0;
  std::conditional_t<Dim == 2, double, Vec3> spin{};
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec<Dim> du = u[i] - u0[i];
    du_sum += du;
    scale += norm(du);
    spin += cross(x[i] + (0.5 * dt) * u0[i], du);
  }
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(norm(du_sum), 1e-13 * scale);
  if constexpr (Dim == 2)
    EXPECT_LT(std::abs(spin), 1e-13 * scale);
  else
    EXPECT_LT(norm(spin), 1e-13 * scale);
}

} // namespace

TEST(VolumeHold, TheCorrectedMoveEndsAtTheTargetVolumeWithTheMeanVelocityAndSpinUnchanged3D) {
  const auto m = mesh::icosphere(3, Vec3{{0.3, -0.2, 0.5}}, 0.7);
  check_hold<3>(m, 1.0);
  check_hold<3>(m, 0.97); // and restores a volume already off its target
}

TEST(VolumeHold, TheCorrectedMoveEndsAtTheTargetAreaWithTheMeanVelocityAndSpinUnchanged2D) {
  const auto m = mesh::circle(64, Vec2{{0.4, 0.1}}, 0.3);
  check_hold<2>(m, 1.0);
  check_hold<2>(m, 1.02);
}

TEST(VolumeHold, AMoveThatKeepsTheVolumeIsLeftAlone) {
  // A translation keeps the volume: λ = 0, the velocities untouched.
  const auto m = mesh::icosphere(2, Vec3{{0.0, 0.0, 0.0}}, 1.0);
  const std::span<const Vec3> x(m.points);
  const double v0 = structure::enclosed_volume<3>(*m.topology, x, nullptr);
  std::vector<Vec3> u(x.size(), Vec3{{0.3, -0.1, 0.2}});
  ibm::VolumeHoldWork<3> w;
  const double lambda = ibm::hold_volume<3>(*m.topology, x, v0, 0.05, u, w);
  EXPECT_LT(std::abs(lambda), 1e-14);
  for (const auto& v : u) EXPECT_LT(norm(v - Vec3{{0.3, -0.1, 0.2}}), 1e-14);
}

TEST(VolumeHold, AnOpenMembraneIsRefused) {
  const auto m = mesh::rectangle(4, 4, Vec3{}, Vec3{{1.0, 0.0, 0.0}}, Vec3{{0.0, 1.0, 0.0}});
  std::vector<Vec3> u(m.points.size());
  ibm::VolumeHoldWork<3> w;
  EXPECT_THROW(ibm::hold_volume<3>(*m.topology, m.points, 1.0, 0.1, u, w), Error);
}
