// Quick variants as regression checks (sim/validation_quick.hpp): the reference csv is parsed
// with quoting and clear errors; each value row is compared with its recorded value, bounds keep
// their own check, and a row without a recorded value fails and says how to record it.
#include "velum/core/error.hpp"
#include "velum/sim/validation_quick.hpp"

#include <gtest/gtest.h>

using namespace velum;
using namespace velum::sim;

namespace {
std::string error_of(const std::string& text) {
  try {
    (void)parse_reference_csv(text, "validation/x/quick-reference.csv");
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}
} // namespace

TEST(ValidationQuickReference, ParsesQuotedFieldsAndNamesFileAndLineOnErrors) {
  const auto v = parse_reference_csv("quantity,value,kind,tolerance,source\n"
                                     "\"tip x, n=8 (\"\"W\"\")\",0.25,relative,1e-06,Velum\n"
                                     "\n"
                                     "Cd,1.5,absolute,0.001,\"a, b\"\n",
                                     "f.csv");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].quantity, "tip x, n=8 (\"W\")");
  EXPECT_DOUBLE_EQ(v[0].value, 0.25);
  EXPECT_EQ(v[0].kind, RowKind::relative);
  EXPECT_DOUBLE_EQ(v[0].tolerance, 1e-6);
  EXPECT_EQ(v[1].kind, RowKind::absolute);
  EXPECT_EQ(v[1].source, "a, b");
  const std::string h = "quantity,value,kind,tolerance,source\n";
  EXPECT_NE(error_of("q,v\n").find("quick-reference.csv:1: the header"), std::string::npos);
  EXPECT_NE(error_of(h + "Cd,abc,relative,1e-6,s\n").find(":2: column 'value' must be a number"),
            std::string::npos);
  EXPECT_NE(error_of(h + "Cd,1,at-most,1e-6,s\n").find(":2: column 'kind'"), std::string::npos);
  EXPECT_NE(error_of(h + "Cd,1,relative\n").find(":2: expected 5 fields"), std::string::npos);
  EXPECT_NE(error_of(h + "Cd,1,relative,-1,s\n").find(":2: column 'tolerance' must be >= 0"),
            std::string::npos);
  EXPECT_NE(error_of(h + "Cd,1,relative,0,s\nCd,2,relative,0,s\n").find(":3: quantity 'Cd'"),
            std::string::npos);
  EXPECT_NE(error_of(h + "\"Cd,1,relative,0,s\n").find("not closed"), std::string::npos);
}

TEST(ValidationQuickReference, ValueRowsAreComparedWithTheirRecordedValues) {
  std::vector<ValidationRow> rows = {
      report_row("c", "Cd (D/h = 10)", 1.565, "Wu & Shu", 1.87021),
      check_within("c", "St", 0.164, "Williamson", 0.1685, 0.01, false),
      check_within("c", "Lw", 2.31, "Wu & Shu", 2.6, 0.3, false),
      check_at_most("c", "div", 1e-12, "round-off", 2e-16),
      report_row("c", "new quantity", 1.0, "s", 1.0)};
  auto line = [](std::string q, double v, RowKind k, double tol) {
    return ReferenceLine{.quantity = std::move(q),
                         .value = v,
                         .kind = k,
                         .relative = k == RowKind::relative,
                         .tolerance = tol,
                         .source = "V"};
  };
  const std::vector<ReferenceLine> rec = {line("Cd (D/h = 10)", 1.87021, RowKind::relative, 1e-6),
                                          line("St", 0.1685, RowKind::absolute, 1e-9),
                                          line("Lw", 2.498, RowKind::relative, 1e-6)};
  compare_with_recorded(rows, rec, "validation/c/quick-reference.csv");
  EXPECT_EQ(verdict(rows[0]), Verdict::pass);
  EXPECT_TRUE(rows[0].regression);
  EXPECT_EQ(rows[0].kind, RowKind::relative);
  EXPECT_DOUBLE_EQ(rows[0].reference, 1.87021);
  EXPECT_NE(rows[0].note.find("Wu & Shu"), std::string::npos) << "the coarse comparison is kept";
  EXPECT_EQ(rows[1].kind, RowKind::absolute);
  EXPECT_EQ(verdict(rows[1]), Verdict::pass);
  // A 4 % change fails at the recorded 1e-6 where the old ±0.3 band passed it.
  EXPECT_EQ(verdict(rows[2]), Verdict::fail);
  EXPECT_FALSE(rows[3].regression) << "bounds keep their own check";
  EXPECT_EQ(verdict(rows[3]), Verdict::pass);
  EXPECT_EQ(verdict(rows[4]), Verdict::fail) << "no recorded value: not a silent pass";
  EXPECT_NE(rows[4].source.find("no recorded value"), std::string::npos);
  EXPECT_NE(rows[4].source.find("scripts/record_quick_reference.py c"), std::string::npos);
  // A row its case failed (e.g. not converged) stays failed even when it matches its record.
  std::vector<ValidationRow> bad = {report_row("c", "Cd (D/h = 10)", 1.565, "s", 1.87021)};
  bad[0].pass = false;
  compare_with_recorded(bad, rec, "f");
  EXPECT_EQ(verdict(bad[0]), Verdict::fail);
}

TEST(ValidationQuickReference, RowsCsvKeepsFullPrecisionAndQuotes) {
  const std::string csv =
      rows_csv({report_row("c", "tip x, n=8", 1.0, "a \"b\"", 0.1234567890123456789)});
  EXPECT_NE(csv.find("\"tip x, n=8\""), std::string::npos);
  EXPECT_NE(csv.find("0.12345678901234568"), std::string::npos);
  EXPECT_NE(csv.find(",reported,0,\"a \"\"b\"\"\""), std::string::npos) << csv;
}

// validation/<case>/reference.csv: every kind, `computed` references, no tolerance on bounds.
TEST(ReferenceTable, ParsesEveryKindAndRefusesWhatItCannotJudge) {
  const std::string h = "quantity,value,kind,tolerance,source\n";
  const auto v = parse_reference_csv(h + "a,1,relative,0.01,s\n"
                                         "b,0,absolute,1e-9,s\n"
                                         "c,3.5,at-least,,s\n"
                                         "d,1e-12,at-most,,s\n"
                                         "e,0.33,reported,,s\n"
                                         "f,0.1,reported-absolute,,s\n"
                                         "g,computed,relative,0.02,the rigid-body run\n",
                                     "r.csv", TableKinds::all);
  ASSERT_EQ(v.size(), 7u);
  EXPECT_EQ(v[2].kind, RowKind::at_least);
  EXPECT_EQ(v[3].kind, RowKind::at_most);
  EXPECT_EQ(v[4].kind, RowKind::reported);
  EXPECT_TRUE(v[4].relative);
  EXPECT_EQ(v[5].kind, RowKind::reported);
  EXPECT_FALSE(v[5].relative);
  EXPECT_TRUE(v[6].computed);
  EXPECT_DOUBLE_EQ(v[6].tolerance, 0.02);
  auto error = [&](const std::string& body) {
    try {
      (void)parse_reference_csv(h + body, "r.csv", TableKinds::all);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("a,1,at-most,0.1,s\n").find("r.csv:2: a 'at-most' line takes no tolerance"),
            std::string::npos);
  EXPECT_NE(error("a,1,bigger,,s\n").find("r.csv:2: column 'kind' must be one of"),
            std::string::npos);
  EXPECT_NE(error("a,1,relative,,s\n").find("r.csv:2: column 'tolerance' must be a number"),
            std::string::npos);
  // A recorded-values table (quick-reference.csv) holds numbers only.
  EXPECT_THROW((void)parse_reference_csv(h + "a,computed,relative,0.1,s\n", "q.csv"), Error);
}
