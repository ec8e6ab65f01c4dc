// The solver interface: markers, force transfer (1/2, 1/3 per node), sub-cycling.
#include "meshes.hpp"
#include "velum/core/error.hpp"
#include "velum/structure/solver_interface.hpp"

#include <gtest/gtest.h>

namespace velum::structure {
namespace {

TEST(SolverInterface, MarkersAreMidpointsAndCentroids) {
  auto m = testing::line(4, 3.0);
  SolverInterface<2> si{Model<2>(Membrane<2>(m.topo, m.x))};
  ASSERT_EQ(si.n_markers(), 3);
  std::vector<Vec2> p(3), n(3);
  std::vector<double> len(3);
  si.marker_positions(p);
  si.marker_measures(len);
  si.marker_normals(n);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(p[c][0], c + 0.5, 1e-14);
    EXPECT_NEAR(len[c], 1.0, 1e-14);
    EXPECT_NEAR(n[c][1], -1.0, 1e-14);
  }
  auto s = testing::sheet(1, 1, 1.0, 1.0);
  SolverInterface<3> s3{Model<3>(Membrane<3>(s.topo, s.x))};
  ASSERT_EQ(s3.n_markers(), 2);
  std::vector<Vec3> c3(2), n3(2);
  std::vector<double> a(2);
  s3.marker_positions(c3);
  s3.marker_measures(a);
  s3.marker_normals(n3);
  EXPECT_NEAR(c3[0][0], 2.0 / 3.0, 1e-14);
  EXPECT_NEAR(c3[0][1], 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(a[0] + a[1], 1.0, 1e-14);
  EXPECT_NEAR(n3[0][2], 1.0, 1e-14);
  std::vector<Vec3> wrong(3);
  EXPECT_THROW(s3.marker_positions(wrong), Error);
}

TEST(SolverInterface, ForceTransferSharesEquallyAndConservesTotal) {
  auto s = testing::sheet(3, 2, 1.0, 1.0);
  Membrane<3> mem(s.topo, testing::perturbed<3>(s.x, 0.05, 3));
  SolverInterface<3> si{Model<3>(std::move(mem))};
  const auto F = testing::perturbed<3>(std::vector<Vec3>(si.n_markers(), Vec3{}), 1.0, 4);
  si.set_marker_forces(F);
  const auto& ext = si.model().external_forces();
  Vec3 tot_m{}, tot_n{};
  for (const auto& f : F) tot_m += f;
  for (const auto& f : ext) tot_n += f;
  EXPECT_NEAR(norm(tot_m - tot_n), 0.0, 1e-13);
  // corner node 3 = (nx, 0) belongs to triangle 4 only: it receives a third of its force
  EXPECT_NEAR(norm(ext[3] - F[4] / 3.0), 0.0, 1e-14);
  // replacing, not accumulating
  si.set_marker_forces(F);
  EXPECT_NEAR(norm(ext[3] - F[4] / 3.0), 0.0, 1e-14);
}

TEST(SolverInterface, FreeMembraneAcceleratesAsNewtonSays) {
  // No internal forces: a uniform IBM forcing F_l moves the membrane as a rigid body with
  // a = -rho_f F_l h L / M.
  auto m = testing::line(5, 2.0);
  Membrane<2> mem(m.topo, m.x);
  mem.set_masses({MassDistribution::lumped, 4.0});
  SolverInterface<2> si{Model<2>(std::move(mem)), {"velocity-verlet", 4}};
  std::vector<Vec2> Fl(si.n_markers(), Vec2{{0.0, -3.0}});
  si.set_marker_forces_from_ibm(Fl, 2.0, 0.1);
  si.advance(0.5);
  EXPECT_DOUBLE_EQ(si.time(), 0.5);
  const double a = 2.0 * 3.0 * 0.1 * 2.0 / 4.0; // upward
  std::vector<Vec2> v(si.n_markers());
  si.marker_velocities(v);
  for (const auto& vi : v) EXPECT_NEAR(vi[1], a * 0.5, 1e-12);
  EXPECT_NEAR(si.membrane().positions()[2][1], 0.5 * a * 0.25, 1e-12);
}

TEST(SolverInterface, SubstepsEqualSmallerSteps) {
  auto make = [] {
    auto m = testing::line(6, 1.0);
    Membrane<2> mem(m.topo, m.x);
    mem.set_masses({MassDistribution::equal, 1.0});
    mem.pin_two_rows("root");
    Model<2> model(std::move(mem));
    model.add("spring/linear", {{"k", 50.0}});
    model.add("bend/angle", {{"kb", 0.2}});
    return model;
  };
  SolverInterface<2> a(make(), {"rk4", 5}), b(make(), {"rk4", 1});
  std::vector<Vec2> F(a.n_markers(), Vec2{{0.0, 0.1}});
  a.set_marker_forces(F);
  b.set_marker_forces(F);
  a.advance(0.01);
  for (int k = 0; k < 5; ++k) b.advance(0.002);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(norm(a.membrane().positions()[i] - b.membrane().positions()[i]), 0.0, 1e-14);
  EXPECT_THROW((SolverInterface<2>(make(), {"rk4", 0})), Error);
  EXPECT_THROW(a.advance(0.0), Error);
}

TEST(SolverInterface, RestoredSnapshotRepeatsTheStepBitwise) {
  // A trial step and a restore (coupling.targets = "predicted") must leave no trace.
  auto m = testing::line(6, 1.0);
  Membrane<2> mem(m.topo, m.x);
  mem.set_masses({MassDistribution::lumped, 1.0});
  mem.pin_two_rows("root");
  Model<2> model(std::move(mem));
  model.add("spring/linear", {{"k", 50.0}});
  model.add("bend/angle", {{"kb", 0.2}});
  SolverInterface<2> si(std::move(model), {"velocity-verlet", 3});
  std::vector<Vec2> F(si.n_markers(), Vec2{{0.05, 0.1}});
  si.set_marker_forces(F);
  si.advance(0.01);
  SolverInterface<2>::Snapshot snap;
  si.save(snap);
  si.advance(0.01);
  const auto x1 = si.membrane().positions();
  const auto v1 = si.membrane().velocities();
  si.advance(0.01); // a trial step further ...
  si.restore(snap); // ... undone
  EXPECT_DOUBLE_EQ(si.time(), 0.01);
  si.advance(0.01);
  EXPECT_EQ(si.membrane().positions(), x1);
  EXPECT_EQ(si.membrane().velocities(), v1);
  SolverInterface<2>::Snapshot wrong;
  EXPECT_THROW(si.restore(wrong), Error);
}

} // namespace
} // namespace velum::structure
