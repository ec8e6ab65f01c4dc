#pragma once
/// \file ParamSpec: the one declaration of a force term's parameters.
///
/// A term's Params struct declares each key once, in `Params::spec()`: its name, the member it
/// fills, its range, unit, doc, and the phrase its errors use. The key's default is the
/// member's initializer in the struct, so a C++ user who fills the struct directly gets the
/// defaults of a case file. From this one declaration come both the style's case-file schema
/// (section(), collected by force_schema()) and the reading of a ParamTable (read(), which
/// Params::from calls): neither holds a default, a range or a key list of its own, so the
/// schema, `velum config-doc` and Params::from cannot disagree.
///
///   static const ParamSpec<P> s("load/pressure", "Uniform pressure ...", [](ParamSpec<P>& d) {
///     d.number("p", &P::p).required().unit("Pa").doc("pressure difference, > 0 inflates");
///     d.number("b", &P::b).greater_than(0).unit("m").doc("span width (2D)")
///         .expect("a span width > 0 [m]");
///   });
#include "velum/config/schema.hpp"
#include "velum/core/error.hpp"
#include "velum/structure/param_table.hpp"

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace velum::structure {

namespace detail {
/// Throws "{where}key '{name}' = {value}: expected {phrase}" if v is outside k's range; an
/// empty phrase stands for k.expectation() ("float >= 0 [Pa]").
void check_range(const std::string& where, const config::Key& k, double v,
                 const std::string& phrase);
/// Throws "{where}key '{name}' = '{value}': expected {phrase}" (phrase "" as above).
[[noreturn]] void bad_choice(const std::string& where, const config::Key& k,
                             const std::string& value, const std::string& phrase);
/// Throws "{where}key '{name}' is required: {phrase}" (phrase "" as above).
[[noreturn]] void missing(const std::string& where, const config::Key& k,
                          const std::string& phrase);
/// Throws "{where}key '{name}' = {value}: expected {phrase}" for a positive_unless rule; an
/// empty phrase stands for "> 0 (or give 'a' or 'b')", the alternatives.
[[noreturn]] void not_positive(const std::string& where, const config::Key& k, double v,
                               const std::string& phrase,
                               const std::vector<std::string>& alternatives);
} // namespace detail

template <class P>
class ParamSpec {
  struct Binding;

public:
  /// The handle of one declared key: the schema's range, unit and doc, plus how read() treats
  /// it. There is deliberately no default_value(): the default is the struct's initializer.
  class Param {
  public:
    Param& at_least(double v) { return key(&config::Key::at_least, v); }
    Param& at_most(double v) { return key(&config::Key::at_most, v); }
    Param& greater_than(double v) { return key(&config::Key::greater_than, v); }
    Param& less_than(double v) { return key(&config::Key::less_than, v); }
    /// Array length in the schema; read() leaves the length to the term, which knows Dim.
    Param& length(std::size_t lo, std::size_t hi) {
      k_.length(lo, hi);
      return *this;
    }
    Param& unit(std::string u) {
      k_.unit(std::move(u));
      return *this;
    }
    Param& doc(std::string d) {
      k_.doc(std::move(d));
      return *this;
    }
    /// The case file must give the key (no schema default); read() takes the struct's value.
    Param& required() {
      b_.required = true;
      return *this;
    }
    /// What the key expects, in read()'s errors: "a span width > 0 [m]" (default: the
    /// schema's expectation, "float > 0 [m]").
    Param& expect(std::string phrase) {
      b_.expect = std::move(phrase);
      return *this;
    }
    /// The value must be > 0 unless one of `keys` is > 0 (the alternatives that make it
    /// unneeded), checked after every key is read; errors use `phrase` (default: expect()).
    Param& positive_unless(std::vector<std::string> keys, std::string phrase = "") {
      b_.unless = std::move(keys);
      b_.unless_expect = std::move(phrase);
      return *this;
    }

  private:
    friend class ParamSpec;
    Param(config::Key& k, Binding& b) : k_(k), b_(b) {}
    Param& key(config::Key& (config::Key::*f)(double), double v) {
      (k_.*f)(v);
      return *this;
    }
    config::Key& k_;
    Binding& b_;
  };

  /// Runs `declare` on the new spec, then gives every key but the required ones the default
  /// of a value-initialized P.
  ParamSpec(std::string style, std::string doc, const std::function<void(ParamSpec&)>& declare)
      : style_(std::move(style)), section_(std::move(doc)) {
    declare(*this);
    const P defaults{};
    for (auto& b : bindings_) {
      keys_.push_back(b.key->name());
      if (!b.required) b.set_default(*b.key, defaults);
      VELUM_CHECK(b.unless.empty() || b.number, "{}: positive_unless on '{}', not a number key",
                  style_, b.key->name());
      for (const auto& other : b.unless) number_of(other);
    }
  }
  ParamSpec(const ParamSpec&) = delete; // the bindings point into section_
  ParamSpec& operator=(const ParamSpec&) = delete;

  /// A float key filling p.*m.
  Param number(std::string name, double P::*m) {
    return numeric(section_.add_float(std::move(name)), m);
  }
  /// An integer key filling p.*m.
  Param integer(std::string name, int P::*m) {
    return numeric(section_.add_int(std::move(name)), m);
  }
  /// A bool key filling p.*m (a ParamTable holds it as a number, nonzero = true).
  Param flag(std::string name, bool P::*m) {
    auto& b = bind(section_.add_bool(std::move(name)));
    b.read = [m](const ParamTable& t, const std::string&, const Binding& self, P& p) {
      p.*m = t.number(self.key->name(), p.*m ? 1.0 : 0.0) != 0.0;
    };
    b.set_default = [m](config::Key& k, const P& p) { k.default_value(p.*m); };
    return {*b.key, b};
  }
  /// A string key filling p.*m.
  Param text(std::string name, std::string P::*m) {
    auto& b = bind(section_.add_string(std::move(name)));
    b.read = [m](const ParamTable& t, const std::string&, const Binding& self, P& p) {
      p.*m = t.text(self.key->name(), p.*m);
    };
    b.set_default = [m](config::Key& k, const P& p) { k.default_value(p.*m); };
    return {*b.key, b};
  }
  /// A required list of numbers filling p.*m (vectors: one component per dimension).
  Param list(std::string name, std::vector<double> P::*m) {
    auto& b = bind(section_.add_float_array(std::move(name)));
    b.required = true;
    b.read = [m](const ParamTable& t, const std::string& w, const Binding& self, P& p) {
      if (!t.has(self.key->name())) detail::missing(w, *self.key, self.expect);
      p.*m = t.list(self.key->name(), p.*m);
      for (double v : p.*m) detail::check_range(w, *self.key, v, self.expect);
    };
    return {*b.key, b};
  }
  /// A choice key filling the enum p.*m: `values` pairs each allowed string with its value, in
  /// the order the reference lists them.
  template <class E>
  Param choice(std::string name, E P::*m, std::vector<std::pair<std::string, E>> values) {
    std::vector<std::string> names;
    for (const auto& v : values) names.push_back(v.first);
    auto& b = bind(section_.add_choice(std::move(name), std::move(names)));
    b.read = [m, values](const ParamTable& t, const std::string& w, const Binding& self, P& p) {
      const std::string s = t.text(self.key->name(), name_of(values, p.*m));
      for (const auto& [n, v] : values)
        if (n == s) {
          p.*m = v;
          return;
        }
      detail::bad_choice(w, *self.key, s, self.expect);
    };
    b.set_default = [m, values](config::Key& k, const P& p) {
      k.default_value(name_of(values, p.*m));
    };
    return {*b.key, b};
  }

  const std::string& style() const { return style_; }
  /// The style's case-file schema (its keys, defaults, ranges, units and docs).
  const config::Section& section() const { return section_; }
  /// The style's keys in declaration order, the list check_known accepts.
  const std::vector<std::string>& keys() const { return keys_; }

  /// Params from a table: rejects unknown keys, reads every key (an absent one is the struct's
  /// initializer; a wrong type or choice is refused), then checks every number against the
  /// schema's range, then the positive_unless rules, each in declaration order.
  P read(const ParamTable& t) const {
    t.check_known(style_, keys_);
    const std::string w = where(t, style_);
    P p{};
    for (const auto& b : bindings_) b.read(t, w, b, p);
    for (const auto& b : bindings_)
      if (b.number) detail::check_range(w, *b.key, b.number(p), b.expect);
    for (const auto& b : bindings_) {
      if (b.unless.empty()) continue;
      bool given = false;
      for (const auto& other : b.unless) given = given || number_of(other).number(p) > 0.0;
      const double v = b.number(p);
      if (!given && !(v > 0.0))
        detail::not_positive(w, *b.key, v, b.unless_expect.empty() ? b.expect : b.unless_expect,
                             b.unless);
    }
    return p;
  }

private:
  struct Binding {
    config::Key* key = nullptr;
    bool required = false;
    std::string expect, unless_expect;
    std::vector<std::string> unless;
    std::function<void(const ParamTable&, const std::string&, const Binding&, P&)> read;
    std::function<void(config::Key&, const P&)> set_default;
    std::function<double(const P&)> number; // number and integer keys
  };

  template <class T>
  Param numeric(config::Key& key, T P::*m) {
    auto& b = bind(key);
    b.read = [m](const ParamTable& t, const std::string&, const Binding& self, P& p) {
      if constexpr (std::is_same_v<T, int>)
        p.*m = t.integer(self.key->name(), p.*m);
      else
        p.*m = t.number(self.key->name(), p.*m);
    };
    b.set_default = [m](config::Key& k, const P& p) { k.default_value(p.*m); };
    b.number = [m](const P& p) { return static_cast<double>(p.*m); };
    return {*b.key, b};
  }
  Binding& bind(config::Key& k) {
    bindings_.push_back({});
    bindings_.back().key = &k;
    return bindings_.back();
  }
  const Binding& number_of(const std::string& name) const {
    for (const auto& b : bindings_)
      if (b.key->name() == name && b.number) return b;
    throw Error(fmt::format("{}: positive_unless names '{}', not a number key", style_, name));
  }
  template <class E>
  static std::string name_of(const std::vector<std::pair<std::string, E>>& values, E v) {
    for (const auto& [n, e] : values)
      if (e == v) return n;
    throw Error("ParamSpec: a choice's default is not one of its choices");
  }

  std::string style_;
  config::Section section_;
  std::deque<Binding> bindings_; // a deque: Param handles keep references while declaring
  std::vector<std::string> keys_;
};

} // namespace velum::structure
