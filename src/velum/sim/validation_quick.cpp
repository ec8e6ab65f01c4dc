#include "velum/sim/validation_quick.hpp"

#include "velum/core/error.hpp"
#include "velum/core/log.hpp"
#include "velum/sim/validation_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace velum::sim {

namespace {
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
} // namespace

std::filesystem::path quick_reference_path(const std::string& case_name) {
  return validation_case_dir(case_name) / "quick-reference.csv";
}

void compare_with_recorded(std::vector<ValidationRow>& rows,
                           const std::vector<ReferenceLine>& recorded, const std::string& file) {
  for (auto& r : rows) {
    if (r.kind == RowKind::at_least || r.kind == RowKind::at_most) continue;
    const auto it = std::find_if(recorded.begin(), recorded.end(),
                                 [&](const ReferenceLine& v) { return v.quantity == r.quantity; });
    std::string coarse = fmt::format("coarse-grid comparison: {:.6g} vs {:.6g} ({}), {} {:.3g}",
                                     r.value, r.reference, r.source, kind_name(r.kind), r.error);
    if (!r.note.empty()) coarse = r.note + "; " + coarse;
    const bool usable = r.pass; // a row its case failed (not converged, not finite) stays failed
    if (it == recorded.end()) {
      r.kind = RowKind::relative;
      r.reference = std::numeric_limits<double>::quiet_NaN();
      r.error = std::numeric_limits<double>::quiet_NaN();
      r.tolerance = 0.0;
      r.pass = false;
      r.source = fmt::format("no recorded value in {}: record it with "
                             "scripts/record_quick_reference.py {}",
                             file, r.case_name);
    } else {
      ValidationRow c =
          check_within(r.case_name, r.quantity, it->value, fmt::format("{} ({})", it->source, file),
                       r.value, it->tolerance, it->kind == RowKind::relative);
      c.pass = c.pass && usable;
      r = std::move(c);
    }
    r.note = std::move(coarse);
    r.regression = true;
  }
  for (const auto& v : recorded)
    if (std::none_of(rows.begin(), rows.end(),
                     [&](const ValidationRow& r) { return r.quantity == v.quantity; }))
      logger("sim")->warn("{}: recorded quantity '{}' is not a row of this run (renamed? "
                          "re-record with scripts/record_quick_reference.py)",
                          file, v.quantity);
}

void compare_with_recorded(std::vector<ValidationRow>& rows, const std::string& case_name) {
  const auto path = quick_reference_path(case_name);
  compare_with_recorded(rows, read_reference_csv(path),
                        "validation/" + case_name + "/" + path.filename().string());
}

std::string rows_csv(const std::vector<ValidationRow>& rows) {
  std::string s = "case,quantity,kind,reference,value,error,tolerance,verdict,regression,source\n";
  for (const auto& r : rows)
    s += fmt::format("{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{},{},{}\n", csv_field(r.case_name),
                     csv_field(r.quantity), kind_name(r.kind), r.reference, r.value, r.error,
                     r.tolerance, verdict_name(verdict(r)), r.regression ? 1 : 0,
                     csv_field(r.source));
  return s;
}

} // namespace velum::sim
