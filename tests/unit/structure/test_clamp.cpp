// The clamp of method (S.28): mirrored ghost hinges hold the tangent (2D) or the slope across
// the edge (3D) at the patch. Energy-gradient checks of the ghost term, its refusals, and the
// observed order of the tip deflection of a cantilever beam (against the elastica) and of a
// plate clamped along one edge (by Richardson), with k_b uncalibrated.
#include "velum/core/error.hpp"
#include "velum/mesh/generators.hpp"
#include "velum/structure/elastica.hpp"
#include "velum/structure/forces/bending.hpp"
#include "velum/structure/model.hpp"
#include "velum/structure/static_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace velum::structure {
namespace {

template <int Dim>
void expect_forces_are_minus_energy_gradient(const Model<Dim>& model, std::vector<Vec<Dim>> x) {
  // every term of the model, the ghost hinges included, at a perturbed state; all nodes free
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (auto& p : x)
    for (int k = 0; k < Dim; ++k) p[k] += u(rng);
  bool saw_clamp = false;
  for (const auto& t : model.terms()) {
    if (t->style() != "clamp") continue;
    saw_clamp = true;
    std::vector<Vec<Dim>> f(x.size(), Vec<Dim>{});
    t->add_forces(x, f);
    double fmax = 0.0, err = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int k = 0; k < Dim; ++k) {
        const double h = 1e-6;
        auto xp = x, xm = x;
        xp[i][k] += h;
        xm[i][k] -= h;
        const double g = (t->energy(xp) - t->energy(xm)) / (2.0 * h);
        fmax = std::max(fmax, std::abs(f[i][k]));
        err = std::max(err, std::abs(f[i][k] + g));
      }
    EXPECT_GT(fmax, 0.0);
    EXPECT_LT(err, 1e-6 * fmax) << "force vs -dE/dx, max |F| " << fmax;
  }
  EXPECT_TRUE(saw_clamp);
}

TEST(Clamp, GhostHingeForcesAreMinusTheEnergyGradient2D) {
  for (const char* energy : {"cosine", "quadratic"}) {
    auto m = mesh::line(6, {{0.0, 0.0}}, {{1.0, 0.3}});
    Model<2> model(Membrane<2>(m.topology, m.points));
    model.add("bend/angle",
              {{"EI", 0.7}, {"kb_from", std::string("segment")}, {"energy", std::string(energy)}});
    model.clamp_patch("leading_edge");
    model.clamp_patch("trailing_edge");
    expect_forces_are_minus_energy_gradient(model, m.points);
  }
}

TEST(Clamp, GhostHingeForcesAreMinusTheEnergyGradient3D) {
  for (const char* energy : {"cosine", "quadratic"})
    for (auto split : {mesh::Split::two, mesh::Split::four}) {
      auto m =
          mesh::rectangle(3, 2, {{0.0, 0.0, 0.0}}, {{1.0, 0.0, 0.2}}, {{0.0, 0.8, 0.0}}, split);
      Model<3> model(Membrane<3>(m.topology, m.points));
      model.clamp_patch("left"); // before the term: added terms get their ghosts too
      model.add("bend/dihedral", {{"B", 0.4}, {"energy", std::string(energy)}});
      model.clamp_patch("bottom");
      expect_forces_are_minus_energy_gradient(model, m.points);
    }
}

TEST(Clamp, HoldsTheRestStateAndPinsThePatch) {
  auto m = mesh::rectangle(4, 3, {{0.0, 0.0, 0.0}}, {{1.0, 0.0, 0.0}}, {{0.0, 1.0, 0.0}});
  Model<3> model(Membrane<3>(m.topology, m.points));
  model.add("spring/linear", {{"E", 10.0}, {"h", 0.1}});
  model.add("bend/dihedral", {{"B", 0.4}});
  model.clamp_patch("left");
  EXPECT_EQ(model.membrane().n_pinned(), 4); // the patch only, not the next row
  EXPECT_EQ(model.terms().size(), 3u);       // springs, bending, the bending's ghost hinges
  std::vector<Vec3> f(m.points.size());
  model.compute_forces(m.points, std::vector<Vec3>(m.points.size()), f);
  for (const auto& v : f) EXPECT_LT(norm(v), 1e-12);
}

TEST(Clamp, RefusesPatchesWithoutATangentToHold) {
  auto l = mesh::line(5, {{0.0, 0.0}}, {{1.0, 0.0}});
  Model<2> line(Membrane<2>(l.topology, l.points));
  line.add("bend/angle", {{"kb", 1.0}});
  auto mid = l.topology->with_patches({{"middle", {2}}});
  Model<2> inner(Membrane<2>(mid, l.points));
  EXPECT_THROW(
      {
        try {
          inner.clamp_patch("middle");
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("end of a line"), std::string::npos) << e.what();
          throw;
        }
      },
      Error);
  auto r = mesh::rectangle(3, 3, {{0.0, 0.0, 0.0}}, {{1.0, 0.0, 0.0}}, {{0.0, 1.0, 0.0}});
  auto inside = r.topology->with_patches({{"inside", {5, 6}}, {"corner", {0}}});
  Model<3> plate(Membrane<3>(inside, r.points));
  EXPECT_THROW(plate.clamp_patch("inside"), Error); // an interior edge: no boundary edge
  EXPECT_THROW(plate.clamp_patch("corner"), Error); // one node
  line.clamp_patch("leading_edge");
  EXPECT_THROW(line.clamp_patch("leading_edge"), Error); // twice
  EXPECT_THROW(line.clamp_patch("start"), Error);        // an alias of the same node
  Model<3> sides(Membrane<3>(r.topology, r.points));
  sides.clamp_patch("left");
  EXPECT_THROW(sides.clamp_patch("leading_edge"), Error); // an alias of the same edges
}

TEST(Clamp, GhostHingesAreForceFreeOnCurvedRestShapes) {
  // The ghost continues the rest tangent, so it is force-free whatever the rest curvature.
  auto l = mesh::line(9, {{0.0, 0.0}}, {{1.0, 0.0}});
  std::vector<Vec2> arc;
  for (int i = 0; i < 9; ++i) arc.push_back(Vec2{{std::sin(0.1 * i), 1.0 - std::cos(0.1 * i)}});
  auto r = mesh::rectangle(4, 3, {{0.0, 0.0, 0.0}}, {{1.0, 0.0, 0.0}}, {{0.0, 1.0, 0.0}});
  std::vector<Vec3> cyl;
  for (const auto& p : r.points) cyl.push_back(Vec3{{std::sin(p[0]), p[1], 1.0 - std::cos(p[0])}});
  for (double straight : {0.0, 1.0}) {
    Model<2> m2(Membrane<2>(l.topology, arc));
    m2.add("bend/angle", {{"EI", 1.0}, {"straight", straight}});
    m2.clamp_patch("leading_edge");
    Model<3> m3(Membrane<3>(r.topology, cyl));
    m3.add("bend/dihedral", {{"B", 1.0}, {"flat", straight}});
    m3.clamp_patch("left");
    std::vector<Vec2> f2(arc.size());
    std::vector<Vec3> f3(cyl.size());
    m2.terms().back()->add_forces(arc, f2);
    m3.terms().back()->add_forces(cyl, f3);
    for (const auto& v : f2) EXPECT_LT(norm(v), 1e-14);
    for (const auto& v : f3) EXPECT_LT(norm(v), 1e-14);
  }
}

TEST(Clamp, GhostHingesTakeTheStiffnessOfTheTermsRule) {
  // Uniform meshes: the ghost hinge's k_b is that of an interior hinge of the same shape.
  auto l = mesh::line(5, {{0.0, 0.0}}, {{1.0, 0.0}});
  for (const char* rule : {"segment", "cantilever"}) {
    Model<2> m(Membrane<2>(l.topology, l.points));
    auto& bend = dynamic_cast<BendAngle&>(
        m.add("bend/angle", {{"EI", 0.7}, {"kb_from", std::string(rule)}}));
    m.clamp_patch("leading_edge");
    const auto& ghost = dynamic_cast<const MirrorClamp<2>&>(*m.terms().back());
    ASSERT_EQ(ghost.hinges().size(), 1u);
    EXPECT_DOUBLE_EQ(ghost.hinges()[0].kb, bend.stiffness().front()) << rule;
  }
  // Square cells of side s: |e|^2/(A1 + A2) = 1 at the clamped edge (A1 + A2 = 2 s^2/2).
  auto r = mesh::rectangle(4, 4, {{0.0, 0.0, 0.0}}, {{1.0, 0.0, 0.0}}, {{0.0, 1.0, 0.0}});
  const double B = 0.3;
  const std::vector<std::pair<ParamTable, double>> rules = {
      {{{"B", B}, {"kb_from", std::string("plate")}, {"plate_factor", 1.5}}, 1.5 * B},
      {{{"B", B}, {"kb_from", std::string("sphere")}}, 3.0 * B},
      {{{"B", B}, {"kb_from", std::string("fedosov")}}, 2.0 * B / std::sqrt(3.0)},
      {{{"kb", 0.9}}, 0.9}};
  for (const auto& [params, kb] : rules) {
    Model<3> m(Membrane<3>(r.topology, r.points));
    m.add("bend/dihedral", params);
    m.clamp_patch("left");
    const auto& ghost = dynamic_cast<const MirrorClamp<3>&>(*m.terms().back());
    ASSERT_EQ(ghost.hinges().size(), 4u);
    for (const auto& g : ghost.hinges()) EXPECT_NEAR(g.kb, kb, 1e-12 * kb);
  }
}

// The user-level cantilever: a line from (0, 0) to (L, 0), bend/angle with EI and
// kb_from = "segment", stiff springs (E h), a tip load, clamp at the leading edge. Returns the
// tip deflection -y at equilibrium.
double cantilever_tip(int segments, double alpha, const std::string& bc) {
  const double L = 1.0, EI = 1.0, EA = 1e6;
  auto m = mesh::line(segments + 1, {{0.0, 0.0}}, {{L, 0.0}});
  Model<2> model(Membrane<2>(m.topology, m.points));
  model.add("spring/linear", {{"E", EA}, {"h", 1.0}});
  model.add("bend/angle", {{"EI", EI}, {"kb_from", std::string("segment")}});
  const double P = alpha * EI / (L * L);
  if (bc == "clamp")
    model.clamp_patch("leading_edge");
  else
    model.membrane().pin_two_rows("leading_edge");
  StaticOptions opt;
  opt.f_ref = P;
  opt.tol = 1e-7;
  const int steps = static_cast<int>(std::ceil(4.0 * alpha)); // load steps, as the validation
  for (int k = 1; k <= steps; ++k) {
    model.external_forces().back() = Vec2{{0.0, -P * k / steps}};
    const auto r = solve_static(model, opt);
    EXPECT_TRUE(r.converged) << r.residual;
  }
  return -model.membrane().positions().back()[1];
}

double order(double e_coarse, double e_fine) {
  return std::log2(e_coarse / e_fine);
}

TEST(Clamp, CantileverTipDeflectionConvergesAtSecondOrder2D) {
  for (double alpha : {1.0, 2.0}) {
    // the extensible elastica, the network's continuum limit (S.21), EA = E h
    const double ref = -elastica_shooting(alpha, 1.0, 1.0, 1e6, 20000).y;
    std::vector<double> err, old;
    for (int n : {16, 32, 64, 128}) {
      err.push_back(std::abs(cantilever_tip(n, alpha, "clamp") / ref - 1.0));
      old.push_back(std::abs(cantilever_tip(n, alpha, "pin_two_rows") / ref - 1.0));
    }
    for (std::size_t k = 0; k + 1 < err.size(); ++k) {
      EXPECT_GE(order(err[k], err[k + 1]), 1.8)
          << "alpha " << alpha << ": errors " << err[k] << " -> " << err[k + 1];
      // the thesis's clamp (two rows pinned) is first order: the control
      EXPECT_LT(order(old[k], old[k + 1]), 1.2) << old[k] << " -> " << old[k + 1];
    }
    EXPECT_LT(err.back(), 1e-4);
  }
}

// A square plate clamped along x = 0, uniform line load q on x = L (nodal shares by the
// trapezoidal rule), bending k_b = B |e|^2/(A1 + A2) (c = 1, S.15). With symmetric sides (the
// clamp's ghost hinges on y = 0 and y = L without pinning: slope dw/dy = 0 there) the plate is
// in cylindrical bending, an infinitely wide plate. Returns the mean deflection of the loaded
// edge (trapezoidal mean) over q L^4 / (3 B).
double plate_tip(int n, mesh::Split split, const std::string& bc, bool symmetric_sides) {
  const double L = 1.0, B = 1.0, q = 1e-3; // alpha = q L^2 / B: linear range
  auto m = mesh::rectangle(n, n, {{0.0, 0.0, 0.0}}, {{L, 0.0, 0.0}}, {{0.0, L, 0.0}}, split);
  Model<3> model(Membrane<3>(m.topology, m.points));
  model.add("spring/linear", {{"E", 1e4}, {"h", 1.0}});
  auto& bend = model.add("bend/dihedral", {{"B", B}});
  if (symmetric_sides)
    for (const char* side : {"bottom", "top"})
      model.add(bend.clamp_term(clamp_geometry(model.membrane(), m.topology->patch(side), side)));
  if (bc == "clamp")
    model.clamp_patch("left");
  else
    model.membrane().pin_two_rows("left");
  const auto& edge = m.topology->patch("right");
  const double ds = L / n;
  for (std::size_t k = 0; k < edge.size(); ++k) {
    const double w = (k == 0 || k + 1 == edge.size()) ? 0.5 : 1.0;
    model.external_forces()[static_cast<std::size_t>(edge[k])] = Vec3{{0.0, 0.0, -q * ds * w}};
  }
  StaticOptions opt;
  opt.f_ref = q * ds;
  opt.tol = 1e-7;
  opt.max_newton = 200;
  const auto r = solve_static(model, opt);
  EXPECT_TRUE(r.converged) << r.residual;
  double z = 0.0;
  for (std::size_t k = 0; k < edge.size(); ++k) {
    const double w = (k == 0 || k + 1 == edge.size()) ? 0.5 : 1.0;
    z += w * ds * model.membrane().positions()[static_cast<std::size_t>(edge[k])][2];
  }
  return -z / (q * L * L * L * L / (3.0 * B));
}

TEST(Clamp, PlateClampedAlongOneEdgeConvergesAtSecondOrder3D) {
  // 4-triangle mesh: square-symmetric, so with symmetric sides the plate bends as a cylinder
  // and the network is the beam of modulus 4/3 c B (S.15a): deflection / (q L^4/(3B)) -> 3/4.
  std::vector<double> err, old;
  for (int n : {8, 16, 32}) {
    err.push_back(std::abs(plate_tip(n, mesh::Split::four, "clamp", true) / 0.75 - 1.0));
    old.push_back(std::abs(plate_tip(n, mesh::Split::four, "pin_two_rows", true) / 0.75 - 1.0));
  }
  for (std::size_t k = 0; k + 1 < err.size(); ++k) {
    EXPECT_GE(order(err[k], err[k + 1]), 1.8) << err[k] << " -> " << err[k + 1];
    EXPECT_LT(order(old[k], old[k + 1]), 1.2) << old[k] << " -> " << old[k + 1];
  }
  EXPECT_LT(err.back(), 5e-4);
  // 2-triangle mesh: its bending-twist coupling (S.15a) makes the symmetric plate not quite a
  // cylinder and the limit is not known in closed form: the order from three grids
  // (Richardson), against the first-order control.
  std::vector<double> d, d_old;
  for (int n : {8, 16, 32}) {
    d.push_back(plate_tip(n, mesh::Split::two, "clamp", true));
    d_old.push_back(plate_tip(n, mesh::Split::two, "pin_two_rows", true));
  }
  EXPECT_GE(order(std::abs(d[0] - d[1]), std::abs(d[1] - d[2])), 1.8)
      << d[0] << " " << d[1] << " " << d[2];
  EXPECT_LT(order(std::abs(d_old[0] - d_old[1]), std::abs(d_old[1] - d_old[2])), 1.2);
}

} // namespace
} // namespace velum::structure
