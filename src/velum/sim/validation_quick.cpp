#include "velum/sim/validation_quick.hpp"

#include "velum/core/error.hpp"
#include "velum/core/log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>

namespace velum::sim {

namespace {

// The fields of one csv record starting at `pos` (RFC 4180: quoted fields may hold commas,
// doubled quotes and newlines); `pos` moves past the record's line end, `line` counts lines.
std::vector<std::string> csv_record(const std::string& text, std::size_t& pos, int& line,
                                    const std::string& origin) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  const int first = line;
  while (pos < text.size()) {
    const char c = text[pos++];
    if (quoted) {
      if (c == '"' && pos < text.size() && text[pos] == '"') {
        fields.back() += '"';
        ++pos;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '\n') {
      ++line;
      break;
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  VELUM_CHECK(!quoted, "{}:{}: a quoted field is not closed (missing '\"')", origin, first);
  return fields;
}

double number(const std::string& s, const std::string& origin, int line, const char* column) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  VELUM_CHECK(!s.empty() && end == s.c_str() + s.size() && errno != ERANGE,
              "{}:{}: column '{}' must be a number, not '{}'", origin, line, column, s);
  return v;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

} // namespace

std::vector<RecordedValue> parse_reference_csv(const std::string& text, const std::string& origin) {
  std::vector<RecordedValue> out;
  std::size_t pos = 0;
  int line = 1;
  const std::vector<std::string> header = {"quantity", "value", "kind", "tolerance", "source"};
  const int header_line = line;
  VELUM_CHECK(csv_record(text, pos, line, origin) == header,
              "{}:{}: the header must be 'quantity,value,kind,tolerance,source'", origin,
              header_line);
  while (pos < text.size()) {
    const int at = line;
    const auto f = csv_record(text, pos, line, origin);
    if (f.size() == 1 && f[0].empty()) continue; // blank line
    VELUM_CHECK(f.size() == 5,
                "{}:{}: expected 5 fields (quantity,value,kind,tolerance,source), "
                "found {}",
                origin, at, f.size());
    RecordedValue r;
    r.quantity = f[0];
    r.value = number(f[1], origin, at, "value");
    VELUM_CHECK(f[2] == "relative" || f[2] == "absolute",
                "{}:{}: column 'kind' must be 'relative' or 'absolute', not '{}'", origin, at,
                f[2]);
    r.kind = f[2] == "relative" ? RowKind::relative : RowKind::absolute;
    r.tolerance = number(f[3], origin, at, "tolerance");
    VELUM_CHECK(r.tolerance >= 0.0, "{}:{}: column 'tolerance' must be >= 0, not {}", origin, at,
                f[3]);
    r.source = f[4];
    VELUM_CHECK(std::none_of(out.begin(), out.end(),
                             [&](const RecordedValue& o) { return o.quantity == r.quantity; }),
                "{}:{}: quantity '{}' appears twice", origin, at, r.quantity);
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<RecordedValue> read_reference_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return {};
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_reference_csv(text, path.string());
}

std::filesystem::path quick_reference_path(const std::string& case_name) {
  return std::filesystem::path(VELUM_SOURCE_DIR) / "validation" / case_name / "quick-reference.csv";
}

void compare_with_recorded(std::vector<ValidationRow>& rows,
                           const std::vector<RecordedValue>& recorded, const std::string& file) {
  for (auto& r : rows) {
    if (r.kind == RowKind::at_least || r.kind == RowKind::at_most) continue;
    const auto it = std::find_if(recorded.begin(), recorded.end(),
                                 [&](const RecordedValue& v) { return v.quantity == r.quantity; });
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
