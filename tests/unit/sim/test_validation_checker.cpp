// The checker (sim/validation_checker.hpp): a measured number judged against its reference line
// gives the row the row builders give; missing lines and unusable runs fail, never pass.
#include "velum/sim/validation_checker.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace velum;
using namespace velum::sim;

namespace {
ReferenceLine line(std::string q, double v, RowKind k, double tol = 0, bool relative = true) {
  return ReferenceLine{.quantity = std::move(q),
                       .value = v,
                       .kind = k,
                       .relative = relative,
                       .tolerance = tol,
                       .source = "paper, fig. 3"};
}
bool same(const ValidationRow& a, const ValidationRow& b) {
  auto eq = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  return a.case_name == b.case_name && a.quantity == b.quantity && eq(a.reference, b.reference) &&
         a.source == b.source && eq(a.value, b.value) && eq(a.error, b.error) &&
         eq(a.tolerance, b.tolerance) && a.pass == b.pass && a.kind == b.kind && a.note == b.note;
}
} // namespace

TEST(ValidationChecker, GivesTheRowsOfTheRowBuilders) {
  const std::vector<ReferenceLine> table = {
      line("Cd", 1.5, RowKind::relative, 0.02), line("slip", 0, RowKind::absolute, 1e-3),
      line("ratio", 3.5, RowKind::at_least),    line("div", 1e-12, RowKind::at_most),
      line("A", 0.33, RowKind::reported),       line("gap", 0.1, RowKind::reported, 0, false)};
  const std::vector<Measurement> m = {measured("Cd", 1.52, "dt = 0.01"),
                                      measured("slip", 2e-3),
                                      measured("ratio", 3.9),
                                      measured("div", 2e-16),
                                      measured("A", 0.41),
                                      measured("gap", 0.08)};
  const auto rows = judge("c", m, table, "validation/c/reference.csv");
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_TRUE(
      same(rows[0], check_within("c", "Cd", 1.5, "paper, fig. 3", 1.52, 0.02, true, "dt = 0.01")));
  EXPECT_TRUE(same(rows[1], check_within("c", "slip", 0, "paper, fig. 3", 2e-3, 1e-3, false)));
  EXPECT_EQ(verdict(rows[1]), Verdict::fail);
  EXPECT_TRUE(same(rows[2], check_at_least("c", "ratio", 3.5, "paper, fig. 3", 3.9)));
  EXPECT_TRUE(same(rows[3], check_at_most("c", "div", 1e-12, "paper, fig. 3", 2e-16)));
  EXPECT_TRUE(same(rows[4], report_row("c", "A", 0.33, "paper, fig. 3", 0.41, true)));
  EXPECT_TRUE(same(rows[5], report_row("c", "gap", 0.1, "paper, fig. 3", 0.08, false)));
}

TEST(ValidationChecker, MissingLinesComputedReferencesAndFailedRuns) {
  ReferenceLine rigid = line("tip", 0, RowKind::relative, 0.01);
  rigid.computed = true;
  const std::vector<ReferenceLine> table = {rigid, line("A", 0.33, RowKind::reported)};
  Measurement with_ref = measured("tip", 1.005);
  with_ref.reference = 1.0;
  Measurement failed = measured("A", 0.33);
  failed.usable = false;
  const auto rows =
      judge("c", {with_ref, measured("tip", 1.0), failed, measured("new", 1.0)}, table, "ref.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(verdict(rows[0]), Verdict::pass);
  EXPECT_DOUBLE_EQ(rows[0].reference, 1.0);
  EXPECT_EQ(verdict(rows[1]), Verdict::fail) << "a computed reference the run did not give";
  EXPECT_NE(rows[1].source.find("computed"), std::string::npos);
  EXPECT_EQ(verdict(rows[2]), Verdict::fail) << "a reported row of a failed run";
  EXPECT_EQ(verdict(rows[3]), Verdict::fail) << "no line: not a silent pass";
  EXPECT_NE(rows[3].source.find("no line for this quantity in ref.csv"), std::string::npos);
}
