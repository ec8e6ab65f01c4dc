#pragma once
/// \file The checker of `velum validate`: each number a case measured is judged against its
/// line of the case's reference table (validation/<case>/reference.csv, sim/reference_table.hpp),
/// which gives the reference, the kind of check, the tolerance and the source.
#include "velum/core/validation_row.hpp"
#include "velum/sim/reference_table.hpp"

#include <string>
#include <vector>

namespace velum::sim {

/// One row per measurement, in their order. A measurement without a line in `table`, or whose
/// `computed` reference the case did not give, fails and says so; one marked not usable fails.
/// `file` names the table in those messages.
std::vector<ValidationRow> judge(const std::string& case_name,
                                 const std::vector<Measurement>& measured,
                                 const std::vector<ReferenceLine>& table, const std::string& file);

/// judge() against the case's own table, validation/<case_name>/reference.csv
/// (sim/validation_data.hpp): what `velum validate` does with a case's measurements before a quick
/// run compares them with their recorded values. Throws velum::Error when the table does not exist.
std::vector<ValidationRow> judge_case(const std::string& case_name,
                                      const std::vector<Measurement>& measured);

} // namespace velum::sim
