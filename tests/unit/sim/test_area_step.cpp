// The step estimate of a global area penalty on a membrane moved with the fluid (docs/method/
// ibm.md (I.27b)): the red cell of cases/rbc-shear.toml, its area/global kA raised, runs below the
// estimate and blows up at twice the estimate, where the log has warned; the estimate of the
// membrane's local stiffness (I.27) stays above both steps and does not see it.
#include "run_test_util.hpp"
#include "velum/core/error.hpp"
#include "velum/sim/commands.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

using namespace velum;
using velum::test::options;
using velum::test::slurp;
using velum::test::temp_dir;

namespace {

const std::filesystem::path kCase =
    std::filesystem::path(VELUM_SOURCE_DIR) / "cases/rbc-shear.toml";

// Runs the cell to t = 0.03 s (the unstable steps below blow up by t = 0.027 s); returns the
// exit code and the log.
int run_cell(double ka, double dt, std::string& log) {
  const auto out = temp_dir(fmt::format("area_step_{}_{}", ka, dt));
  int rc = 0;
  try { // a blow-up ends the run with velum::Error (the CFL check)
    rc = sim::run_case(
        options(kCase, out,
                {fmt::format("membrane[0].force[3].kA={}", ka), fmt::format("run.dt={}", dt),
                 "run.end_time=0.03", "run.output_interval=0.03"}));
  } catch (const Error&) {
    rc = 1;
  }
  log = slurp(out / "log.txt");
  return rc;
}

} // namespace

TEST(AreaStep, AGlobalAreaPenaltyRunsBelowItsEstimateAndBlowsUpAboveIt) {
  // (I.27b) C_A μ R/kA: 1.56e-4 s at kA = 2000 pN/µm, 2.6e-5 s at 12000; (I.27): 5.8e-4 s and more.
  for (const auto& [ka, stable, unstable] :
       {std::tuple{2000.0, 1e-4, 2e-4}, std::tuple{12000.0, 2.5e-5, 5e-5}}) {
    SCOPED_TRACE(ka);
    std::string log;
    EXPECT_EQ(run_cell(ka, stable, log), 0) << log;
    EXPECT_THAT(log, testing::Not(testing::HasSubstr("exceeds the step estimate of its area")));
    EXPECT_THAT(log, testing::Not(testing::HasSubstr("exceeds the explicit coupling's estimate")));
    EXPECT_NE(run_cell(ka, unstable, log), 0) << "no blow-up at twice the estimate";
    EXPECT_THAT(log, testing::HasSubstr("exceeds the step estimate of its area/global penalty"));
    EXPECT_THAT(log, testing::Not(testing::HasSubstr("exceeds the explicit coupling's estimate")));
  }
}
