// summary.json says why its analysis window is empty (summary.t_start at or after the end).
#include "run_test_util.hpp"

#include <gtest/gtest.h>

namespace velum::test {
namespace {

std::string swing_case(double t_start) {
  return R"(dimension = 2
[run]
end_time = 0.2
dt = 0.01
[summary]
t_start = )" + std::to_string(t_start) +
         R"(
[[membrane]]
name = "flag"
mesh = { kind = "line", n_nodes = 9, start = [0.0, 0.0], end = [1.0, 0.0] }
mass = { total = 1.0 }
  [[membrane.force]]
  style = "spring/linear"
  k = 100.0
  [[membrane.force]]
  style = "bend/angle"
  kb = 0.1
  [[membrane.force]]
  style = "load/gravity"
  g = [0.0, -1.0]
  [[membrane.bc]]
  kind = "pin"
  patch = "leading_edge"
)";
}

TEST(SummaryWindow, AnEmptyWindowIsExplained) {
  for (double t_start : {0.0, 5.0}) {
    const auto dir = temp_dir("summary_window_" + std::to_string(static_cast<int>(t_start)));
    sim::RunOptions opt;
    opt.case_file = write_case(dir, swing_case(t_start));
    opt.out_dir = dir / "out";
    ASSERT_EQ(sim::run_case(opt), 0);
    const std::string json = slurp(dir / "out" / "summary.json");
    EXPECT_NE(json.find("\"window\""), std::string::npos) << json;
    const bool explained = json.find("are not measured") != std::string::npos;
    EXPECT_EQ(explained, t_start > 1.0) << json;
  }
}

} // namespace
} // namespace velum::test
