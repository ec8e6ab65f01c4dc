#pragma once
/// \file Quick variants as regression checks: each quick row that compares with a value is
/// compared with its own recorded value, validation/<case>/quick-reference.csv, instead of the
/// literature (the literature comparison, with its honest tolerance, is the full variant's).
/// Bounds (at-least / at-most rows: round-off, convergence order, steady state, no-slip goal)
/// hold at any resolution and keep their own check.
///
/// The csv has the columns of a case's reference table: `quantity,value,kind,tolerance,source`
/// (kind: relative or absolute), one line per quick row, fields quoted as in RFC 4180 where
/// they hold a comma or a quote. `scripts/record_quick_reference.py CASE...` writes it from the
/// rows of the last `velum validate --quick` (docs/validation/<case>-quick-rows.csv).
#include "velum/core/validation_row.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace velum::sim {

/// One line of a reference csv.
struct RecordedValue {
  std::string quantity;
  double value = 0;
  RowKind kind = RowKind::relative; ///< relative or absolute
  double tolerance = 0;
  std::string source;
};

/// Parses a reference csv (header `quantity,value,kind,tolerance,source`); `origin` names the
/// file in errors (velum::Error with the file, the line and what was expected).
std::vector<RecordedValue> parse_reference_csv(const std::string& text, const std::string& origin);

/// Reads and parses `path`; a missing file gives no values (every regression row then fails
/// with "no recorded value").
std::vector<RecordedValue> read_reference_csv(const std::filesystem::path& path);

/// validation/<case>/quick-reference.csv under the source tree.
std::filesystem::path quick_reference_path(const std::string& case_name);

/// Turns each relative, absolute or reported row into a relative or absolute check against its
/// recorded value (matched by quantity; `regression` set); a row without a recorded value
/// fails and says how to record it. The coarse-grid comparison the row had goes to its note.
/// `file` names the csv in the rows' source.
void compare_with_recorded(std::vector<ValidationRow>& rows,
                           const std::vector<RecordedValue>& recorded, const std::string& file);

/// The same with the case's own csv (quick_reference_path(case_name)): what a quick run of
/// `velum validate` does to the rows of `case_name`.
void compare_with_recorded(std::vector<ValidationRow>& rows, const std::string& case_name);

/// The rows as csv at full precision (`%.17g`), columns case, quantity, kind, reference, value,
/// error, tolerance, verdict, regression, source: the input of the plots and of
/// scripts/record_quick_reference.py.
std::string rows_csv(const std::vector<ValidationRow>& rows);

} // namespace velum::sim
