#pragma once
/// \file The arithmetic of a data-driven validation case (validation/<case>/validate.toml): a
/// measured value is an expression over the run's probe histories, the resolved case's keys and
/// earlier named values, e.g. `final(shape.D) / Ca` or
/// `abs(final(shape.enclosed_volume) / first(shape.enclosed_volume) - 1)`.
///
/// Grammar: `+ - * /` (left to right, `*` `/` before `+` `-`), unary `-`, parentheses, numbers;
/// names: `case.KEY` (a number of the resolved case, KEY as `--set` writes it, e.g.
/// `case.fluid.bc.y_max.velocity[0]`) or a value named earlier; functions `abs(x)`, and of a probe
/// history column (as probes.csv names it): `final(col)` (the last sample), `first(col)`.
/// Evaluated in double precision in exactly the order written, so an expression reproduces the
/// C++ it replaces bit for bit when it is written in the same order.
#include <functional>
#include <string>
#include <string_view>

namespace velum::sim {

/// What an expression's names and history functions resolve to; each throws velum::Error for an
/// unknown name or column.
struct ExpressionScope {
  std::function<double(std::string_view name)> name;
  std::function<double(std::string_view function, std::string_view column)> history;
};

/// The value of `expr`; a syntax error names `where` (e.g. "validate.toml:12: value"), the
/// position and what was expected.
double evaluate(std::string_view expr, const ExpressionScope& scope, const std::string& where);

} // namespace velum::sim
