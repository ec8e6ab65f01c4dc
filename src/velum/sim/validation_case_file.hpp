#pragma once
/// \file A validation case as data: validation/<case>/validate.toml says which runs of the case's
/// case.toml `velum validate` makes (each a list of `--set` overrides, in the full variant, the
/// quick one or both) and what it measures from each run (an expression over the run's probe
/// histories and case keys, sim/validation_expression.hpp), under the names of the case's
/// reference.csv. The keys are checked like a case file's (validation_case_schema(), `file:line`).
#include "velum/config/schema.hpp"
#include "velum/core/validation_row.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace velum::sim {

/// The schema of validate.toml.
const config::Section& validation_case_schema();

/// The validate.toml of validation case directory `dir`, if it has one.
bool has_validation_case_file(const std::filesystem::path& dir);

/// Its `description`.
std::string validation_case_description(const std::filesystem::path& dir);

/// The overrides of one run: `set`, after the fixed FFT plans of velum validate's runs
/// (kFixedPlans) where the case has a fluid to plan for (a structure-only case refuses fluid
/// keys).
std::vector<std::string> validation_run_overrides(const std::filesystem::path& case_file,
                                                  const std::vector<std::string>& set);

/// Runs the runs of the variant (full or quick) of the case in `dir` (its case.toml with each
/// run's overrides, validation_run_overrides) and evaluates its values and measurements, in file
/// order.
std::vector<Measurement> measure_validation_case(const std::filesystem::path& dir, bool quick);

} // namespace velum::sim
