// The row kinds of core/validation_row.hpp: relative and absolute tolerances, at-least and
// at-most bounds, reported rows (no verdict, never "pass"), and non-finite values (they fail,
// reported or not).
#include "velum/core/validation_row.hpp"

#include <gtest/gtest.h>
#include <limits>

using namespace velum;

namespace {
const double kInf = std::numeric_limits<double>::infinity();
const double kNan = std::numeric_limits<double>::quiet_NaN();
} // namespace

TEST(ValidationRow, RelativeAndAbsoluteTolerances) {
  const auto rel = check_within("c", "q", 2.0, "s", 2.1, 0.06, true);
  EXPECT_EQ(rel.kind, RowKind::relative);
  EXPECT_NEAR(rel.error, 0.05, 1e-15);
  EXPECT_EQ(verdict(rel), Verdict::pass);
  EXPECT_EQ(verdict(check_within("c", "q", 2.0, "s", 2.2, 0.06, true)), Verdict::fail); // 10 %
  const auto abs = check_within("c", "q", 45.0, "s", 44.5, 1.0, false, "note");
  EXPECT_EQ(abs.kind, RowKind::absolute);
  EXPECT_DOUBLE_EQ(abs.error, 0.5);
  EXPECT_EQ(verdict(abs), Verdict::pass);
  EXPECT_EQ(abs.note, "note");
  EXPECT_EQ(verdict(check_within("c", "q", 1.0, "s", kNan, 0.1, true)), Verdict::fail);
}

TEST(ValidationRow, BoundsHoldOrReportTheExcess) {
  const auto ratio = check_at_least("c", "order", 3.5, "s", 3.98);
  EXPECT_EQ(ratio.kind, RowKind::at_least);
  EXPECT_EQ(verdict(ratio), Verdict::pass);
  EXPECT_EQ(ratio.error, 0.0);
  const auto low = check_at_least("c", "order", 3.5, "s", 3.0);
  EXPECT_EQ(verdict(low), Verdict::fail);
  EXPECT_DOUBLE_EQ(low.error, 0.5);
  EXPECT_EQ(verdict(check_at_least("c", "order", 3.5, "s", 3.5)), Verdict::pass);
  const auto div = check_at_most("c", "div", 1e-12, "s", 2e-16);
  EXPECT_EQ(div.kind, RowKind::at_most);
  EXPECT_EQ(verdict(div), Verdict::pass);
  const auto big = check_at_most("c", "div", 1e-12, "s", 3e-12);
  EXPECT_EQ(verdict(big), Verdict::fail);
  EXPECT_DOUBLE_EQ(big.error, 2e-12);
  EXPECT_EQ(verdict(check_at_most("c", "div", 1e-12, "s", kNan)), Verdict::fail);
  EXPECT_EQ(verdict(check_at_least("c", "order", 3.5, "s", kInf)), Verdict::fail);
}

TEST(ValidationRow, ReportedRowsHaveNoVerdictButFailWhenNotANumber) {
  const auto r = report_row("c", "q", 0.33, "Huang", 0.407);
  EXPECT_EQ(r.kind, RowKind::reported);
  EXPECT_EQ(verdict(r), Verdict::reported);
  EXPECT_STREQ(verdict_name(verdict(r)), "reported");
  EXPECT_NEAR(r.error, 0.077 / 0.33, 1e-12); // the difference is shown, not judged
  EXPECT_EQ(verdict(report_row("c", "q", 0.33, "s", kNan)), Verdict::fail);
  EXPECT_EQ(verdict(report_row("c", "q", 0.33, "s", -kInf)), Verdict::fail);
  auto not_converged = report_row("c", "q", 1.0, "s", 1.0);
  not_converged.pass = false; // a case marks a row of a run that did not converge
  EXPECT_EQ(verdict(not_converged), Verdict::fail);
}

TEST(ValidationRow, MakeRowReportsAtAnInfiniteTolerance) {
  const auto reported = make_row("c", "q", 1.0, "s", 1e6, kInf);
  EXPECT_EQ(reported.kind, RowKind::reported);
  EXPECT_EQ(verdict(reported), Verdict::reported);
  EXPECT_EQ(verdict(make_row("c", "q", 1.0, "s", kNan, kInf)), Verdict::fail);
  EXPECT_EQ(verdict(make_row("c", "q", 1.0, "s", kInf, kInf)), Verdict::fail);
  const auto checked = make_row("c", "q", 2.0, "s", 2.1, 0.06);
  EXPECT_EQ(checked.kind, RowKind::relative);
  EXPECT_EQ(verdict(checked), Verdict::pass);
  const auto absolute = make_row("c", "q", 45.0, "s", 44.5, 1.0, false);
  EXPECT_EQ(absolute.kind, RowKind::absolute);
  EXPECT_EQ(verdict(make_row("c", "q", 1.0, "s", kNan, 0.1)), Verdict::fail);
}

TEST(ValidationRow, TheTextTableNeverSaysPassForAReportedRow) {
  const std::string t = format_rows({report_row("c", "reported one", 1.0, "s", 2.0),
                                     check_at_most("c", "checked one", 1.0, "s", 0.5)});
  const auto reported_line = t.substr(t.find("reported one"));
  EXPECT_EQ(reported_line.substr(0, reported_line.find('\n')).find("pass"), std::string::npos);
  EXPECT_NE(t.find("pass"), std::string::npos);
}
