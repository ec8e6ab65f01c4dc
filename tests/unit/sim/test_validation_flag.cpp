// Quick coarse variant of the flag validation (L/h = 12): the 3D coupled solver must keep
// flapping and never intersect itself, and each value matches its recorded value
// (validation/flag-huang-sung2010/quick-reference.csv; the full check is `velum validate
// flag-huang-sung2010`, L/h = 32, 5 % against Huang & Sung).
// The case is data (validation/flag-huang-sung2010/validate.toml), judged against its
// reference.csv as `velum validate` does.
#include "velum/sim/validation_case_file.hpp"
#include "velum/sim/validation_checker.hpp"
#include "velum/sim/validation_data.hpp"
#include "velum/sim/validation_quick.hpp"

#include <gtest/gtest.h>

TEST(ValidationFlagQuick, FlagFlapsWithoutSelfIntersection) {
  using namespace velum::sim;
  const auto dir = validation_case_dir("flag-huang-sung2010");
  auto rows = judge_case("flag-huang-sung2010", measure_validation_case(dir, true));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(velum::verdict(rows[2]), velum::Verdict::pass) << "no self-intersection";
  // St within 20 % of the published 0.263 at this coarse grid (0.223 measured).
  EXPECT_NEAR(rows[1].value, 0.263, 0.2 * 0.263);
  // The flapping must be sustained: a peak-to-peak trailing-edge excursion of at least 0.4 L
  // over the analysed period (0.56 L measured; at L/h = 8 the flutter decays below 0.2 L).
  EXPECT_GT(rows[0].value, 0.4);
  // The gap between parts 0.1 L apart at rest never closes.
  EXPECT_GT(rows[3].value, 0.0);
  velum::sim::compare_with_recorded(rows, "flag-huang-sung2010");
  for (const auto& r : rows) {
    RecordProperty(r.quantity, std::to_string(r.value));
    EXPECT_NE(velum::verdict(r), velum::Verdict::fail) << velum::format_rows({r});
  }
}
