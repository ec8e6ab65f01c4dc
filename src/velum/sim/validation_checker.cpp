#include "velum/sim/validation_checker.hpp"

#include "velum/core/error.hpp"
#include "velum/sim/validation_data.hpp"

#include <fmt/format.h>

#include <filesystem>

#include <algorithm>
#include <cmath>
#include <limits>

namespace velum::sim {

namespace {
ValidationRow failed_row(const std::string& case_name, const Measurement& m, std::string why) {
  ValidationRow r;
  r.case_name = case_name;
  r.quantity = m.quantity;
  r.value = m.value;
  r.kind = RowKind::relative;
  r.reference = std::numeric_limits<double>::quiet_NaN();
  r.error = std::numeric_limits<double>::quiet_NaN();
  r.tolerance = 0.0;
  r.pass = false;
  r.source = std::move(why);
  r.note = m.note;
  return r;
}
} // namespace

std::vector<ValidationRow> judge(const std::string& case_name,
                                 const std::vector<Measurement>& measured,
                                 const std::vector<ReferenceLine>& table, const std::string& file) {
  std::vector<ValidationRow> rows;
  rows.reserve(measured.size());
  for (const auto& m : measured) {
    const auto it = std::find_if(table.begin(), table.end(),
                                 [&](const ReferenceLine& l) { return l.quantity == m.quantity; });
    if (it == table.end()) {
      rows.push_back(
          failed_row(case_name, m, fmt::format("no line for this quantity in {}", file)));
      continue;
    }
    if (it->computed && std::isnan(m.reference)) {
      rows.push_back(failed_row(
          case_name, m,
          fmt::format("{} marks the reference 'computed', but the run gave none", file)));
      continue;
    }
    const double ref = it->computed ? m.reference : it->value;
    ValidationRow r;
    switch (it->kind) {
    case RowKind::relative:
    case RowKind::absolute:
      r = check_within(case_name, m.quantity, ref, it->source, m.value, it->tolerance,
                       it->kind == RowKind::relative, m.note);
      break;
    case RowKind::at_least:
      r = check_at_least(case_name, m.quantity, ref, it->source, m.value, m.note);
      break;
    case RowKind::at_most:
      r = check_at_most(case_name, m.quantity, ref, it->source, m.value, m.note);
      break;
    case RowKind::reported:
      r = report_row(case_name, m.quantity, ref, it->source, m.value, it->relative, m.note);
      break;
    }
    r.pass = r.pass && m.usable;
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<ValidationRow> judge_case(const std::string& case_name,
                                      const std::vector<Measurement>& measured) {
  const auto table = validation_case_dir(case_name) / "reference.csv";
  VELUM_CHECK(std::filesystem::exists(table), "validation case '{}': {} does not exist", case_name,
              table.string());
  return judge(case_name, measured, read_reference_csv(table, TableKinds::all),
               fmt::format("validation/{}/reference.csv", case_name));
}

} // namespace velum::sim
