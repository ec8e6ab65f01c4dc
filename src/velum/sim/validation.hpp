#pragma once
/// \file The validation registry behind `velum validate`: each case runs (full or quick) and
/// returns rows comparing Velum with a published reference; the report goes to
/// docs/validation.md.
#include "velum/core/validation_row.hpp"
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace velum::sim {

/// One compared quantity.
using ValidationRow = velum::ValidationRow; // core/validation_row.hpp

/// Case overrides that give a coupled validation run the same FFTW plans on every machine and
/// run (FFTW_ESTIMATE, no wisdom cache), as the fluid validations have: measured plans change
/// the last digits of the transforms, and the coarse quick flag amplifies that to 0.8 % in its
/// amplitude (validation/flag-huang-sung2010/SOURCE.md).
inline constexpr const char* kFixedPlans[2] = {"fluid.fft.rigor=\"estimate\"",
                                               "fluid.fft.wisdom=\"none\""};

/// A case measures its numbers (full or quick variant); run_validation_case judges them against
/// validation/<name>/reference.csv.
struct ValidationCase {
  std::string name;
  std::string description;
  std::function<std::vector<Measurement>(bool quick)> measure;
};

/// Every registered validation case.
const std::vector<ValidationCase>& validation_cases();

/// Runs one case: its measurements judged against validation/<case>/reference.csv
/// (sim/validation_checker.hpp); a quick run then compares its rows with the case's recorded
/// values (validation/<case>/quick-reference.csv, sim/validation_quick.hpp).
std::vector<ValidationRow> run_validation_case(const ValidationCase& c, bool quick);

/// Checked rows (pass + fail) and reported rows, as `velum validate` prints them.
struct ValidationCounts {
  std::size_t checked = 0, passed = 0, failed = 0, reported = 0;
};
ValidationCounts count_rows(const std::vector<ValidationRow>& rows);
/// "N checked: P pass, F fail; M reported".
std::string summary_line(const ValidationCounts& c);

/// Markdown table of rows (with a header; `check` says how each row is judged).
std::string validation_markdown(const std::vector<ValidationRow>& rows, bool quick);

/// The report after a run of `cases_run`. A case whose table has its own markers,
/// `<!-- velum validate: begin NAME -->` and `<!-- velum validate: end NAME -->`, gets its rows
/// there (docs/validation.md: one section per case); the other cases run go to the shared table
/// between `<!-- velum validate: begin -->` and `<!-- velum validate: end -->`
/// (docs/validation-quick.md), where rows of cases not run this time are kept and rows are
/// ordered as validation_cases(). Everything outside the markers, hand-written text included, is
/// kept. An empty `existing` gives a new file with a shared table; a file with neither marker
/// gets a section with its own markers appended per case run.
std::string update_validation_report(const std::string& existing,
                                     const std::vector<ValidationRow>& rows,
                                     const std::vector<std::string>& cases_run, bool quick);

/// The same on the file `report`, under an exclusive lock (REPORT.lock beside it, flock(2)):
/// two `velum validate` runs that finish together each read the other's update and keep it.
void update_validation_report_file(const std::filesystem::path& report,
                                   const std::vector<ValidationRow>& rows,
                                   const std::vector<std::string>& cases_run, bool quick);

} // namespace velum::sim
