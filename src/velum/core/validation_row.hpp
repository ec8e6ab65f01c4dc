#pragma once
/// \file One compared number of a validation case. A case measures numbers (`Measurement`);
/// `velum validate` judges each against its line of validation/<case>/reference.csv (reference,
/// kind, tolerance, source: sim/validation_checker.hpp), which gives a `ValidationRow`; it prints
/// the rows and writes docs/validation*.md.
///
/// A row is *checked* (a verdict: pass or fail) or *reported* (a number shown beside a reference,
/// no verdict). Checked rows compare by a relative or an absolute tolerance, or hold a bound
/// (at least / at most the reference). Only checked rows decide `velum validate`'s exit code; a
/// reported row never says "pass". A reported row whose value is not a number (NaN, ±inf) or
/// that its case marks `pass = false` (e.g. a run that did not converge) fails.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace velum {

/// How a row is judged.
enum class RowKind {
  relative, ///< |value − reference| / |reference| <= tolerance
  absolute, ///< |value − reference| <= tolerance
  at_least, ///< value >= reference (a required minimum, e.g. a convergence ratio)
  at_most,  ///< value <= reference (a limit, e.g. round-off)
  reported  ///< shown beside the reference, no verdict
};

/// One number a validation case measured, named as its line of validation/<case>/reference.csv
/// names it. The reference, the kind of check, the tolerance and the source are data, in that
/// file; a case gives a reference only where its own run computes it (another run, a solve at the
/// case's parameters), which the file marks `computed`.
struct Measurement {
  std::string quantity; ///< unique within a case, e.g. "Cd (D/h = 40)"
  double value = 0;
  bool usable = true; ///< false: the run that gave it failed (not converged), so the row fails
  std::string note;   ///< run details (dt, time reached, ...)
  double reference = std::numeric_limits<double>::quiet_NaN(); ///< for `computed` references
};

/// A measurement (usable, no computed reference).
inline Measurement measured(std::string quantity, double value, std::string note = {}) {
  Measurement m;
  m.quantity = std::move(quantity);
  m.value = value;
  m.note = std::move(note);
  return m;
}

/// The verdict printed for a row.
enum class Verdict { pass, fail, reported };

struct ValidationRow {
  std::string case_name; ///< e.g. "cylinder-re40"
  std::string quantity;  ///< what was compared, e.g. "Cd (D/h = 40)"; unique within a case
  double reference = 0;  ///< reference value, or the bound of an at-least / at-most row
  std::string source;    ///< where the reference comes from (paper, table/figure, status)
  double value = 0;      ///< Velum's value
  double error = 0;      ///< relative or absolute difference (see `kind`); bounds: the excess
  double tolerance = 0;  ///< goal on `error` (relative, absolute); unused by bounds, reported
  bool pass = false;     ///< checked: the check holds; reported: the value is usable
  std::string note;      ///< run details (dt, time reached, ...)
  RowKind kind = RowKind::absolute;
  /// Quick variants: the value is compared with its recorded value (quick-reference.csv).
  bool regression = false;
};

inline bool is_checked(RowKind k) {
  return k != RowKind::reported;
}

inline Verdict verdict(const ValidationRow& r) {
  if (!r.pass) return Verdict::fail;
  return is_checked(r.kind) ? Verdict::pass : Verdict::reported;
}

inline const char* verdict_name(Verdict v) {
  return v == Verdict::pass ? "pass" : v == Verdict::fail ? "FAIL" : "reported";
}

/// "relative", "absolute", "at-least", "at-most", "reported" (the `kind` column of the csv files).
inline const char* kind_name(RowKind k) {
  switch (k) {
  case RowKind::relative:
    return "relative";
  case RowKind::absolute:
    return "absolute";
  case RowKind::at_least:
    return "at-least";
  case RowKind::at_most:
    return "at-most";
  case RowKind::reported:
    return "reported";
  }
  return "reported";
}

namespace detail {
inline ValidationRow base_row(std::string case_name, std::string quantity, double ref,
                              std::string source, double value, std::string note) {
  ValidationRow r;
  r.case_name = std::move(case_name);
  r.quantity = std::move(quantity);
  r.reference = ref;
  r.source = std::move(source);
  r.value = value;
  r.note = std::move(note);
  return r;
}
inline double difference(double value, double ref, bool relative) {
  return relative ? std::abs(value - ref) / std::abs(ref) : std::abs(value - ref);
}
} // namespace detail

/// Checked: |value − ref| / |ref| <= tol (relative) or |value − ref| <= tol (absolute). A value
/// that is not finite fails.
inline ValidationRow check_within(std::string case_name, std::string quantity, double ref,
                                  std::string source, double value, double tol, bool relative,
                                  std::string note = {}) {
  ValidationRow r = detail::base_row(std::move(case_name), std::move(quantity), ref,
                                     std::move(source), value, std::move(note));
  r.kind = relative ? RowKind::relative : RowKind::absolute;
  r.error = detail::difference(value, ref, relative);
  r.tolerance = tol;
  r.pass = std::isfinite(value) && r.error <= tol;
  return r;
}

namespace detail {
// A bound: value >= bound (at_least) or value <= bound (at_most); error = the shortfall or excess.
inline ValidationRow bound_row(RowKind kind, std::string case_name, std::string quantity,
                               double bound, std::string source, double value, std::string note) {
  ValidationRow r = base_row(std::move(case_name), std::move(quantity), bound, std::move(source),
                             value, std::move(note));
  r.kind = kind;
  const double excess = kind == RowKind::at_least ? bound - value : value - bound;
  r.error = std::isfinite(value) ? std::max(0.0, excess) : value;
  r.pass = std::isfinite(value) && excess <= 0.0;
  return r;
}
} // namespace detail

/// Checked: value >= minimum (error = the shortfall, 0 when it holds).
inline ValidationRow check_at_least(std::string case_name, std::string quantity, double minimum,
                                    std::string source, double value, std::string note = {}) {
  return detail::bound_row(RowKind::at_least, std::move(case_name), std::move(quantity), minimum,
                           std::move(source), value, std::move(note));
}

/// Checked: value <= limit (error = the excess, 0 when it holds).
inline ValidationRow check_at_most(std::string case_name, std::string quantity, double limit,
                                   std::string source, double value, std::string note = {}) {
  return detail::bound_row(RowKind::at_most, std::move(case_name), std::move(quantity), limit,
                           std::move(source), value, std::move(note));
}

/// Reported: the value beside a reference (its difference in `error`, relative or absolute), no
/// verdict; `pass` only says the value is finite.
inline ValidationRow report_row(std::string case_name, std::string quantity, double ref,
                                std::string source, double value, bool relative = true,
                                std::string note = {}) {
  ValidationRow r = detail::base_row(std::move(case_name), std::move(quantity), ref,
                                     std::move(source), value, std::move(note));
  r.kind = RowKind::reported;
  r.error = detail::difference(value, ref, relative);
  r.tolerance = std::numeric_limits<double>::infinity();
  r.pass = std::isfinite(value);
  return r;
}

/// A relative (or absolute) check at `tol`; `tol` = +inf makes the row reported (report_row).
inline ValidationRow make_row(std::string case_name, std::string quantity, double ref,
                              std::string source, double value, double tol, bool relative = true,
                              std::string note = {}) {
  if (std::isinf(tol))
    return report_row(std::move(case_name), std::move(quantity), ref, std::move(source), value,
                      relative, std::move(note));
  return check_within(std::move(case_name), std::move(quantity), ref, std::move(source), value, tol,
                      relative, std::move(note));
}

/// Rows as an aligned text table (logs, tests): the verdict, and how each row is judged.
inline std::string format_rows(const std::vector<ValidationRow>& rows) {
  std::string out =
      fmt::format("{:<22} {:<44} {:>11} {:>11} {:>9} {:<9} {:>9} {:<8} {}\n", "case", "quantity",
                  "reference", "value", "error", "kind", "tolerance", "verdict", "source");
  for (const auto& r : rows)
    out += fmt::format("{:<22} {:<44} {:>11.5g} {:>11.5g} {:>9.3g} {:<9} {:>9.3g} {:<8} {}\n",
                       r.case_name, r.quantity, r.reference, r.value, r.error, kind_name(r.kind),
                       r.tolerance, verdict_name(verdict(r)), r.source);
  return out;
}

} // namespace velum
