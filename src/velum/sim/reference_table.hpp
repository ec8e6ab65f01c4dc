#pragma once
/// \file The reference tables of the validation cases: validation/<case>/reference.csv (what
/// each measured quantity is judged against) and validation/<case>/quick-reference.csv (the
/// quick variant's recorded values). One format: the columns
/// `quantity,value,kind,tolerance,source`, one line per quantity, fields quoted as in RFC 4180
/// where they hold a comma or a quote.
///
/// - `quantity`: the name the case measures it under (unique in the file);
/// - `value`: the reference (a number), or `computed` where the case's own run gives it (another
///   run, a solve at the case's parameters);
/// - `kind`: `relative` or `absolute` (checked: |value − reference| / |reference| or
///   |value − reference| at most `tolerance`), `at-least` or `at-most` (a bound: the reference is
///   the bound), `reported` or `reported-absolute` (shown beside the reference with its relative or
///   absolute difference, no verdict);
/// - `tolerance`: a number >= 0 for `relative` and `absolute`; empty for the others;
/// - `source`: the paper, table or figure; or how the reference was derived.
#include "velum/core/validation_row.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace velum::sim {

/// One line of a reference table.
struct ReferenceLine {
  std::string quantity;
  double value = 0;      ///< the reference (unused when `computed`)
  bool computed = false; ///< the case's run gives the reference (Measurement::reference)
  RowKind kind = RowKind::relative;
  bool relative = true; ///< reported rows: the difference shown is relative (else absolute)
  double tolerance = 0; ///< relative and absolute rows
  std::string source;
};

/// Which kinds a table may hold: every kind (reference.csv), or only `relative` and `absolute`
/// with numeric values (quick-reference.csv: recorded values).
enum class TableKinds { all, recorded_values };

/// Parses a reference table; `origin` names the file in errors (velum::Error with the file, the
/// line and what was expected).
std::vector<ReferenceLine> parse_reference_csv(const std::string& text, const std::string& origin,
                                               TableKinds kinds = TableKinds::recorded_values);

/// Reads and parses `path`; a missing file gives no lines (every row then fails and says so).
std::vector<ReferenceLine> read_reference_csv(const std::filesystem::path& path,
                                              TableKinds kinds = TableKinds::recorded_values);

} // namespace velum::sim
