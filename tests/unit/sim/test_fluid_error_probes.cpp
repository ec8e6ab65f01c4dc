// The probes over the whole fluid grid (fluid_error, poiseuille_error, fluid_divergence) and the
// keys that feed them (fluid.initial_field, the poiseuille inflow profile): their columns, their
// values on runs whose errors are known, and the set-ups they refuse at their keys.
#include "velum/config/load.hpp"
#include "velum/fluid/exact_solutions.hpp"
#include "velum/fluid/fluid_schema.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/simulation.hpp"

#include "run_test_util.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace velum;

namespace {

// A 2D Taylor–Green vortex of amplitude 0.5 on a 16² periodic 2π box, four steps of dt = 0.05,
// and the probes or fluid keys `extra`.
std::string taylor_green_case(const std::string& extra, const std::string& field = "taylor-green") {
  return R"(dimension = 2
[run]
end_time = 0.2
dt = 0.05
probe_every = 1
output_interval = 1.0
[fluid]
nu = 0.1
viscous_solver = "exact"
grid = { cells = [16, 16], length = [6.283185307179586, 6.283185307179586] }
  [fluid.fft]
  rigor = "estimate"
  wisdom = "none"
  [fluid.initial_field]
  kind = ")" +
         field + R"("
  amplitude = 0.5
)" + extra;
}

config::Node load(const std::string& text) {
  return config::load_string(sim::case_schema(), text, "case.toml");
}

std::string error_of(const std::string& text) {
  return test::error_of([&] { sim::Simulation<2> s(load(text), ".", sim::Build::check); });
}

} // namespace

TEST(FluidErrorProbes, ColumnsAndDefaultPrefixes) {
  sim::Simulation<2> s(load(taylor_green_case(R"(
[[probe]]
quantity = "fluid_error"
solution = "taylor-green"
[[probe]]
quantity = "fluid_divergence"
)")),
                       ".", sim::Build::check);
  const std::vector<std::string> want{"time",
                                      "fluid_error.u_l2",
                                      "fluid_error.u_max",
                                      "fluid_error.p_l2",
                                      "fluid_error.p_max",
                                      "fluid_error.speed",
                                      "fluid_divergence.max",
                                      "fluid_divergence.number"};
  EXPECT_EQ(s.columns(), want);
}

TEST(FluidErrorProbes, ATaylorGreenRunStartsExactAndStaysClose) {
  // From the exact field (p from t = −dt/2) the error at t = 0 is round-off; after four steps it
  // is the scheme's, small against U = 0.5 on 16², and the divergence stays round-off.
  const auto c = load(taylor_green_case(R"(
[[probe]]
name = "err"
quantity = "fluid_error"
solution = "taylor-green"
[[probe]]
name = "semi"
quantity = "fluid_error"
solution = "taylor-green"
semi_discrete = true
[[probe]]
name = "div"
quantity = "fluid_divergence"
)"));
  sim::Simulation<2> s(c, ".");
  s.run(test::temp_dir("fluid_error_tg"));
  const auto& u = s.history("err.u_l2");
  ASSERT_EQ(u.size(), 5u);
  EXPECT_LT(u.front(), 1e-16);
  EXPECT_LT(s.history("err.p_l2").front(), 1e-16);
  EXPECT_LT(s.history("err.u_max").front(), 1e-15);
  EXPECT_GT(u.back(), 0.0);
  EXPECT_LT(u.back(), 1e-3 * 0.5);
  EXPECT_GE(s.history("err.u_max").back(), u.back());
  EXPECT_LT(s.history("err.p_l2").back(), 0.05 * 0.5 * 0.5 / 4); // 5 % of U²/4 on 16²
  EXPECT_EQ(s.history("err.speed").back(), 0.5);
  // The semi-discrete solution decays by κ: a different (here smaller) velocity error, the same
  // pressure error.
  EXPECT_NE(s.history("semi.u_l2").back(), u.back());
  EXPECT_EQ(s.history("semi.p_l2").back(), s.history("err.p_l2").back());
  for (double d : s.history("div.number")) EXPECT_LT(d, 1e-13);
}

TEST(FluidErrorProbes, AUniformStreamHasNoError) {
  const auto c = load(R"(dimension = 2
[run]
end_time = 0.1
dt = 0.02
probe_every = 1
output_interval = 1.0
[fluid]
nu = 0.01
initial_velocity = [1.0, 0.25]
grid = { cells = [16, 8], length = [2.0, 1.0] }
  [fluid.fft]
  rigor = "estimate"
  wisdom = "none"
  [fluid.bc]
  x_min = { kind = "inflow", velocity = [1.0, 0.25] }
  x_max = { kind = "outflow" }
[[probe]]
name = "err"
quantity = "fluid_error"
)");
  sim::Simulation<2> s(c, ".");
  s.run(test::temp_dir("fluid_error_uniform"));
  EXPECT_DOUBLE_EQ(s.history("err.speed").back(), std::sqrt(1.0625));
  for (double e : s.history("err.u_max")) EXPECT_LT(e, 1e-14);
}

TEST(FluidErrorProbes, AChannelFedByItsProfileKeepsIt) {
  // 16 × 8 cells, 2 × 1 m, walls on y, the poiseuille inflow of speed 1 (a = 4) and an outflow,
  // from rest: by t = 8 the channel carries the profile and the pressure gradient dp/dx = −2νa;
  // the poiseuille_error probe reads U = a H²/4 and 2νa.
  const std::string text = R"(dimension = 2
[run]
end_time = 8.0
dt = 0.01
probe_every = 100
output_interval = 1.0
[fluid]
nu = 1.0
grid = { cells = [16, 8], length = [2.0, 1.0] }
  [fluid.fft]
  rigor = "estimate"
  wisdom = "none"
  [fluid.bc]
  x_min = { kind = "inflow", profile = "poiseuille", velocity = [1.0, 0.0] }
  x_max = { kind = "outflow" }
  y_min = { kind = "wall" }
  y_max = { kind = "wall" }
[[probe]]
name = "ch"
quantity = "poiseuille_error"
)";
  const auto c = load(text);
  // The face's profile: (F.28) with a = 4 U/H².
  const auto grid = fluid::grid_from_config<2>(c["fluid"]);
  const double h = 1.0 / 8;
  for (const double y : {0.5 * h, 3.5 * h, 7.5 * h})
    EXPECT_DOUBLE_EQ(grid.face(0, 0).profile(Vec<2>{{0.0, y}}, 0.0)[0],
                     fluid::poiseuille_profile(y, 4.0, 1.0, h));
  sim::Simulation<2> s(c, ".");
  s.run(test::temp_dir("poiseuille_fed"));
  EXPECT_EQ(s.history("ch.speed").back(), 1.0);
  EXPECT_EQ(s.history("ch.drive").back(), 8.0);
  EXPECT_GT(s.history("ch.u_max").front(), 0.1); // the projected rest state
  EXPECT_LT(s.history("ch.u_max").back(), 1e-9);
  EXPECT_LT(s.history("ch.cross_max").back(), 1e-9);
  EXPECT_LT(s.history("ch.dpdx_max").back(), 1e-9 * 8.0);
}

TEST(FluidErrorProbes, SetUpsTheyCannotCompareAreRefusedAtTheirKeys) {
  const std::string probe = "[[probe]]\nquantity = \"fluid_error\"\nsolution = ";
  EXPECT_NE(error_of(taylor_green_case(probe + "\"abc\"\n")).find("compares with the exact decay"),
            std::string::npos);
  EXPECT_NE(error_of(taylor_green_case(probe + "\"uniform\"\nsemi_discrete = true\n"))
                .find("the uniform stream has no space-discrete form"),
            std::string::npos);
  EXPECT_NE(error_of(taylor_green_case("[[probe]]\nquantity = \"poiseuille_error\"\n"))
                .find("poiseuille_error needs a channel"),
            std::string::npos);
  EXPECT_NE(error_of(taylor_green_case("", "abc")).find("the ABC flow is a 3D field"),
            std::string::npos);
  std::string both = taylor_green_case("");
  both.replace(both.find("nu = 0.1\n"), 9, "nu = 0.1\ninitial_velocity = [1.0, 0.0]\n");
  EXPECT_NE(error_of(both).find("an initial velocity would be ignored"), std::string::npos)
      << error_of(both);
  const std::string no_walls = R"(dimension = 2
[run]
end_time = 0.1
dt = 0.01
[fluid]
grid = { cells = [8, 8], length = [1.0, 1.0] }
  [fluid.bc]
  x_min = { kind = "inflow", profile = "poiseuille", velocity = [1.0, 0.0] }
  x_max = { kind = "outflow" }
)";
  EXPECT_NE(error_of(no_walls).find("a poiseuille inflow needs a channel"), std::string::npos)
      << error_of(no_walls);
}
