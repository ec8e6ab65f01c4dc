// Self-intersection check (flag validation): exact answers on single triangle pairs,
// a flat sheet (none, gap = the search radius), a folded sheet (gap = the fold's gap), a sheet
// that passes through itself (found), and the hash grid against the O(n²) loop.
#include "velum/mesh/self_intersection.hpp"

#include "velum/mesh/generators.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace velum;
using namespace velum::mesh;

namespace {

using Tri = std::array<Vec3, 3>;

Tri tri(Vec3 a, Vec3 b, Vec3 c) {
  return {a, b, c};
}

// A strip s in [0, len] x t in [0, 1] (nx x 2 cells, four triangles each) mapped onto the
// extrusion along y of a curve (x(s), z(s)).
template <class Curve>
Mesh<3> strip(int nx, double len, Curve curve) {
  auto m = rectangle(nx, 2, {}, Vec3{{len, 0.0, 0.0}}, Vec3{{0.0, 1.0, 0.0}}, Split::four);
  for (auto& p : m.points) {
    const auto [x, z] = curve(p[0]);
    p = Vec3{{x, p[1], z}};
  }
  return m;
}

SelfIntersectionOptions radius(double r, std::vector<Vec3> rest = {}) {
  SelfIntersectionOptions o;
  o.min_rest_separation = r;
  o.rest = std::move(rest);
  return o;
}

} // namespace

TEST(TrianglePair, CrossingTouchingAndSeparated) {
  const Tri a = tri({{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}});
  // pierces a's interior
  EXPECT_TRUE(triangles_intersect(a, tri({{0.2, 0.2, -1}}, {{0.2, 0.2, 1}}, {{0.3, 0.5, 1}})));
  // touches a's edge with a vertex
  EXPECT_TRUE(triangles_intersect(a, tri({{0.5, 0.5, 0}}, {{1, 1, 1}}, {{1, 1, -1}})));
  // coplanar overlap where only edges cross (no vertex inside the other triangle)
  EXPECT_TRUE(triangles_intersect(a, tri({{0.1, -0.5, 0}}, {{0.2, 2, 0}}, {{0.3, -0.5, 0}})));
  // parallel copy 0.25 above: apart by exactly 0.25
  const Tri b = tri({{0, 0, 0.25}}, {{1, 0, 0.25}}, {{0, 1, 0.25}});
  EXPECT_FALSE(triangles_intersect(a, b));
  EXPECT_NEAR(triangle_distance(a, b), 0.25, 1e-15);
  // edge-edge closest pair: a's hypotenuse vs a segment-like triangle beyond it
  const Tri c = tri({{1, 1, -1}}, {{1, 1, 1}}, {{2, 2, 0}});
  EXPECT_NEAR(triangle_distance(a, c), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(triangle_distance(a, tri({{0.2, 0.2, -1}}, {{0.2, 0.2, 1}}, {{0.3, 0.5, 1}})), 0.0);
}

TEST(SelfIntersection, FlatSheetHasNoneAndGapEqualsTheRadius) {
  // Inclined like the flag (0.1π): the nodes are coplanar only up to round-off, which must not
  // produce false hits between coplanar triangles.
  const double a = 0.1 * std::numbers::pi;
  const auto m = rectangle(16, 16, Vec3{{0, 0, -0.5}}, Vec3{{std::cos(a), std::sin(a), 0}},
                           Vec3{{0, 0, 1}}, Split::four);
  const auto r = self_intersection(m, radius(0.2));
  EXPECT_EQ(r.n_intersections, 0);
  EXPECT_DOUBLE_EQ(r.min_gap, 0.2); // no pair far apart at rest is nearer than its rest distance
  EXPECT_GT(r.n_candidates, 0);
}

TEST(SelfIntersection, FoldedSheetReportsTheFoldGap) {
  // Straight 0..2, a half circle of radius g/2, straight back above: the two legs are g apart.
  const double g = 0.1, pi = std::numbers::pi, arc = pi * g / 2;
  const auto curve = [&](double s) -> std::pair<double, double> {
    if (s <= 2.0) return {s, 0.0};
    if (s <= 2.0 + arc) {
      const double a = (s - 2.0) / (g / 2);
      return {2.0 + (g / 2) * std::sin(a), (g / 2) * (1.0 - std::cos(a))};
    }
    return {2.0 - (s - 2.0 - arc), g};
  };
  const double len = 4.0 + arc;
  const auto rest = rectangle(128, 2, {}, Vec3{{len, 0, 0}}, Vec3{{0, 1, 0}}, Split::four).points;
  const auto m = strip(128, len, curve);
  const auto r = self_intersection(m, radius(0.5, rest));
  EXPECT_EQ(r.n_intersections, 0);
  // The legs are flat: the gap is g up to the nodes on the bent arc (its chord sag).
  EXPECT_NEAR(r.min_gap, g, 0.01 * g);
  EXPECT_GE(r.closest[0], 0);
}

TEST(SelfIntersection, SheetThroughItselfIsFound) {
  // Extruded prolate cycloid x = s + 2 sin s, z = 2 cos s: it crosses itself (2 sin u = u).
  const auto m = strip(96, 2.0 * std::numbers::pi, [](double s) -> std::pair<double, double> {
    return {s + 2.0 * std::sin(s), 2.0 * std::cos(s)};
  });
  const auto rest =
      rectangle(96, 2, {}, Vec3{{2.0 * std::numbers::pi, 0, 0}}, Vec3{{0, 1, 0}}, Split::four)
          .points;
  const auto r = self_intersection(m, radius(0.3, rest));
  // the crossing line runs across the full width (t in [0, 1]): several pairs per cell row
  EXPECT_GE(r.n_intersections, 4);
  EXPECT_EQ(r.min_gap, 0.0);
  ASSERT_FALSE(r.pairs.empty());
  const auto& c = m.topology->cells();
  const Tri a = {m.points[static_cast<std::size_t>(c[r.pairs[0][0]][0])],
                 m.points[static_cast<std::size_t>(c[r.pairs[0][0]][1])],
                 m.points[static_cast<std::size_t>(c[r.pairs[0][0]][2])]};
  const Tri b = {m.points[static_cast<std::size_t>(c[r.pairs[0][1]][0])],
                 m.points[static_cast<std::size_t>(c[r.pairs[0][1]][1])],
                 m.points[static_cast<std::size_t>(c[r.pairs[0][1]][2])]};
  EXPECT_TRUE(triangles_intersect(a, b));
}

TEST(SelfIntersection, HashGridFindsWhatTheFullLoopFinds) {
  // A crumpled sheet: random node displacements of the order of the mesh spacing.
  auto m = rectangle(12, 12, {}, Vec3{{1, 0, 0}}, Vec3{{0, 1, 0}}, Split::two);
  const auto rest = m.points;
  std::mt19937 gen(7);
  std::normal_distribution<double> n(0.0, 0.06);
  for (auto& p : m.points)
    for (int d = 0; d < 3; ++d) p[d] += n(gen);
  const double rr = 0.15;
  const auto r = self_intersection(m, radius(rr, rest));
  const auto& c = m.topology->cells();
  long hits = 0;
  double gap = rr, rest_d = 0.0;
  for (const auto& e : m.topology->edges())
    rest_d = std::max(
        rest_d, norm(rest[static_cast<std::size_t>(e.a)] - rest[static_cast<std::size_t>(e.b)]));
  auto get = [&](const std::vector<Vec3>& x, std::size_t f) {
    return Tri{x[static_cast<std::size_t>(c[f][0])], x[static_cast<std::size_t>(c[f][1])],
               x[static_cast<std::size_t>(c[f][2])]};
  };
  for (std::size_t f = 0; f < c.size(); ++f)
    for (std::size_t g = f + 1; g < c.size(); ++g) {
      bool shared = false;
      for (int a : c[f])
        for (int b : c[g]) shared = shared || a == b;
      if (shared) continue;
      const double d = triangle_distance(get(m.points, f), get(m.points, g));
      if (d == 0.0) ++hits;
      Vec3 cf{}, cg{};
      for (int k = 0; k < 3; ++k) {
        cf += rest[static_cast<std::size_t>(c[f][static_cast<std::size_t>(k)])] / 3.0;
        cg += rest[static_cast<std::size_t>(c[g][static_cast<std::size_t>(k)])] / 3.0;
      }
      if (norm(cf - cg) >= rr + 2.0 * rest_d) gap = std::min(gap, d);
    }
  EXPECT_GT(hits, 0); // the crumpling is strong enough to make the test meaningful
  EXPECT_EQ(r.n_intersections, hits);
  EXPECT_DOUBLE_EQ(r.min_gap, gap);
}
