// Quick variants of the validation cases (validation/<case>/README.md); the full ones run from
// `velum validate`. Each row compares with an exact solution or a published table.
#include "test_common.hpp"
#include "velum/sim/validation_quick.hpp"

#include <limits>

using namespace velum::fluid;
using velum::fluid::testing::expect_all_pass;

TEST(FluidValidationQuick, TaylorGreen2D) {
  expect_all_pass(validation::taylor_green_2d(true));
}
TEST(FluidValidationQuick, Beltrami3D) {
  expect_all_pass(validation::taylor_green_3d(true));
}
TEST(FluidValidationQuick, Poiseuille) {
  expect_all_pass(validation::poiseuille(true));
}
TEST(FluidValidationQuick, FreeStream) {
  expect_all_pass(validation::free_stream(true));
}

TEST(FluidValidationQuick, LidDrivenCavityRe100Coarse) {
  // 32^2 instead of 128^2. Tolerance 2% of the lid speed: the 1% budget of the full case plus 1%
  // for the coarse grid (the 32^2 and 128^2 centreline profiles differ by <= 0.58%, see
  // validation/lid-driven-cavity/README.md). Measured: 0.20% (u), 0.84% (v).
  expect_all_pass(validation::lid_driven_cavity(100.0, 32, 0.02));
}

TEST(FluidValidationQuick, LidDrivenCavityMatchesItsRecordedQuickValues) {
  // What `velum validate --quick` checks: the deviations reported, compared with their record.
  auto rows = validation::run_case("lid-driven-cavity", true);
  velum::sim::compare_with_recorded(rows, "lid-driven-cavity");
  for (const auto& r : rows)
    EXPECT_NE(velum::verdict(r), velum::Verdict::fail) << validation::format_rows({r});
}

TEST(FluidValidation, UnknownCaseSuggestsTheClosestName) {
  try {
    (void)validation::run_case("poiseuile", true);
    FAIL() << "expected velum::Error";
  } catch (const velum::Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'poiseuille'"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(validation::case_names().size(), 5u);
}
