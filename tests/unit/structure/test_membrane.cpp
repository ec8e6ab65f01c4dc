// Membrane state, masses, boundary conditions and parameter errors (messages are tested).
#include "meshes.hpp"
#include "velum/core/error.hpp"
#include "velum/structure/integrators.hpp"
#include "velum/structure/model.hpp"
#include "velum/structure/terms.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace velum::structure {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}
#define EXPECT_ERROR_HAS(stmt, text)                                                               \
  EXPECT_NE(error_of([&] { stmt; }).find(text), std::string::npos) << error_of([&] { stmt; })

TEST(Membrane, SharesTopology) {
  auto m = testing::line(5, 1.0);
  Membrane<2> a(m.topo, m.x), b(m.topo, m.x);
  EXPECT_EQ(&a.topology(), &b.topology());
  EXPECT_EQ(m.topo.use_count(), 3);
  EXPECT_ERROR_HAS(Membrane<2>(m.topo, std::vector<Vec2>(3)), "has 3 positions");
}

TEST(Membrane, MassesEqualAndLumped) {
  auto m = testing::line(5, 2.0);
  Membrane<2> mem(m.topo, m.x);
  mem.set_masses({MassDistribution::equal, 10.0});
  for (double mi : mem.masses()) EXPECT_DOUBLE_EQ(mi, 2.0);
  mem.set_masses({MassDistribution::lumped, 8.0});
  EXPECT_DOUBLE_EQ(mem.masses()[0], 1.0); // half of one segment of 2 kg
  EXPECT_DOUBLE_EQ(mem.masses()[2], 2.0);
  // from density: rho h b L = 1000 * 0.01 * 0.5 * 2 = 10 kg
  mem.set_masses({MassDistribution::lumped, 0.0, 1000.0, 0.01, 0.5});
  EXPECT_NEAR(std::accumulate(mem.masses().begin(), mem.masses().end(), 0.0), 10.0, 1e-12);

  auto s = testing::sheet(3, 2, 3.0, 2.0);
  Membrane<3> sh(s.topo, s.x);
  sh.set_masses({MassDistribution::lumped, 0.0, 100.0, 0.1, 1.0}); // 100 * 0.1 * 6 m^2
  EXPECT_NEAR(std::accumulate(sh.masses().begin(), sh.masses().end(), 0.0), 60.0, 1e-12);
  EXPECT_NEAR(sh.measure(), 6.0, 1e-12);
}

TEST(Membrane, BadMassesAreErrors) {
  auto m = testing::line(5, 2.0);
  Membrane<2> mem(m.topo, m.x);
  EXPECT_ERROR_HAS(mem.set_masses({MassDistribution::equal, -1.0}), "key 'total' = -1");
  EXPECT_ERROR_HAS(mem.set_masses({MassDistribution::equal, 0.0, 0.0, 0.1}), "key 'density'");
  EXPECT_ERROR_HAS(mem.set_masses({MassDistribution::equal, 0.0, 10.0, -0.1}),
                   "key 'thickness' = -0.1");
}

TEST(Membrane, ClampPinsTwoNodes2DAndTwoRows3D) {
  auto m = testing::line(6, 1.0);
  Membrane<2> mem(m.topo, m.x);
  mem.pin_two_rows("root");
  EXPECT_EQ(mem.n_pinned(), 2);
  EXPECT_TRUE(mem.is_pinned(0));
  EXPECT_TRUE(mem.is_pinned(1));
  EXPECT_ERROR_HAS(mem.pin_two_rows("rot"), "did you mean 'root'");

  auto s = testing::sheet(4, 3, 2.0, 1.5);
  Membrane<3> sh(s.topo, s.x);
  sh.pin_two_rows("left"); // 4 nodes at x = 0 and the 4 at x = 0.5
  EXPECT_EQ(sh.n_pinned(), 8);
  for (int j = 0; j <= 3; ++j) {
    EXPECT_TRUE(sh.is_pinned(j * 5));
    EXPECT_TRUE(sh.is_pinned(j * 5 + 1));
    EXPECT_FALSE(sh.is_pinned(j * 5 + 2));
  }
  auto one = s.topo->with_patches({{"corner", {0}}});
  Membrane<3> sc(one, s.x);
  EXPECT_ERROR_HAS(sc.pin_two_rows("corner"), "needs at least 2");
}

TEST(Membrane, PinnedNodesDoNotMove) {
  auto m = testing::line(6, 1.0);
  Membrane<2> mem(m.topo, m.x);
  mem.set_masses({MassDistribution::equal, 1.0});
  mem.pin_two_rows("root");
  Model<2> model(std::move(mem));
  model.add("spring/linear", {{"k", 100.0}});
  model.add("bend/angle", {{"kb", 1.0}});
  model.add("load/gravity", {{"g", std::vector<double>{0.0, -9.81}}});
  for (const char* name : {"forward-euler", "semi-implicit-euler", "velocity-verlet", "rk4"}) {
    auto integ = make_integrator<2>(name);
    for (int s = 0; s < 50; ++s) integ->step(model, 1e-3);
    EXPECT_EQ(model.membrane().positions()[0], m.x[0]) << name;
    EXPECT_EQ(model.membrane().positions()[1], m.x[1]) << name;
    EXPECT_LT(model.membrane().positions()[5][1], 0.0) << name;
  }
}

TEST(Params, ErrorsNameTheKey) {
  auto m = testing::line(5, 1.0);
  Membrane<2> mem(m.topo, m.x);
  EXPECT_ERROR_HAS(make_term<2>("spring/linear", mem, {{"E", -1.0}, {"h", 0.1}}),
                   "spring/linear: key 'E' = -1: expected a Young's modulus > 0");
  EXPECT_ERROR_HAS(make_term<2>("spring/linear", mem, {{"E", 1.0}, {"h", 0.0}}),
                   "key 'h' = 0: expected a thickness > 0");
  EXPECT_ERROR_HAS(make_term<2>("spring/linear", mem, {{"k", -2.0}}), "key 'k' = -2");
  EXPECT_ERROR_HAS(make_term<2>("spring/linear", mem, {{"E", 1.0}, {"thickness", 0.1}}),
                   "unknown key 'thickness'");
  EXPECT_ERROR_HAS(
      make_term<2>("bend/angle", mem, {{"kb", 1.0}, {"energi", std::string("cosine")}}),
      "did you mean 'energy'");
  EXPECT_ERROR_HAS(make_term<2>("bend/angle", mem, {{"kb", 1.0}, {"energy", std::string("cos")}}),
                   "key 'energy' = 'cos'");
  EXPECT_ERROR_HAS(make_term<2>("bend/angle", mem, {{"kb", -1.0}}), "key 'kb' = -1");
  EXPECT_ERROR_HAS(make_term<2>("damping/viscous", mem, {{"gamma", 0.0}}), "key 'gamma' = 0");
  EXPECT_ERROR_HAS(make_term<2>("load/gravity", mem, {{"g", std::vector<double>{0, 0, -9.8}}}),
                   "has 3 components, expected 2");
  EXPECT_ERROR_HAS(
      make_term<2>("load/point", mem,
                   {{"force", std::vector<double>{0, 1}}, {"patch", std::string("tpi")}}),
      "did you mean 'tip'");
  EXPECT_ERROR_HAS(make_term<2>("spring/linear", mem, {{"k", std::string("stiff")}}),
                   "key 'k' must be a number");
  ParamTable t{{"E", -5.0}, {"h", 0.1}};
  t.context = "case.toml:12";
  EXPECT_ERROR_HAS(make_term<2>("spring/linear", mem, t), "case.toml:12: spring/linear: key 'E'");
}

TEST(Params, ClosedOnlyTermsRejectOpenMembranes) {
  auto m = testing::line(5, 1.0);
  Membrane<2> mem(m.topo, m.x);
  EXPECT_ERROR_HAS(make_term<2>("volume/global", mem, {{"kV", 1.0}}),
                   "volume/global: needs a closed membrane");
  EXPECT_ERROR_HAS(make_term<2>("load/pressure", mem, {{"p", 1.0}}),
                   "load/pressure: needs a closed membrane");
  auto s = testing::sheet(2, 2, 1.0, 1.0);
  Membrane<3> sh(s.topo, s.x);
  EXPECT_ERROR_HAS(make_term<3>("volume/global", sh, {{"kV", 1.0}}), "needs a closed membrane");
}

TEST(Params, VanGelderWithPoissonRejectsObtuseTriangles) {
  // one very obtuse triangle pair: eq. 2.34 gives a negative stiffness on the long edge
  std::vector<Vec3> x = {{{0, 0, 0}}, {{4, 0, 0}}, {{2, 0.2, 0}}, {{2, -0.2, 0}}};
  auto topo = mesh::Topology<3>::from_cells(4, {{0, 1, 2}, {1, 0, 3}});
  Membrane<3> mem(topo, x);
  EXPECT_NO_THROW(make_term<3>("spring/linear", mem, {{"E", 1.0}, {"h", 0.1}}));
  EXPECT_ERROR_HAS(make_term<3>("spring/linear", mem, {{"E", 1.0}, {"h", 0.1}, {"nu", 0.45}}),
                   "obtuse triangles");
}

TEST(Params, TimeStepMustBePositive) {
  auto m = testing::line(3, 1.0);
  Model<2> model(Membrane<2>(m.topo, m.x));
  auto integ = make_integrator<2>("rk4");
  EXPECT_ERROR_HAS(integ->step(model, 0.0), "time step dt = 0");
  EXPECT_ERROR_HAS(integ->step(model, -1e-3), "time step dt = -0.001");
  EXPECT_ERROR_HAS(make_integrator<2>("verlet"), "unknown style 'verlet'");
}

} // namespace
} // namespace velum::structure
