#include "velum/sim/validation_expression.hpp"

#include "velum/core/error.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace velum::sim {

namespace {

// Recursive descent over the grammar of validation_expression.hpp.
class Parser {
public:
  Parser(std::string_view s, const ExpressionScope& scope, const std::string& where)
      : s_(s), scope_(scope), where_(where) {}

  double parse() {
    const double v = sum();
    skip();
    if (pos_ != s_.size()) fail("an operator or the end");
    return v;
  }

private:
  [[noreturn]] void fail(const char* expected) const {
    throw Error(fmt::format("{}: '{}': expected {} at column {}{}", where_, s_, expected, pos_ + 1,
                            pos_ < s_.size() ? fmt::format(" ('{}')", s_.substr(pos_)) : ""));
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double sum() {
    double v = product();
    for (;;) {
      if (eat('+'))
        v = v + product();
      else if (eat('-'))
        v = v - product();
      else
        return v;
    }
  }
  double product() {
    double v = factor();
    for (;;) {
      if (eat('*'))
        v = v * factor();
      else if (eat('/'))
        v = v / factor();
      else
        return v;
    }
  }
  static bool name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '[' ||
           c == ']';
  }
  std::string_view name() {
    skip();
    const std::size_t b = pos_;
    if (pos_ >= s_.size() ||
        !(std::isalpha(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
      fail("a name");
    while (pos_ < s_.size() && name_char(s_[pos_])) ++pos_;
    return s_.substr(b, pos_ - b);
  }
  double factor() {
    skip();
    if (eat('-')) return -factor();
    if (eat('(')) {
      const double v = sum();
      if (!eat(')')) fail("')'");
      return v;
    }
    if (pos_ < s_.size() &&
        (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '.')) {
      const std::string rest(s_.substr(pos_));
      char* end = nullptr;
      const double v = std::strtod(rest.c_str(), &end);
      if (end == rest.c_str()) fail("a number");
      pos_ += static_cast<std::size_t>(end - rest.c_str());
      return v;
    }
    const std::string_view n = name();
    if (!eat('(')) return scope_.name(n);
    if (n == "abs") {
      const double v = sum();
      if (!eat(')')) fail("')'");
      return std::abs(v);
    }
    if (n == "final" || n == "first") {
      const std::string_view column = name();
      if (!eat(')')) fail("')'");
      return scope_.history(n, column);
    }
    throw Error(
        fmt::format("{}: '{}': unknown function '{}' (known: abs, final, first)", where_, s_, n));
  }

  std::string_view s_;
  const ExpressionScope& scope_;
  const std::string& where_;
  std::size_t pos_ = 0;
};

} // namespace

double evaluate(std::string_view expr, const ExpressionScope& scope, const std::string& where) {
  return Parser(expr, scope, where).parse();
}

} // namespace velum::sim
