// The step estimate of a membrane viscosity on a membrane moved with the fluid (docs/method/
// ibm.md (I.27c)): the red cell of cases/rbc-shear.toml with a `damping/membrane` term runs
// below the estimate C_η ρ h³/γ_C and blows up at 3.3 times it, where the log has warned.
#include "run_test_util.hpp"
#include "velum/core/error.hpp"
#include "velum/sim/commands.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace velum;
using velum::test::options;
using velum::test::slurp;
using velum::test::temp_dir;

namespace {

const std::filesystem::path kSource = std::filesystem::path(VELUM_SOURCE_DIR);

// The cell of cases/rbc-shear.toml with η_m = 0.042 pN s/µm (Boussinesq number η_m/(η R0) = 1)
// run for `steps` steps of `dt`; returns the exit code and the log.
int run_cell(double dt, int steps, std::string& log) {
  const auto out = temp_dir(fmt::format("membrane_viscosity_step_{}", dt));
  const auto file = out.parent_path() / fmt::format("membrane_viscosity_step_{}.toml", dt);
  {
    std::ifstream in(kSource / "cases/rbc-shear.toml");
    std::ofstream case_file(file);
    case_file << in.rdbuf()
              << "\n[[membrane.force]]\nstyle = \"damping/membrane\"\neta_m = 0.042\n";
  }
  const auto mesh = kSource / "validation/rbc-shear/rbc-level3.vtk";
  int rc = 0;
  try { // a blow-up ends the run with velum::Error (the CFL check)
    rc = sim::run_case(
        options(file, out,
                {fmt::format("membrane[0].mesh.path=\"{}\"", mesh.string()),
                 fmt::format("run.dt={}", dt), fmt::format("run.end_time={}", dt * steps),
                 fmt::format("run.output_interval={}", dt * steps)}));
  } catch (const Error&) {
    rc = 1;
  }
  log = slurp(out / "log.txt");
  std::filesystem::remove(file);
  return rc;
}

} // namespace

TEST(MembraneViscosityStep, RunsBelowItsEstimateAndBlowsUpAboveIt) {
  // h = 0.652 µm, ρ = 5.26e-7 pN s²/µm⁴, γ_C = 4 η_m/√3 = 0.097 pN s/µm: the estimate 6.0e-6 s.
  std::string log;
  EXPECT_EQ(run_cell(5e-6, 600, log), 0) << log;
  EXPECT_THAT(log, testing::HasSubstr("for its membrane viscosity (I.27c)"));
  EXPECT_THAT(log, testing::Not(testing::HasSubstr("exceeds the step estimate of its membrane")));
  EXPECT_NE(run_cell(2e-5, 600, log), 0) << "no blow-up at 3.3 times the estimate";
  EXPECT_THAT(log, testing::HasSubstr("exceeds the step estimate of its membrane viscosity"));
}
