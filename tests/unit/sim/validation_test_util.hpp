#pragma once
// Helpers of the validation-case tests (test_validation_fsi.cpp): a case's
// measurements judged against its reference table, as `velum validate` judges them before a
// quick run compares its rows with their recorded values (sim/validation_quick.hpp).
#include "velum/sim/reference_table.hpp"
#include "velum/sim/validation_checker.hpp"
#include "velum/sim/validation_data.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

namespace velum::test {

/// The rows of `measured` against validation/<case_name>/reference.csv.
inline std::vector<ValidationRow> judged(const std::string& case_name,
                                         const std::vector<Measurement>& measured) {
  return sim::judge_case(case_name, measured);
}

} // namespace velum::test
