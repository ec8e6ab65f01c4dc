// Integrators: order of accuracy, energy conservation (velocity Verlet), damped energy decay.
#include "meshes.hpp"
#include "velum/structure/integrators.hpp"
#include "velum/structure/model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace velum::structure {
namespace {

// One free node on a spring (k = 1, m = 1) to a pinned node: x(t) = 1 + 0.1 cos t.
double oscillator_error(const std::string& name, double dt) {
  auto topo = mesh::Topology<2>::from_cells(2, {{0, 1}});
  Membrane<2> mem(topo, {Vec2{{0, 0}}, Vec2{{1, 0}}});
  mem.set_masses({MassDistribution::equal, 2.0});
  mem.pin(0);
  Model<2> model(std::move(mem));
  model.add("spring/linear", {{"k", 1.0}});
  model.membrane().positions()[1][0] = 1.1;
  auto integ = make_integrator<2>(name);
  const int n = static_cast<int>(std::lround(1.0 / dt));
  for (int s = 0; s < n; ++s) integ->step(model, dt);
  return std::abs(model.membrane().positions()[1][0] - (1.0 + 0.1 * std::cos(1.0)));
}

TEST(Integrators, OrderOfAccuracy) {
  struct Expect {
    const char* name;
    double order;
  };
  for (auto [name, order] : {Expect{"forward-euler", 1}, Expect{"semi-implicit-euler", 1},
                             Expect{"velocity-verlet", 2}, Expect{"rk4", 4}}) {
    const double e1 = oscillator_error(name, 0.02), e2 = oscillator_error(name, 0.01);
    EXPECT_NEAR(std::log2(e1 / e2), order, 0.15) << name << ": " << e1 << " " << e2;
  }
}

// 2D: clamped, curved filament with springs and bending; 3D: clamped sheet with springs,
// dihedral bending and local area. Both start from rest with a random displacement.
Model<2> filament() {
  auto m = testing::line(8, 1.0);
  Membrane<2> mem(m.topo, m.x);
  mem.set_masses({MassDistribution::lumped, 1.0});
  mem.pin_two_rows("root");
  Model<2> model(std::move(mem));
  model.add("spring/linear", {{"k", 200.0}});
  model.add("bend/angle", {{"kb", 0.5}, {"energy", std::string("cosine")}});
  auto& x = model.membrane().positions();
  const auto xp = testing::perturbed<2>(x, 0.02, 9);
  for (std::size_t i = 2; i < x.size(); ++i) x[i] = xp[i];
  return model;
}
Model<3> plate() {
  auto s = testing::sheet(3, 3, 1.0, 1.0);
  Membrane<3> mem(s.topo, s.x);
  mem.set_masses({MassDistribution::lumped, 1.0});
  mem.pin_two_rows("left");
  Model<3> model(std::move(mem));
  model.add("spring/linear", {{"E", 100.0}, {"h", 0.1}});
  model.add("bend/dihedral", {{"kb", 0.05}});
  model.add("area/local", {{"ka", 5.0}});
  auto& x = model.membrane().positions();
  const auto xp = testing::perturbed<3>(x, 0.03, 10);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!model.membrane().is_pinned(static_cast<int>(i))) x[i] = xp[i];
  return model;
}

template <int Dim>
double max_energy_drift(Model<Dim>& model, const std::string& name, int steps, double dt) {
  auto integ = make_integrator<Dim>(name);
  const double e0 = model.total_energy();
  double drift = 0.0;
  for (int s = 0; s < steps; ++s) {
    integ->step(model, dt);
    drift = std::max(drift, std::abs(model.total_energy() - e0) / e0);
  }
  return drift;
}

TEST(Integrators, VelocityVerletConservesEnergy2D) {
  auto model = filament();
  const double dt = 0.01 / max_frequency(model);
  const double drift = max_energy_drift(model, "velocity-verlet", 100000, dt);
  EXPECT_LT(drift, 1e-4);
  RecordProperty("relative_energy_drift", std::to_string(drift));
  std::printf("2D filament: max relative energy drift over 1e5 Verlet steps: %.3e\n", drift);
}

TEST(Integrators, VelocityVerletConservesEnergy3D) {
  auto model = plate();
  const double dt = 0.01 / max_frequency(model);
  const double drift = max_energy_drift(model, "velocity-verlet", 100000, dt);
  EXPECT_LT(drift, 1e-4);
  std::printf("3D plate: max relative energy drift over 1e5 Verlet steps: %.3e\n", drift);
}

template <int Dim>
void expect_monotone_decay(Model<Dim> model, const std::string& name, double gamma) {
  model.add("damping/viscous", {{"gamma", gamma}});
  const double dt = 0.01 / max_frequency(model);
  auto integ = make_integrator<Dim>(name);
  double e = model.total_energy();
  const double e0 = e;
  int increases = 0;
  for (int s = 0; s < 20000; ++s) {
    integ->step(model, dt);
    const double en = model.total_energy();
    if (en > e) ++increases;
    e = en;
  }
  EXPECT_EQ(increases, 0) << name;
  EXPECT_LT(e, 0.5 * e0) << name;
}

TEST(Integrators, DampedRunsLoseEnergyMonotonically) {
  for (const char* name : {"velocity-verlet", "rk4"}) {
    expect_monotone_decay(filament(), name, 0.05);
    expect_monotone_decay(plate(), name, 0.05);
  }
}

TEST(Integrators, MaxFrequencyOfOneSpring) {
  auto topo = mesh::Topology<2>::from_cells(2, {{0, 1}});
  Membrane<2> mem(topo, {Vec2{{0, 0}}, Vec2{{1, 0}}});
  mem.set_masses({MassDistribution::equal, 2.0});
  mem.pin(0);
  Model<2> model(std::move(mem));
  model.add("spring/linear", {{"k", 9.0}});
  EXPECT_NEAR(max_frequency(model), 3.0, 1e-5);
}

} // namespace
} // namespace velum::structure
