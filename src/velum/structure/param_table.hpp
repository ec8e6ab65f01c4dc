#pragma once
/// \file ParamTable: the key/value parameters of one force term as read from a case file.
///
/// The config layer fills a ParamTable from a TOML table (and sets `context` to "file:line"
/// of the table); each term turns it into its plain Params struct with `Params::from(table)`,
/// which reads the keys its Params::spec() declares (param_spec.hpp) and rejects unknown keys
/// (with a did-you-mean) and out-of-range values. C++ users may skip the table and fill the
/// Params struct directly: its initializers are the case file's defaults.
#include <initializer_list>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace velum::structure {

/// A parameter value: a number, a string or a list of numbers (vectors, node lists).
using ParamValue = std::variant<double, std::string, std::vector<double>>;

class ParamTable {
public:
  ParamTable() = default;
  ParamTable(std::initializer_list<std::pair<const std::string, ParamValue>> init);

  /// Sets (or replaces) a key; returns *this for chaining.
  ParamTable& set(const std::string& key, ParamValue value);
  bool has(const std::string& key) const { return values_.count(key) > 0; }

  /// Typed getters: `def` when the key is absent; a wrong type throws naming the key.
  double number(const std::string& key, double def) const;
  int integer(const std::string& key, int def) const;
  std::string text(const std::string& key, const std::string& def) const;
  std::vector<double> list(const std::string& key, const std::vector<double>& def) const;

  /// Throws if a key is not in `known` (did-you-mean + the known list). `style` names the term.
  void check_known(const std::string& style, const std::vector<std::string>& known) const;

  /// Where the table came from ("case.toml:12"), prefixed to error messages; may be empty.
  std::string context;

  const std::map<std::string, ParamValue>& values() const { return values_; }

private:
  std::map<std::string, ParamValue> values_;
};

/// Prefix for error messages: "case.toml:12: spring/linear: " or "spring/linear: ".
std::string where(const ParamTable& t, const std::string& style);

} // namespace velum::structure
