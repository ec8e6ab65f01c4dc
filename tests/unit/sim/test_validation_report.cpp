// The report of `velum validate`: re-running one case replaces its rows and keeps everything
// else (per-case markers in docs/validation.md, the shared table of docs/validation-quick.md);
// the verdict column says pass, FAIL or reported; the summary counts checked and reported rows
// apart.
#include "velum/sim/validation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <thread>

using velum::ValidationRow;
using velum::sim::update_validation_report;

namespace {
ValidationRow make(std::string c, std::string q, double v) {
  return velum::check_within(std::move(c), std::move(q), 1.0, "src", v, 0.1, false);
}
} // namespace

TEST(ValidationReport, ReRunningOneCaseKeepsTheOthersAndTheText) {
  const std::string first =
      update_validation_report("", {make("poiseuille", "a", 1.0), make("stiff-limit", "b", 1.05)},
                               {"poiseuille", "stiff-limit"}, true);
  EXPECT_NE(first.find("| poiseuille | a |"), std::string::npos);
  const std::string edited = "# My notes\n\nkept\n\n" + first.substr(first.find("<!--"));
  const std::string second =
      update_validation_report(edited, {make("stiff-limit", "b", 1.5)}, {"stiff-limit"}, true);
  EXPECT_NE(second.find("kept"), std::string::npos);
  EXPECT_NE(second.find("| poiseuille | a |"), std::string::npos);
  EXPECT_EQ(second.find("| 1.05 |"), std::string::npos) << "old stiff-limit row replaced";
  EXPECT_NE(second.find("| 1.5 |"), std::string::npos);
  EXPECT_NE(second.find("**FAIL**"), std::string::npos);
  // Registry order: poiseuille (fluid) before stiff-limit (coupling).
  EXPECT_LT(second.find("| poiseuille |"), second.find("| stiff-limit |"));
}

TEST(ValidationReport, EachCaseWithItsOwnMarkersGetsItsTableInPlace) {
  const std::string text = "# Validation\n\n## poiseuille\n\nset-up text\n\n"
                           "<!-- velum validate: begin poiseuille -->\nold\n"
                           "<!-- velum validate: end poiseuille -->\n\nafter poiseuille\n\n"
                           "## stiff-limit\n\n<!-- velum validate: begin stiff-limit -->\n"
                           "| stiff-limit | b | 1 | src | 7 | 6 | x | pass |\n"
                           "<!-- velum validate: end stiff-limit -->\n";
  const std::string out =
      update_validation_report(text, {make("poiseuille", "a", 1.02)}, {"poiseuille"}, false);
  EXPECT_EQ(out.find("old"), std::string::npos);
  EXPECT_NE(out.find("| poiseuille | a | 1 | src | 1.02 |"), std::string::npos);
  EXPECT_NE(out.find("set-up text"), std::string::npos);
  EXPECT_NE(out.find("after poiseuille"), std::string::npos);
  EXPECT_NE(out.find("| stiff-limit | b | 1 | src | 7 |"), std::string::npos) << "untouched";
  EXPECT_EQ(out.find("<!-- velum validate: begin -->"), std::string::npos) << "no shared table";
  EXPECT_LT(out.find("| poiseuille | a |"), out.find("<!-- velum validate: end poiseuille -->"));
}

TEST(ValidationReport, AFileWithoutMarkersGetsASectionPerCaseAppended) {
  const std::string text = "# Findings\n\n| a | table | of mine |\n";
  const std::string out =
      update_validation_report(text, {make("poiseuille", "a", 1.0)}, {"poiseuille"}, false);
  EXPECT_EQ(out.rfind(text, 0), 0u) << "the hand-written text is kept unchanged at the top";
  EXPECT_NE(out.find("<!-- velum validate: begin poiseuille -->"), std::string::npos);
  EXPECT_NE(out.find("| poiseuille | a |"), std::string::npos);
  // Running it again replaces the section's table instead of appending another.
  const std::string again =
      update_validation_report(out, {make("poiseuille", "a", 1.05)}, {"poiseuille"}, false);
  EXPECT_EQ(again.find("| 1 | src | 1 |"), std::string::npos);
  EXPECT_NE(again.find("| 1.05 |"), std::string::npos);
  EXPECT_EQ(again.find("begin poiseuille"), again.rfind("begin poiseuille"));
}

TEST(ValidationReport, ReportedRowsNeverSayPassAndAreCountedApart) {
  const std::vector<ValidationRow> rows = {
      velum::report_row("poiseuille", "shown", 0.33, "src", 0.41),
      velum::check_at_least("poiseuille", "order", 3.5, "src", 4.0),
      velum::check_at_most("poiseuille", "div", 1e-12, "src", 1e-10),
      velum::report_row("poiseuille", "broken", 0.33, "src",
                        std::numeric_limits<double>::quiet_NaN())};
  const std::string md = update_validation_report("", rows, {"poiseuille"}, true);
  const auto line = [&](const std::string& q) {
    const auto b = md.find("| poiseuille | " + q + " |");
    return md.substr(b, md.find('\n', b) - b);
  };
  EXPECT_NE(line("shown").find("| reported |"), std::string::npos) << line("shown");
  EXPECT_EQ(line("shown").find("pass"), std::string::npos) << line("shown");
  EXPECT_NE(line("order").find("| value ≥ reference | pass |"), std::string::npos);
  EXPECT_NE(line("div").find("**FAIL**"), std::string::npos);
  EXPECT_NE(line("broken").find("**FAIL**"), std::string::npos) << "a NaN is no report";
  const auto n = velum::sim::count_rows(rows);
  EXPECT_EQ(n.checked, 3u);
  EXPECT_EQ(n.passed, 1u);
  EXPECT_EQ(n.failed, 2u);
  EXPECT_EQ(n.reported, 1u);
  EXPECT_EQ(velum::sim::summary_line(n), "3 checked: 1 pass, 2 fail; 1 reported");
}

TEST(ValidationReport, APipeInAQuantityIsEscapedSoTheRowKeepsItsColumns) {
  const std::string text = "<!-- velum validate: begin poiseuille -->\n"
                           "<!-- velum validate: end poiseuille -->\n";
  const std::string out = update_validation_report(
      text, {make("poiseuille", "max |div u| h/U", 1.0)}, {"poiseuille"}, false);
  const auto row = out.find("| poiseuille |");
  ASSERT_NE(row, std::string::npos) << out;
  const std::string line = out.substr(row, out.find('\n', row) - row);
  EXPECT_NE(line.find("max \\|div u\\| h/U"), std::string::npos) << line;
  int cells = 0;
  for (std::size_t i = 0; i < line.size(); ++i)
    if (line[i] == '|' && (i == 0 || line[i - 1] != '\\')) ++cells;
  EXPECT_EQ(cells, 9) << line; // 8 columns
}

TEST(ValidationReport, TwoRunsFinishingTogetherKeepBothUpdates) {
  // Two writers (as two velum validate processes) update different cases of one report many
  // times at once; under the report lock neither update is lost.
  const auto dir = std::filesystem::temp_directory_path() / "velum_report_lock";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto report = dir / "validation.md";
  std::ofstream(report) << "<!-- velum validate: begin poiseuille -->\n"
                           "<!-- velum validate: end poiseuille -->\n"
                           "<!-- velum validate: begin stiff-limit -->\n"
                           "<!-- velum validate: end stiff-limit -->\n";
  auto writer = [&](const std::string& c) {
    for (int i = 0; i < 40; ++i) {
      std::string q = std::to_string(i);
      q.insert(0, 1, 'q');
      velum::sim::update_validation_report_file(report, {make(c, q, 1.0)}, {c}, false);
    }
  };
  std::thread a(writer, "poiseuille"), b(writer, "stiff-limit");
  a.join();
  b.join();
  std::ifstream in(report);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| poiseuille | q39 |"), std::string::npos) << text;
  EXPECT_NE(text.find("| stiff-limit | q39 |"), std::string::npos) << text;
  std::filesystem::remove_all(dir);
}
