// The repulsive contact of membranes (docs/method.md C.7): forces are minus the gradient of
// the pair energy, equal and opposite, found by the cell list exactly as by an O(N²) loop, and
// in a run they keep two membranes from passing through each other. Self-contact: the gradient,
// no net force or torque, the neighbours at rest left out, a fold that bounces back. Walls: the
// gradient and an elastic bounce.
#include "velum/config/load.hpp"
#include "velum/mesh/closest_point.hpp"
#include "velum/mesh/generators.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/contact.hpp"
#include "velum/sim/contact_search.hpp"
#include "velum/sim/simulation.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <random>

using namespace velum;

namespace {

template <int Dim>
std::vector<std::vector<Vec<Dim>>> random_bodies(int n_bodies, int n, double box, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, box);
  std::vector<std::vector<Vec<Dim>>> x(static_cast<std::size_t>(n_bodies));
  for (auto& b : x) {
    b.resize(static_cast<std::size_t>(n));
    for (auto& p : b)
      for (int d = 0; d < Dim; ++d) p[d] = u(gen) - 0.5 * box; // negative bins too
  }
  return x;
}

template <int Dim>
double contact_energy(sim::Contact<Dim>& c, const std::vector<std::vector<Vec<Dim>>>& x,
                      std::vector<std::vector<Vec<Dim>>>& f) {
  std::vector<std::span<const Vec<Dim>>> xs(x.begin(), x.end());
  std::vector<std::span<Vec<Dim>>> fs;
  for (auto& b : f) {
    std::fill(b.begin(), b.end(), Vec<Dim>{});
    fs.emplace_back(b);
  }
  return c.add_forces(xs, fs);
}

template <int Dim>
void check_gradient_and_balance() {
  const double d0 = 0.1, k = 37.0;
  sim::Contact<Dim> c(d0, k);
  auto x = random_bodies<Dim>(3, 60, Dim == 2 ? 0.6 : 0.35, 7);
  auto f = x;
  const double E = contact_energy(c, x, f);
  ASSERT_GT(E, 0.0) << "the random set must have pairs in range";
  // Brute force over all pairs of different bodies.
  double E_ref = 0.0;
  for (std::size_t a = 0; a < x.size(); ++a)
    for (std::size_t b = a + 1; b < x.size(); ++b)
      for (const auto& p : x[a])
        for (const auto& q : x[b]) {
          const double r = norm(p - q);
          if (r < d0) E_ref += 0.5 * k * (d0 - r) * (d0 - r);
        }
  EXPECT_NEAR(E, E_ref, 1e-13 * E_ref);
  // Central-difference gradient at every coordinate, and zero net force and torque.
  Vec<Dim> F{};
  double torque_z = 0.0;
  auto g = f;
  for (std::size_t b = 0; b < x.size(); ++b)
    for (std::size_t i = 0; i < x[b].size(); ++i) {
      F += f[b][i];
      torque_z += x[b][i][0] * f[b][i][1] - x[b][i][1] * f[b][i][0];
      for (int d = 0; d < Dim; ++d) {
        const double eps = 1e-7, x0 = x[b][i][d];
        x[b][i][d] = x0 + eps;
        const double Ep = contact_energy(c, x, g);
        x[b][i][d] = x0 - eps;
        const double Em = contact_energy(c, x, g);
        x[b][i][d] = x0;
        EXPECT_NEAR(-(Ep - Em) / (2 * eps), f[b][i][d],
                    1e-6 * k * d0 + 1e-6 * std::abs(f[b][i][d]));
      }
    }
  for (int d = 0; d < Dim; ++d) EXPECT_NEAR(F[d], 0.0, 1e-12 * k * d0);
  EXPECT_NEAR(torque_z, 0.0, 1e-12 * k * d0);
}

} // namespace

TEST(Contact, ForceIsMinusTheEnergyGradientAndBalanced2D) {
  check_gradient_and_balance<2>();
}
TEST(Contact, ForceIsMinusTheEnergyGradientAndBalanced3D) {
  check_gradient_and_balance<3>();
}

TEST(Contact, NodesOfOneBodyDoNotRepelEachOther) {
  sim::Contact<2> c(1.0, 1.0);
  std::vector<std::vector<Vec2>> x{{Vec2{{0.0, 0.0}}, Vec2{{0.1, 0.0}}}}, f = x;
  EXPECT_EQ(contact_energy(c, x, f), 0.0);
  EXPECT_EQ(f[0][0][0], 0.0);
}

TEST(Contact, BadParametersAreNamed) {
  EXPECT_THROW(sim::Contact<2>(0.0, 1.0), Error);
  EXPECT_THROW(sim::Contact<2>(0.1, -1.0), Error);
}

namespace {
// Two short parallel filaments 0.2 m apart flying at each other at 1 m/s, no fluid.
const char* kCollision = R"(dimension = 2
[run]
end_time = 0.4
dt = 0.001
[contact]
distance = 0.05
stiffness = 2000.0
[[membrane]]
name = "a"
mesh = { kind = "line", n_nodes = 11, start = [0.0, -0.1], end = [1.0, -0.1] }
mass = { total = 0.1 }
initial = { velocity = [0.0, 1.0] }
  [[membrane.force]]
  style = "spring/linear"
  k = 1000.0
[[membrane]]
name = "b"
mesh = { kind = "line", n_nodes = 11, start = [0.0, 0.1], end = [1.0, 0.1] }
mass = { total = 0.1 }
initial = { velocity = [0.0, -1.0] }
  [[membrane.force]]
  style = "spring/linear"
  k = 1000.0
)";
} // namespace

TEST(Contact, TwoMembranesBounceInsteadOfPassingThrough) {
  auto final_gap = [](const std::vector<std::string>& sets) {
    const auto c = config::load_string(sim::case_schema(), kCollision, "collide.toml", sets);
    sim::Simulation<2> run(c, ".");
    while (run.time() < 0.4 - 1e-9) run.step(0.001);
    return run.membranes()[1].model().membrane().positions()[5][1] -
           run.membranes()[0].model().membrane().positions()[5][1];
  };
  EXPECT_GT(final_gap({}), 0.05);                     // bounced back apart
  EXPECT_LT(final_gap({"contact.distance=0"}), -0.5); // without contact: passed through
}

TEST(Contact, OneMembraneWithoutSelfOrWallsIsACaseFileError) {
  std::string text = kCollision;
  text = text.substr(0, text.find("[[membrane]]\nname = \"b\""));
  const auto c = config::load_string(sim::case_schema(), text, "one.toml");
  try {
    sim::Simulation<2> run(c, ".");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("contact.distance"), std::string::npos) << m;
    EXPECT_NE(m.find("one.toml"), std::string::npos) << m;
  }
}

TEST(Contact, MembraneGapProbeMeasuresDistanceAndCrossings) {
  // Parallel at 0.2 m: gap 0.2, no crossing. Then b vertical through a: a's node (0.5, −0.1) is
  // 0.05 from b's line x = 0.55, and exactly one pair of edges crosses.
  auto first_row = [](const std::vector<std::string>& sets) {
    std::string text = kCollision;
    text += "[[probe]]\nname = \"g\"\nmembrane = \"a\"\nquantity = \"membrane_gap\"\n";
    const auto c = config::load_string(sim::case_schema(), text, "gap.toml", sets);
    const auto out = std::filesystem::temp_directory_path() / "velum_test_membrane_gap";
    std::filesystem::create_directories(out);
    sim::Simulation<2> run(c, ".");
    run.run(out);
    std::filesystem::remove_all(out);
    EXPECT_EQ(run.columns()[1], "g.min_distance");
    return std::pair{run.history()[1].front(), run.history()[2].front()};
  };
  const auto parallel = first_row({"run.end_time=0.001"});
  EXPECT_NEAR(parallel.first, 0.2, 1e-12);
  EXPECT_EQ(parallel.second, 0.0);
  const auto crossed =
      first_row({"run.end_time=0.001", "membrane[1].mesh.start=[0.55,-0.55]",
                 "membrane[1].mesh.end=[0.55,0.45]", "membrane[1].initial.velocity=[0.0,0.0]",
                 "membrane[0].initial.velocity=[0.0,0.0]"});
  EXPECT_NEAR(crossed.first, 0.05, 1e-12);
  EXPECT_EQ(crossed.second, 1.0);
}

namespace {

// Every unordered pair (i < j) closer than r, by brute force and by each search.
template <int Dim>
using Pairs = std::vector<std::pair<int, int>>;

template <int Dim>
Pairs<Dim> near_pairs_brute(const std::vector<Vec<Dim>>& x, double r) {
  Pairs<Dim> out;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      if (norm(x[i] - x[j]) < r) out.emplace_back(static_cast<int>(i), static_cast<int>(j));
  return out;
}

template <int Dim, class Visit>
Pairs<Dim> near_pairs(const std::vector<Vec<Dim>>& x, double r, Visit visit) {
  Pairs<Dim> out;
  visit([&](int i, int j) {
    if (norm(x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(j)]) < r)
      out.emplace_back(std::min(i, j), std::max(i, j));
  });
  std::sort(out.begin(), out.end());
  EXPECT_EQ(std::adjacent_find(out.begin(), out.end()), out.end()) << "a pair visited twice";
  return out;
}

template <int Dim>
void check_searches() {
  const double r = 0.07;
  auto x = random_bodies<Dim>(1, 800, Dim == 2 ? 1.0 : 0.5, 11)[0];
  const auto ref = near_pairs_brute<Dim>(x, r);
  ASSERT_GT(ref.size(), 50u);
  sim::CellList<Dim> cells;
  cells.build(x, r);
  EXPECT_EQ(near_pairs<Dim>(x, r, [&](auto f) { cells.for_each_candidate_pair(f); }), ref);
  sim::SortedBins<Dim> bins;
  EXPECT_EQ(near_pairs<Dim>(x, r, [&](auto f) { bins.for_each_candidate_pair(x, r, f); }), ref);
  sim::PointBvh<Dim> bvh;
  bvh.build(x);
  EXPECT_EQ(near_pairs<Dim>(x, r, [&](auto f) { bvh.for_each_candidate_pair(r, f); }), ref);
  // Periodic on the first axis (period 0.5 or 0.35 = the box: points beyond it too): the pairs
  // by their shortest image.
  sim::Periodicity<Dim> per;
  per.origin[0] = -0.5 * (Dim == 2 ? 1.0 : 0.5);
  per.length[0] = Dim == 2 ? 1.0 : 0.5;
  auto xp = x;
  for (std::size_t i = 0; i < xp.size(); i += 3) xp[i][0] += 2.0 * per.length[0]; // unwrapped
  Pairs<Dim> ref_p;
  for (std::size_t i = 0; i < xp.size(); ++i)
    for (std::size_t j = i + 1; j < xp.size(); ++j)
      if (norm(per.image(xp[i] - xp[j])) < r) ref_p.emplace_back(int(i), int(j));
  ASSERT_GT(ref_p.size(), ref.size()); // pairs across the period
  cells.build(xp, r, per);
  Pairs<Dim> got;
  cells.for_each_candidate_pair([&](int i, int j) {
    if (norm(per.image(xp[std::size_t(i)] - xp[std::size_t(j)])) < r)
      got.emplace_back(std::min(i, j), std::max(i, j));
  });
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, ref_p);
  // A sparse set (two clusters far apart) makes the cell list grow its cells; still exact.
  for (std::size_t i = 0; i < x.size() / 2; ++i) x[i][0] += 1e4;
  cells.build(x, r);
  EXPECT_EQ(near_pairs<Dim>(x, r, [&](auto f) { cells.for_each_candidate_pair(f); }),
            near_pairs_brute<Dim>(x, r));
}

} // namespace

TEST(ContactSearch, CellListSortedBinsAndBvhFindExactlyThePairsInRange2D) {
  check_searches<2>();
}
TEST(ContactSearch, CellListSortedBinsAndBvhFindExactlyThePairsInRange3D) {
  check_searches<3>();
}

TEST(ContactSearch, ClosestPointOfATriangleIsTheMinimumOverIt) {
  // Against a fine sampling of the triangle, from points around each Voronoi region.
  const Vec3 a{{0.0, 0.0, 0.0}}, b{{1.0, 0.2, 0.1}}, c{{0.3, 0.9, -0.2}};
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  for (int t = 0; t < 200; ++t) {
    const Vec3 p{{u(gen), u(gen), u(gen) - 0.5}};
    const auto w = mesh::closest_on_triangle(p, a, b, c);
    EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-14);
    const double d = norm(p - (a * w[0] + b * w[1] + c * w[2]));
    double best = 1e300;
    const int n = 200;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double s = double(i) / n, q = double(j) / n;
        best = std::min(best, norm(p - (a * (1 - s - q) + b * s + c * q)));
      }
    EXPECT_LE(d, best + 1e-14);
    EXPECT_GT(d, best - 2e-2); // the sampling's spacing
  }
}

namespace {

// One membrane's self-contact energy and forces.
template <int Dim>
double self_energy(sim::Contact<Dim>& c, const std::vector<Vec<Dim>>& x, std::vector<Vec<Dim>>& f) {
  std::vector<std::vector<Vec<Dim>>> xs{x}, fs{f};
  const double e = contact_energy(c, xs, fs);
  f = fs[0];
  return e;
}

// f = −∂E/∂x of one membrane's contact, by central differences at every node and axis, to
// abs_tol + rel_tol |f|.
template <int Dim>
void expect_minus_self_energy_gradient(sim::Contact<Dim>& c, std::vector<Vec<Dim>> x,
                                       const std::vector<Vec<Dim>>& f, double abs_tol,
                                       double rel_tol) {
  auto g = f;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int d = 0; d < Dim; ++d) {
      const double eps = 1e-7, x0 = x[i][d];
      x[i][d] = x0 + eps;
      const double Ep = self_energy(c, x, g);
      x[i][d] = x0 - eps;
      const double Em = self_energy(c, x, g);
      x[i][d] = x0;
      EXPECT_NEAR(-(Ep - Em) / (2 * eps), f[i][d], abs_tol + rel_tol * std::abs(f[i][d]));
    }
}

// A closed membrane (a circle of 40 nodes, an icosphere of 162) squashed flat along its last
// axis so the two sides come within d0, jittered: the self-contact force is minus the energy
// gradient and sums to no force and no torque.
template <int Dim>
void check_self_gradient_and_balance() {
  mesh::Mesh<Dim> m;
  if constexpr (Dim == 2)
    m = mesh::circle(40, Vec2{{0.1, -0.2}}, 1.0);
  else
    m = mesh::icosphere(2, Vec3{{0.1, -0.2, 0.3}}, 1.0);
  const double d0 = 0.12, k = 50.0;
  sim::Contact<Dim> c(d0, k);
  c.add_self(0, m.topology, m.points, 0.5);
  std::vector<Vec<Dim>> x = m.points, f(x.size());
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (auto& p : x) {
    p[Dim - 1] = 0.3 + 0.04 * (p[Dim - 1] - 0.3);
    for (int d = 0; d < Dim; ++d) p[d] += jitter(gen);
  }
  const double E = self_energy(c, x, f);
  ASSERT_GT(E, 0.0);
  EXPECT_EQ(c.energy().self, E);
  // All (node, cell) pairs by brute force: the search misses none.
  double E_ref = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (const auto& cell : m.topology->cells()) {
      std::array<Vec<Dim>, Dim> v, v0;
      for (int a = 0; a < Dim; ++a) {
        v[static_cast<std::size_t>(a)] = x[static_cast<std::size_t>(cell[a])];
        v0[static_cast<std::size_t>(a)] = m.points[static_cast<std::size_t>(cell[a])];
      }
      auto dist = [](const Vec<Dim>& p, const std::array<Vec<Dim>, Dim>& u) {
        const auto w = mesh::closest_on_cell<Dim>(p, u);
        Vec<Dim> q{};
        for (int a = 0; a < Dim; ++a)
          q += u[static_cast<std::size_t>(a)] * w[static_cast<std::size_t>(a)];
        return norm(p - q);
      };
      if (dist(m.points[i], v0) < 0.5) continue; // neighbours at rest
      const double r = dist(x[i], v);
      if (r < d0) E_ref += 0.5 * k * (d0 - r) * (d0 - r);
    }
  EXPECT_NEAR(E, E_ref, 1e-12 * E_ref);
  Vec<Dim> F{};
  Vec3 T{};
  for (std::size_t i = 0; i < x.size(); ++i) {
    F += f[i];
    Vec3 r{}, fi{};
    for (int d = 0; d < Dim; ++d) {
      r[d] = x[i][d];
      fi[d] = f[i][d];
    }
    T += cross(r, fi);
  }
  expect_minus_self_energy_gradient(c, x, f, 1e-6 * k * d0, 1e-6);
  for (int d = 0; d < Dim; ++d) EXPECT_NEAR(F[d], 0.0, 1e-12 * k * d0);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(T[d], 0.0, 1e-12 * k * d0);
}

} // namespace

TEST(Contact, SelfContactIsMinusTheEnergyGradientWithNoNetForceOrTorque2D) {
  check_self_gradient_and_balance<2>();
}
TEST(Contact, SelfContactIsMinusTheEnergyGradientWithNoNetForceOrTorque3D) {
  check_self_gradient_and_balance<3>();
}

TEST(Contact, TheSelfContactListGivesTheForcesOfAFreshSearchBitForBit) {
  // (C.7b) An icosphere squashed step by step until its poles press into each other, while it
  // drifts and turns: one Contact keeps its Verlet list across the steps (searching again only
  // when a node has moved by a quarter of d0 about the mean), a fresh Contact searches at every
  // step; the forces and energies agree bit for bit, pairs in range coming and going.
  const auto m = mesh::icosphere(2, Vec3{}, 1.0);
  const double d0 = 0.12, k = 50.0;
  sim::Contact<3> kept(d0, k);
  kept.add_self(0, m.topology, m.points, 0.5);
  int in_range_steps = 0;
  for (int step = 0; step <= 200; ++step) {
    const double squash = 1.0 - 0.0049 * step, turn = 0.01 * step;
    std::vector<Vec3> x = m.points;
    for (auto& p : x) {
      p[2] *= squash;
      const double px = p[0], py = p[1];
      p[0] = std::cos(turn) * px - std::sin(turn) * py + 0.003 * step;
      p[1] = std::sin(turn) * px + std::cos(turn) * py;
    }
    std::vector<Vec3> fk(x.size()), ff(x.size());
    sim::Contact<3> fresh(d0, k);
    fresh.add_self(0, m.topology, m.points, 0.5);
    const double ek = self_energy(kept, x, fk), ef = self_energy(fresh, x, ff);
    ASSERT_EQ(ek, ef) << "step " << step;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int d = 0; d < 3; ++d) ASSERT_EQ(fk[i][d], ff[i][d]) << "step " << step;
    in_range_steps += ek > 0.0;
  }
  EXPECT_GT(in_range_steps, 10);
  EXPECT_LT(in_range_steps, 190);
  // The turn moves the nodes by up to 0.01 a step, against the list's allowance of d0/4 = 0.03.
  EXPECT_LT(kept.self_searches(), 100u);
  EXPECT_GT(kept.self_searches(), 40u);
}

TEST(Contact, SelfContactLeavesOutTheCellsNearANodeAtRest) {
  // An icosphere at rest, d0 larger than its edges (≈ 0.32 at level 2): with the exclusion 2 d0
  // no pair is in range; with an exclusion below the shortest edge only the cells holding each
  // node are left out and the cells around it repel it.
  const auto m = mesh::icosphere(2, Vec3{}, 1.0);
  const double d0 = 0.4;
  std::vector<Vec3> f(m.points.size());
  sim::Contact<3> wide(d0, 1.0);
  wide.add_self(0, m.topology, m.points, 2 * d0);
  EXPECT_EQ(self_energy(wide, m.points, f), 0.0);
  sim::Contact<3> narrow(d0, 1.0);
  narrow.add_self(0, m.topology, m.points, 1e-3);
  EXPECT_GT(self_energy(narrow, m.points, f), 0.0);
  // The excluded sets against brute force: (node, cell) pairs closer than the exclusion at rest.
  for (double ex : {1e-3, 0.3, 0.8}) {
    std::size_t expected = 0;
    for (std::size_t i = 0; i < m.points.size(); ++i)
      for (const auto& cell : m.topology->cells()) {
        const auto& a = m.points[static_cast<std::size_t>(cell[0])];
        const auto& b = m.points[static_cast<std::size_t>(cell[1])];
        const auto& cc = m.points[static_cast<std::size_t>(cell[2])];
        const auto w = mesh::closest_on_triangle(m.points[i], a, b, cc);
        expected += norm(m.points[i] - (a * w[0] + b * w[1] + cc * w[2])) < ex;
      }
    sim::Contact<3> c(d0, 1.0);
    c.add_self(0, m.topology, m.points, ex);
    EXPECT_EQ(c.excluded_pairs(0), expected) << "exclusion " << ex;
  }
  // Each node is in 5 or 6 cells, all left out at any exclusion.
  EXPECT_EQ(narrow.excluded_pairs(0), 3 * m.topology->cells().size());
}

namespace {

// Velocity Verlet of unit-mass nodes under the contact force alone.
template <int Dim>
struct Verlet {
  sim::Contact<Dim>& c;
  std::vector<Vec<Dim>> x, v, f;
  double energy() {
    double e = self_energy(c, x, f);
    for (const auto& q : v) e += 0.5 * dot(q, q);
    return e;
  }
  void step(double dt) {
    self_energy(c, x, f);
    for (std::size_t i = 0; i < x.size(); ++i) {
      v[i] += f[i] * (0.5 * dt);
      x[i] += v[i] * dt;
    }
    self_energy(c, x, f);
    for (std::size_t i = 0; i < x.size(); ++i) v[i] += f[i] * (0.5 * dt);
  }
};

} // namespace

namespace {

// A 2D line of 41 nodes 0.05 apart folded into a hairpin: arms 0.3 apart at rest along x,
// closing at 1 m/s each, under self-contact alone (d0 = 0.1, k = 1000, unit masses) for 0.4 s
// at step dt. Returns the relative energy error at the end; `closest` the smallest gap between
// the arms' middle nodes, `final_gap` the gap at the end, `P` the momentum.
double folded_line(double dt, double& closest, double& final_gap, Vec2& P) {
  std::vector<Vec2> rest;
  for (int i = 0; i <= 20; ++i) rest.push_back(Vec2{{0.05 * (20 - i), 0.15}});
  for (int i = 1; i <= 20; ++i) rest.push_back(Vec2{{0.05 * i, -0.15}});
  std::vector<std::array<int, 2>> cells;
  for (int i = 0; i + 1 < static_cast<int>(rest.size()); ++i) cells.push_back({i, i + 1});
  const auto topo = mesh::Topology<2>::from_cells(static_cast<int>(rest.size()), cells);
  // The bend (the nodes near i = 20) is where the arms meet at rest: 0.2 keeps its cells out.
  sim::Contact<2> c(0.1, 1000.0);
  c.add_self(0, topo, rest, 0.2);
  Verlet<2> run{c, rest, std::vector<Vec2>(rest.size()), std::vector<Vec2>(rest.size())};
  for (std::size_t i = 0; i < rest.size(); ++i)
    if (i + 4 < 20 || i > 24) run.v[i][1] = rest[i][1] > 0 ? -1.0 : 1.0;
  const double e0 = run.energy();
  closest = 1.0;
  const int n = static_cast<int>(std::lround(0.4 / dt));
  for (int k = 0; k < n; ++k) {
    run.step(dt);
    closest = std::min(closest, run.x[5][1] - run.x[35][1]);
  }
  P = Vec2{};
  for (const auto& q : run.v) P += q;
  final_gap = run.x[5][1] - run.x[35][1];
  return std::abs(run.energy() - e0) / e0;
}

} // namespace

TEST(Contact, AFoldedLineBouncesOffItselfWithMomentumKeptAndEnergyToSecondOrder) {
  // The arms approach to within d0, turn back and leave; no node of one arm passes the
  // other's line; the momentum stays zero to round-off; the energy error of velocity Verlet
  // falls as dt² (measured 1.4e-3 at dt = 1e-3).
  double closest = 0.0, gap = 0.0;
  Vec2 P{};
  const double e1 = folded_line(1e-3, closest, gap, P);
  EXPECT_NEAR(P[0], 0.0, 1e-12);
  EXPECT_NEAR(P[1], 0.0, 1e-12);
  EXPECT_GT(closest, 0.0) << "the arms passed through each other";
  EXPECT_LT(closest, 0.1) << "the arms never came into range";
  EXPECT_GT(gap, 0.3) << "the arms did not bounce back apart";
  const double e2 = folded_line(5e-4, closest, gap, P);
  EXPECT_LT(e1, 2e-3);
  EXPECT_NEAR(e1 / e2, 4.0, 1.0) << e1 << " " << e2;
}

TEST(Contact, AWallPushesNodesBackElastically) {
  // Gradient: W = k/2 (d0 − r)² with r the distance from the plane y = −0.5, normal +y, and
  // from y = 0.5, normal −y. A node flying at 1 m/s at the lower wall comes back at 1 m/s (to
  // the dt² error of velocity Verlet), having come to r = d0 − v sqrt(m/k).
  const double d0 = 0.1, k = 400.0;
  sim::Contact<2> c(d0, k);
  c.add_wall({.axis = 1, .position = -0.5, .normal = 1.0});
  c.add_wall({.axis = 1, .position = 0.5, .normal = -1.0});
  std::vector<Vec2> x{Vec2{{0.2, -0.45}}, Vec2{{0.0, 0.47}}, Vec2{{0.0, 0.0}}}, f(3);
  const double E = self_energy(c, x, f);
  EXPECT_NEAR(E, 0.5 * k * (0.05 * 0.05 + 0.07 * 0.07), 1e-12);
  EXPECT_EQ(c.energy().walls, E);
  expect_minus_self_energy_gradient(c, x, f, 1e-6 * k * d0, 0.0);
  auto bounce = [&](double dt, double& lowest) {
    Verlet<2> run{c, {Vec2{{0.0, -0.2}}}, {Vec2{{0.0, -1.0}}}, {Vec2{}}};
    lowest = 1.0;
    for (int n = 0; n < static_cast<int>(std::lround(0.5 / dt)); ++n) {
      run.step(dt);
      lowest = std::min(lowest, run.x[0][1]);
    }
    return run.v[0][1] - 1.0;
  };
  double lowest = 0.0;
  const double e1 = bounce(5e-4, lowest);
  EXPECT_NEAR(lowest + 0.5, d0 - 1.0 / std::sqrt(k), 1e-4);
  const double e2 = bounce(2.5e-4, lowest);
  // Below (ω dt)² with ω = sqrt(k) = 20 1/s, and falling with dt: by 2.5 from dt = 5e-4 to
  // 2.5e-4 (the entry and exit at r = d0, where the force's slope jumps, fall between steps,
  // so the dt² constant depends on the phase).
  EXPECT_LT(std::abs(e1), 1e-4);
  EXPECT_LT(std::abs(e2), 0.5 * std::abs(e1)) << e1 << " " << e2;
}

namespace {
// The first filament of kCollision alone.
std::string one_membrane() {
  const std::string text = kCollision;
  return text.substr(0, text.find("[[membrane]]\nname = \"b\""));
}

std::string case_error(const std::string& text, const std::vector<std::string>& sets) {
  const auto c = config::load_string(sim::case_schema(), text, "c.toml", sets);
  try {
    sim::Simulation<2> run(c, ".");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST(Contact, SelfAndWallKeysAreCheckedWithTheCase) {
  const std::string one = one_membrane();
  EXPECT_EQ(case_error(one, {"contact.self=true"}), ""); // one membrane with self-contact
  const std::string exclusion = case_error(kCollision, {"contact.self_exclusion=0.1"});
  EXPECT_NE(exclusion.find("contact.self_exclusion"), std::string::npos) << exclusion;
  const std::string walls = case_error(one, {"contact.walls=true"});
  EXPECT_NE(walls.find("contact.walls"), std::string::npos) << walls;
  EXPECT_NE(walls.find("no fluid"), std::string::npos) << walls;
}
