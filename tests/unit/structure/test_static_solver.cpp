// Static equilibrium by Newton with the coloured finite-difference stiffness, method (S.27).
#include "meshes.hpp"
#include "velum/structure/model.hpp"
#include "velum/structure/static_solver.hpp"

#include <gtest/gtest.h>

namespace velum::structure {
namespace {

TEST(StaticSolver, CantileverChainMatchesBeamUnderSmallTipLoad) {
  // k_b from EI by thesis eq. 4.1 (S.8a) makes the clamped chain's tip deflection exactly the
  // beam's P L^3/(3 EI) in the linear limit; stiff springs make the stretch negligible.
  const double L = 1.0, EI = 2.0, P = 1e-4;
  auto m = testing::line(17, L);
  Membrane<2> mem(m.topo, m.x);
  mem.pin_two_rows("root");
  Model<2> model(std::move(mem));
  model.add("spring/linear", {{"k", 1e4}});
  model.add("bend/angle", {{"EI", EI}, {"kb_from", std::string("cantilever")}});
  model.add("load/point", {{"force", std::vector<double>{0.0, -P}}, {"patch", std::string("tip")}});
  StaticOptions opt;
  opt.f_ref = P;
  opt.tol = 1e-6;
  const auto r = solve_static(model, opt);
  EXPECT_TRUE(r.converged) << r.residual;
  EXPECT_LE(r.newton, 5);
  const double tip = model.membrane().positions().back()[1];
  EXPECT_NEAR(tip / (-P * L * L * L / (3.0 * EI)), 1.0, 1e-4);
}

TEST(StaticSolver, TheLoadFactorScalesTheLoadTermsOnly) {
  // f(λ) = f_internal + λ f_load: at λ = 1 the evaluation is the plain one bit for bit, at
  // λ = 0.25 the difference from λ = 1 is 3/4 of the load, and the energy scales the same way.
  auto m = testing::line(5, 1.0);
  Membrane<2> mem(m.topo, m.x);
  mem.pin_patch("root");
  Model<2> model(std::move(mem));
  model.add("spring/linear", {{"k", 10.0}});
  model.add("load/point",
            {{"force", std::vector<double>{0.2, -1.0}}, {"patch", std::string("tip")}});
  model.add("load/gravity", {{"g", std::vector<double>{0.0, -9.81}}});
  auto& x = model.membrane().positions();
  x[2][1] += 0.1; // stretched, so the springs pull too
  const std::vector<Vec2> zero(x.size(), Vec2{});
  std::vector<Vec2> f1(x.size()), fq(x.size()), load(x.size());
  model.compute_forces(x, zero, f1);
  const double e1 = model.potential_energy(x);
  model.set_load_factor(0.25);
  EXPECT_EQ(model.load_factor(), 0.25);
  model.compute_forces(x, zero, fq);
  const double eq = model.potential_energy(x);
  for (const auto& t : model.terms())
    if (Model<2>::is_load(*t)) t->add_forces(x, load);
  double e_load = 0.0;
  for (const auto& t : model.terms())
    if (Model<2>::is_load(*t)) e_load += t->energy(x);
  for (std::size_t i = 1; i < x.size(); ++i)
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(f1[i][d] - fq[i][d], 0.75 * load[i][d], 1e-12);
  EXPECT_NEAR(e1 - eq, 0.75 * e_load, 1e-12);
  model.set_load_factor(1.0);
  std::vector<Vec2> again(x.size());
  model.compute_forces(x, zero, again);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(again[i], f1[i]);
}

TEST(StaticSolver, LargeDeflectionPlateConvergesInOneLoadStep) {
  // A 2-triangle sheet clamped on one side under a large end load (alpha = P L^2/(D W) = 2):
  // the energy line search takes Newton from the flat state to equilibrium without load
  // stepping; the equilibrium has zero force at every free node.
  auto m = testing::sheet(6, 6, 1.0, 1.0);
  Membrane<3> mem(m.topo, m.x);
  mem.pin_two_rows("left");
  Model<3> model(std::move(mem));
  model.add("spring/linear", {{"E", 1e6}, {"h", 0.05}});
  model.add("bend/dihedral", {{"B", 10.0}});
  model.add("load/point",
            {{"force", std::vector<double>{0.0, 0.0, -20.0}}, {"patch", std::string("right")}});
  StaticOptions opt;
  opt.f_ref = 20.0 / 7.0;
  opt.tol = 1e-8;
  const auto r = solve_static(model, opt);
  EXPECT_TRUE(r.converged) << r.residual;
  EXPECT_GT(r.colours, 1);
  EXPECT_LT(model.membrane().positions().back()[2], -0.2); // well past the linear range
}

} // namespace
} // namespace velum::structure
