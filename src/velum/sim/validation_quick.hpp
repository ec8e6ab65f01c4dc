#pragma once
/// \file Quick variants as regression checks: each quick row that compares with a value is
/// compared with its own recorded value, validation/<case>/quick-reference.csv, instead of the
/// literature (the literature comparison, with its honest tolerance, is the full variant's).
/// Bounds (at-least / at-most rows: round-off, convergence order, steady state, no-slip goal)
/// hold at any resolution and keep their own check.
///
/// The csv is a reference table (sim/reference_table.hpp) of recorded values: kinds relative or
/// absolute only, one line per quick row. `scripts/record_quick_reference.py CASE...` writes it
/// from the rows of the last `velum validate --quick` (docs/validation/<case>-quick-rows.csv).
#include "velum/core/validation_row.hpp"
#include "velum/sim/reference_table.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace velum::sim {

/// validation/<case>/quick-reference.csv (sim/validation_data.hpp: validation_case_dir).
std::filesystem::path quick_reference_path(const std::string& case_name);

/// Turns each relative, absolute or reported row into a relative or absolute check against its
/// recorded value (matched by quantity; `regression` set); a row without a recorded value
/// fails and says how to record it. The coarse-grid comparison the row had goes to its note.
/// `file` names the csv in the rows' source.
void compare_with_recorded(std::vector<ValidationRow>& rows,
                           const std::vector<ReferenceLine>& recorded, const std::string& file);

/// The same with the case's own csv (quick_reference_path(case_name)): what a quick run of
/// `velum validate` does to the rows of `case_name`.
void compare_with_recorded(std::vector<ValidationRow>& rows, const std::string& case_name);

/// The rows as csv at full precision (`%.17g`), columns case, quantity, kind, reference, value,
/// error, tolerance, verdict, regression, source: the input of the plots and of
/// scripts/record_quick_reference.py.
std::string rows_csv(const std::vector<ValidationRow>& rows);

} // namespace velum::sim
