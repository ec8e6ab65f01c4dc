#include "velum/structure/param_spec.hpp"

#include "velum/core/strings.hpp"

namespace velum::structure::detail {

namespace {
std::string phrase_or_expectation(const config::Key& k, const std::string& phrase) {
  return phrase.empty() ? k.expectation() : phrase;
}

[[noreturn]] void bad_number(const std::string& where, const config::Key& k, double v,
                             const std::string& phrase) {
  throw Error(fmt::format("{}key '{}' = {}: expected {}", where, k.name(), v, phrase));
}
} // namespace

void check_range(const std::string& where, const config::Key& k, double v,
                 const std::string& phrase) {
  if (!k.in_range(v)) bad_number(where, k, v, phrase_or_expectation(k, phrase));
}

void bad_choice(const std::string& where, const config::Key& k, const std::string& value,
                const std::string& phrase) {
  throw Error(fmt::format("{}key '{}' = '{}': expected {}", where, k.name(), value,
                          phrase_or_expectation(k, phrase)));
}

void missing(const std::string& where, const config::Key& k, const std::string& phrase) {
  throw Error(
      fmt::format("{}key '{}' is required: {}", where, k.name(), phrase_or_expectation(k, phrase)));
}

void not_positive(const std::string& where, const config::Key& k, double v,
                  const std::string& phrase, const std::vector<std::string>& alternatives) {
  if (!phrase.empty()) bad_number(where, k, v, phrase);
  std::vector<std::string> quoted;
  for (const auto& a : alternatives) quoted.push_back("'" + a + "'");
  bad_number(where, k, v, fmt::format("> 0 (or give {})", join(quoted, " or ")));
}

} // namespace velum::structure::detail
