// sim::ShapeGuard, the blow-up guard: a non-finite position and an edge stretched beyond
// run.max_stretch are reported with step, time, membrane and element; a state within the
// limits passes.
#include "velum/config/load.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/shape_guard.hpp"
#include "velum/sim/simulation.hpp"

#include "run_test_util.hpp"

#include <gtest/gtest.h>
#include <limits>
#include <string>

using namespace velum;

namespace {
const char* kRing = R"(dimension = 2
[run]
end_time = 1.0
dt = 0.001
[[membrane]]
name = "ring"
mesh = { kind = "circle", n_nodes = 20, radius = 1.0 }
mass = { total = 1.0 }
  [[membrane.force]]
  style = "spring/linear"
  k = 1.0
)";
} // namespace

TEST(ShapeGuard, NamesTheNonFiniteNodeAndTheOverStretchedEdge) {
  const auto c = config::load_string(sim::case_schema(), kRing, "ring.toml");
  sim::Simulation<2> s(c, ".");
  const sim::ShapeGuard<2> guard(s.membranes(), 1.5);
  EXPECT_NO_THROW(guard.check(s.membranes(), 7, 0.25));

  auto& x = s.membranes()[0].model().membrane().positions();
  const Vec2 x0 = x[0];
  x[0] = x0 * 1.2; // edges 0-1 and 19-0 longer, within 1.5 × their rest length
  EXPECT_NO_THROW(guard.check(s.membranes(), 7, 0.25));
  x[0] = x0 * 2.0;
  const std::string stretched = test::error_of([&] { guard.check(s.membranes(), 7, 0.25); });
  EXPECT_NE(stretched.find("the state blew up at step 7 (t = 0.25 s): membrane 'ring' edge"),
            std::string::npos)
      << stretched;
  EXPECT_NE(stretched.find("run.max_stretch = 1.5"), std::string::npos) << stretched;

  x[3][1] = std::numeric_limits<double>::quiet_NaN();
  const std::string nan = test::error_of([&] { guard.check(s.membranes(), 8, 0.5); });
  EXPECT_NE(nan.find("at step 8 (t = 0.5): membrane 'ring' node 3 has position y = nan"),
            std::string::npos)
      << nan;

  const sim::ShapeGuard<2> finite_only(s.membranes(), 0.0); // run.max_stretch = 0
  x[3][1] = x0[1];
  EXPECT_NO_THROW(finite_only.check(s.membranes(), 9, 0.75));
}
