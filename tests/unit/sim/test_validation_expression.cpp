// The expressions of validate.toml (sim/validation_expression.hpp): precedence, left-to-right
// order (bit for bit as the C++ it replaces), names, history functions, clear errors.
#include "velum/core/error.hpp"
#include "velum/sim/validation_expression.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace velum;
using namespace velum::sim;

namespace {
ExpressionScope scope() {
  ExpressionScope s;
  s.name = [](std::string_view n) {
    if (n == "case.fluid.nu") return 0.1;
    if (n == "case.membrane[0].force[0].E") return 32.0;
    if (n == "Ca") return 1.0 / 120.0;
    throw Error("unknown name " + std::string(n));
  };
  s.history = [](const HistoryCall& c) {
    for (auto col : c.columns)
      if (col != "shape.D" && col != "tail.y") throw Error("no probe column " + std::string(col));
    if (c.function == "period_mean")
      return c.numbers[0] + 10.0 * static_cast<double>(c.numbers.size());
    if (c.function == "amplitude") return c.numbers.size() == 2 ? c.numbers[1] : -1.0;
    return c.function == "final" ? 0.0175 : 0.0;
  };
  return s;
}
double eval(const char* e) {
  return evaluate(e, scope(), "validate.toml:3");
}
std::string error_of(const char* e) {
  try {
    (void)eval(e);
  } catch (const Error& x) {
    return x.what();
  }
  return {};
}
} // namespace

TEST(ValidationExpression, ArithmeticInTheOrderWritten) {
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3"), 7.0);
  EXPECT_DOUBLE_EQ(eval("(1 + 2) * 3"), 9.0);
  EXPECT_DOUBLE_EQ(eval("8 / 4 / 2"), 1.0);
  EXPECT_DOUBLE_EQ(eval("-2 * -3"), 6.0);
  EXPECT_DOUBLE_EQ(eval("1e-3 * 2.5E2"), 0.25);
  EXPECT_DOUBLE_EQ(eval("abs(1 - 3)"), 2.0);
  EXPECT_EQ(eval("log2(0.3 / 0.075)"), std::log2(0.3 / 0.075));
  // Left to right, as C++ evaluates a * b * c / d: the same double, not merely a close one.
  const double mu = 0.1, sr = 0.1, a = 1.0, Eh = 32.0;
  EXPECT_EQ(eval("case.fluid.nu * 0.1 * 1.0 / (3.0 * case.membrane[0].force[0].E / 8.0)"),
            mu * sr * a / (3.0 * Eh / 8.0));
  EXPECT_EQ(eval("final(shape.D) / Ca"), 0.0175 / (1.0 / 120.0));
  EXPECT_EQ(eval("first(shape.D)"), 0.0);
  // Columns first, then numbers, which are expressions.
  EXPECT_EQ(eval("amplitude(tail.y, 60, 2 * 2)"), 4.0);
  EXPECT_EQ(eval("amplitude(tail.y, 60)"), -1.0);
  EXPECT_EQ(eval("2.0 * period_mean(shape.D, tail.y, 7)"), 2.0 * 17.0);
}

TEST(ValidationExpression, ErrorsSayWhereAndWhat) {
  EXPECT_NE(error_of("1 +").find("validate.toml:3: '1 +': expected a name at column 4"),
            std::string::npos)
      << error_of("1 +");
  EXPECT_NE(error_of("(1 + 2").find("expected ')'"), std::string::npos);
  EXPECT_NE(error_of("1 2").find("expected an operator or the end at column 3"), std::string::npos);
  EXPECT_NE(error_of("median(shape.D)")
                .find("unknown function 'median' (known: abs, log2, max_of, final, "),
            std::string::npos);
  EXPECT_NE(error_of("mean(shape.D)").find("mean() takes 1 column and 1 to 2 numbers, not 0"),
            std::string::npos)
      << error_of("mean(shape.D)");
  EXPECT_NE(error_of("period_mean(shape.D, 7)").find("expected a name"), std::string::npos);
  EXPECT_NE(error_of("final(shape.X)").find("no probe column shape.X"), std::string::npos);
  EXPECT_NE(error_of("Cb * 2").find("unknown name Cb"), std::string::npos);
}

TEST(ValidationExpression, MaxOfIsTheLargestOfItsNumbers) {
  EXPECT_EQ(eval("max_of(2)"), 2.0);
  EXPECT_EQ(eval("max_of(1e-16, 3e-16, 2e-16)"), 3e-16);
  EXPECT_EQ(eval("max_of(-1, -2 * 3) + 1"), 0.0);
  EXPECT_EQ(eval("max_of(final(shape.D), Ca)"), 0.0175);
  EXPECT_NE(error_of("max_of(1, 2").find("expected ',' or ')'"), std::string::npos);
}
