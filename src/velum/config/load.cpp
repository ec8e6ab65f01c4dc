#include "velum/config/load.hpp"
#include "velum/config/toml_guard.hpp"

#include "velum/core/strings.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <tuple>
#include <unordered_map>

namespace velum::config {

namespace {

std::string summary(const std::string& source, const std::vector<std::string>& problems) {
  if (problems.size() == 1) return problems.front();
  std::string s = fmt::format("{}: {} problems in the case:", source, problems.size());
  for (const auto& p : problems) s += "\n  " + p;
  return s;
}

std::string join_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string toml_type_name(const toml::node& v) {
  switch (v.type()) {
  case toml::node_type::boolean:
    return "bool";
  case toml::node_type::integer:
    return "int";
  case toml::node_type::floating_point:
    return "float";
  case toml::node_type::string:
    return "string";
  case toml::node_type::array:
    return v.as_array()->is_array_of_tables() ? "array of tables" : "array";
  case toml::node_type::table:
    return "table";
  default:
    return "date/time";
  }
}

std::string toml_text(const toml::node& v) {
  if (const auto* b = v.as_boolean()) return Node(b->get()).to_toml_value();
  if (const auto* i = v.as_integer()) return Node(i->get()).to_toml_value();
  if (const auto* d = v.as_floating_point()) return Node(d->get()).to_toml_value();
  if (const auto* s = v.as_string()) return Node(s->get()).to_toml_value();
  if (const auto* a = v.as_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < a->size(); ++i) s += (i ? ", " : "") + toml_text(*a->get(i));
    return s + "]";
  }
  if (v.is_table()) return "(a table)";
  std::ostringstream os; // dates and times
  v.visit([&](auto&& x) { os << x; });
  return os.str();
}

/// The value as written in TOML, shortened for messages.
std::string describe(const toml::node& v) {
  if (v.is_table()) return "(a table)";
  if (v.is_array() && v.as_array()->is_array_of_tables()) return "(an array of tables)";
  std::string s = toml_text(v);
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

/// One validation pass: collects problems instead of stopping at the first.
class Validator {
public:
  explicit Validator(std::string source) : source_(std::move(source)) {}

  /// Sorted by position at the end: overrides and whole-file problems first, then by line.
  struct Problem {
    std::size_t line = 0, column = 0;
    std::string text;
  };
  std::vector<Problem> problems;
  /// Nodes created or replaced by --set overrides -> "--set key=value".
  std::unordered_map<const toml::node*, std::string> override_origin;

  std::string origin(const toml::node& n) const {
    if (auto it = override_origin.find(&n); it != override_origin.end()) return it->second;
    const auto& b = n.source().begin;
    if (b.line == 0) return source_;
    return fmt::format("{}:{}:{}", source_, b.line, b.column);
  }

  void problem(const std::string& where, const std::string& what) {
    Problem p{0, 0, where + ": " + what};
    if (where.size() > source_.size() && where.compare(0, source_.size(), source_) == 0)
      std::sscanf(where.c_str() + source_.size(), ":%zu:%zu", &p.line, &p.column);
    problems.push_back(std::move(p));
  }

  void apply_override(toml::table& root, const std::string& expr);
  Node section(const Section& s, const toml::table* t, const std::string& path,
               const std::string& where);

private:
  std::optional<Node> value(const Key& k, const toml::node& v, const std::string& path);
  std::optional<Node> scalar(const Key& k, Type t, const toml::node& v, const std::string& path,
                             const std::string& where);
  void mark(const toml::node& n, const std::string& where);

  std::string source_;
};

std::optional<Node> Validator::scalar(const Key& k, Type t, const toml::node& v,
                                      const std::string& path, const std::string& where) {
  auto wrong_type = [&] {
    problem(where, fmt::format("{} = {}: expected {}, got {}", path, describe(v), k.expectation(),
                               toml_type_name(v)));
    return std::nullopt;
  };
  auto out_of_range = [&] {
    problem(where,
            fmt::format("{} = {}: out of range: expected {}", path, describe(v), k.expectation()));
    return std::nullopt;
  };
  std::optional<Node> n;
  switch (t) {
  case Type::Bool:
    if (!v.is_boolean()) return wrong_type();
    n = Node(v.as_boolean()->get());
    break;
  case Type::Int: {
    if (!v.is_integer()) return wrong_type();
    const std::int64_t i = v.as_integer()->get();
    if (!k.in_range(static_cast<double>(i))) return out_of_range();
    n = Node(i);
    break;
  }
  case Type::Float: {
    double d = 0;
    if (v.is_floating_point())
      d = v.as_floating_point()->get();
    else if (v.is_integer())
      d = static_cast<double>(v.as_integer()->get());
    else
      return wrong_type();
    if (!std::isfinite(d)) {
      problem(where,
              fmt::format("{} = {}: expected a finite {}", path, describe(v), k.expectation()));
      return std::nullopt;
    }
    if (!k.in_range(d)) return out_of_range();
    n = Node(d);
    break;
  }
  case Type::String: {
    if (!v.is_string()) return wrong_type();
    const std::string& s = v.as_string()->get();
    const auto& c = k.allowed();
    if (!c.empty() && std::find(c.begin(), c.end(), s) == c.end()) {
      const std::string hint = did_you_mean(s, c);
      problem(where, fmt::format(
                         "{} = {}: not an allowed choice{}; expected one of: {}", path, describe(v),
                         hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint), join(c)));
      return std::nullopt;
    }
    n = Node(s);
    break;
  }
  default:
    return wrong_type();
  }
  n->set_location(path, where);
  return n;
}

std::optional<Node> Validator::value(const Key& k, const toml::node& v, const std::string& path) {
  const std::string where = origin(v);
  switch (k.type()) {
  case Type::Array: {
    const toml::array* a = v.as_array();
    if (!a || (a->is_array_of_tables() && !a->empty())) {
      problem(where, fmt::format("{} = {}: expected {}, got {}", path, describe(v), k.expectation(),
                                 toml_type_name(v)));
      return std::nullopt;
    }
    if (!k.length_ok(a->size())) {
      problem(where, fmt::format("{} = {}: wrong length {}: expected {}", path, describe(v),
                                 a->size(), k.expectation()));
      return std::nullopt;
    }
    Node n = Node::array();
    n.set_location(path, where);
    bool ok = true;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string ep = fmt::format("{}[{}]", path, i);
      // Elements without their own position (from --set) take the array's origin.
      const std::string ew =
          override_origin.count(&e) || e.source().begin.line == 0 ? where : origin(e);
      if (auto en = scalar(k, k.element(), e, ep, ew))
        n.push_back(std::move(*en));
      else
        ok = false;
    }
    if (!ok) return std::nullopt;
    return n;
  }
  case Type::Table:
    if (!v.is_table()) {
      problem(where, fmt::format("{} = {}: expected a table [{}], got {}", path, describe(v), path,
                                 toml_type_name(v)));
      return std::nullopt;
    }
    return section(*k.section(), v.as_table(), path, where);
  case Type::TableArray: {
    const toml::array* a = v.as_array();
    if (!a || !(a->empty() || a->is_array_of_tables())) {
      problem(where, fmt::format("{} = {}: expected an array of tables [[{}]], got {}", path,
                                 describe(v), path, toml_type_name(v)));
      return std::nullopt;
    }
    Node n = Node::array();
    n.set_location(path, where);
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      n.push_back(section(*k.section(), e.as_table(), fmt::format("{}[{}]", path, i), origin(e)));
    }
    return n;
  }
  default:
    return scalar(k, k.type(), v, path, where);
  }
}

Node Validator::section(const Section& s, const toml::table* t, const std::string& path,
                        const std::string& where) {
  Node out = Node::table();
  out.set_location(path, where);
  const std::string table_name = path.empty() ? "at the top level" : "in [" + path + "]";

  std::vector<const Key*> keys;
  for (const Key& k : s.keys()) keys.push_back(&k);
  bool style_known = true;
  std::string style_note;
  if (s.is_polymorphic()) {
    const std::string& dk = s.discriminator_key();
    const std::string dpath = join_path(path, dk);
    const toml::node* d = t ? t->get(dk) : nullptr;
    std::string name;
    std::string dwhere = where + " (default)";
    if (!d && s.default_style().empty()) {
      problem(where, fmt::format("missing required key '{}' {}: expected one of: {}", dpath,
                                 table_name, join(s.style_names())));
    } else if (d && !d->is_string()) {
      problem(origin(*d), fmt::format("{} = {}: expected a style name (string), got {}", dpath,
                                      describe(*d), toml_type_name(*d)));
    } else {
      name = d ? d->as_string()->get() : s.default_style();
      if (d) dwhere = origin(*d);
    }
    const Section* style = name.empty() ? nullptr : s.find_style(name);
    if (style) {
      Node& dn = out.set(dk, Node(name));
      dn.set_location(dpath, dwhere);
      for (const Key& k : style->keys()) keys.push_back(&k);
      style_note = fmt::format(" for {} \"{}\"", dk, name);
    } else {
      style_known = false;
      if (!name.empty()) {
        const std::string hint = did_you_mean(name, s.style_names());
        problem(dwhere, fmt::format("{} = \"{}\": unknown style{}; known styles: {}", dpath, name,
                                    hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                                    join(s.style_names())));
      }
    }
  }

  for (const Key* k : keys) {
    const std::string kp = join_path(path, k->name());
    const toml::node* v = t ? t->get(k->name()) : nullptr;
    if (v) {
      if (auto n = value(*k, *v, kp)) out.set(k->name(), std::move(*n));
    } else if (k->type() == Type::Table) {
      out.set(k->name(), section(*k->section(), nullptr, kp, where));
    } else if (k->type() == Type::TableArray) {
      out.set(k->name(), Node::array()).set_location(kp, where);
    } else if (k->default_node()) {
      Node& n = out.set(k->name(), *k->default_node());
      n.set_location(kp, where + " (default)");
    } else if (k->is_required()) {
      problem(where, fmt::format("missing required key '{}' {}{}: expected {}{}", kp, table_name,
                                 style_note, k->expectation(),
                                 k->doc_text().empty() ? "" : " (" + k->doc_text() + ")"));
    }
  }

  if (t) {
    std::vector<std::string> known;
    for (const Key* k : keys) known.push_back(k->name());
    for (auto&& [key, val] : *t) {
      const std::string name(key.str());
      if (s.is_polymorphic() && name == s.discriminator_key()) continue;
      if (std::find(known.begin(), known.end(), name) != known.end()) continue;
      if (!style_known) continue; // the style's keys are unknown: do not flag them all
      std::string elsewhere;      // a key of another style: say which rather than guess a typo
      if (s.is_polymorphic()) {
        std::vector<std::string> owners;
        for (const std::string& st : s.style_names())
          if (s.find_style(st)->find(name)) owners.push_back("\"" + st + "\"");
        if (!owners.empty())
          elsewhere =
              fmt::format(" (it is a key of {} {})", s.discriminator_key(), join(owners, " or "));
      }
      const std::string hint = elsewhere.empty() ? did_you_mean(name, known) : "";
      const auto& kb = key.source().begin; // point at the key, not its value
      const std::string kwhere = override_origin.count(&val) || kb.line == 0
                                     ? origin(val)
                                     : fmt::format("{}:{}:{}", source_, kb.line, kb.column);
      problem(kwhere,
              fmt::format("unknown key '{}'{}; allowed {}{}: {}", join_path(path, name),
                          hint.empty() ? elsewhere : fmt::format(" (did you mean '{}'?)", hint),
                          table_name, style_note, known.empty() ? "(none)" : join(known)));
    }
  }
  return out;
}

void Validator::mark(const toml::node& n, const std::string& where) {
  override_origin[&n] = where;
  if (const toml::array* a = n.as_array())
    for (const toml::node& e : *a) mark(e, where);
  if (const toml::table* t = n.as_table())
    for (auto&& [k, v] : *t) mark(v, where);
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

void Validator::apply_override(toml::table& root, const std::string& expr) {
  const std::string where = "--set " + expr;
  if (std::any_of(expr.begin(), expr.end(),
                  [](unsigned char c) { return c < 0x20 && c != '\t'; })) {
    // "a=1\nb=2" would parse as two keys and drop or smuggle the second: one --set per key.
    problem(where, "a line break or control character in --set: give one key=value per --set");
    return;
  }
  const auto eq = expr.find('=');
  if (eq == std::string::npos) {
    problem(where, "expected key=value, e.g. --set fluid.nu=0.01");
    return;
  }
  const std::string key = trim(std::string_view(expr).substr(0, eq));
  const std::string text = trim(std::string_view(expr).substr(eq + 1));

  // Key path: name(.name)* where each name may carry one [index].
  struct Segment {
    std::string name;
    std::optional<std::size_t> index;
  };
  std::vector<Segment> segs;
  std::size_t pos = 0;
  while (pos <= key.size()) {
    const auto dot = std::min(key.find('.', pos), key.size());
    std::string part = key.substr(pos, dot - pos);
    Segment seg;
    if (const auto br = part.find('['); br != std::string::npos) {
      const std::string idx = part.substr(br + 1, part.size() - br - 2);
      if (part.back() != ']' || idx.empty() || idx.size() > 9 ||
          idx.find_first_not_of("0123456789") != std::string::npos) {
        problem(where, fmt::format("bad index in key '{}': expected name[N]", key));
        return;
      }
      seg.index = std::stoul(idx);
      part.resize(br);
    }
    if (part.empty()) {
      problem(where, fmt::format("bad key '{}': expected dotted names like fluid.nu", key));
      return;
    }
    seg.name = part;
    segs.push_back(seg);
    pos = dot + 1;
  }

  // Value: TOML syntax; a bare word is taken as a string.
  toml::table parsed;
  try {
    const TomlGuard guarded = guard_toml_text("v = " + text);
    if (!guarded.ok()) throw toml::parse_error("not ASCII", toml::source_region{});
    parsed = toml::parse(guarded.text, where);
  } catch (const toml::parse_error& e) {
    const bool looks_structured =
        !text.empty() && std::string_view("[{\"'").find(text[0]) != std::string_view::npos;
    if (looks_structured || text.empty()) {
      problem(where, fmt::format("value '{}' is not a TOML value: {}", text, e.description()));
      return;
    }
    parsed = toml::table{};
    parsed.insert("v", text);
  }
  toml::node& value = *parsed.get("v");

  toml::table* cur = &root;
  std::string done; // the key path walked so far, for messages
  for (std::size_t s = 0; s < segs.size(); ++s) {
    const Segment& seg = segs[s];
    const bool last = s + 1 == segs.size();
    done = join_path(done, seg.name);
    toml::node* n = cur->get(seg.name);
    if (last && !seg.index) {
      value.visit([&](auto&& x) { cur->insert_or_assign(seg.name, std::move(x)); });
      mark(*cur->get(seg.name), where);
      return;
    }
    if (!n) {
      if (seg.index && *seg.index != 0) {
        problem(where, fmt::format("'{}' is not in the case, so it has no element [{}] (index 0 "
                                   "creates it)",
                                   done, *seg.index));
        return;
      }
      if (seg.index)
        cur->insert(seg.name, toml::array{});
      else
        cur->insert(seg.name, toml::table{});
      n = cur->get(seg.name);
      mark(*n, where);
    }
    if (seg.index) {
      toml::array* a = n->as_array();
      if (!a) {
        problem(where, fmt::format("'{}' is a {}, not an array", done, toml_type_name(*n)));
        return;
      }
      const std::size_t i = *seg.index;
      if (i > a->size()) {
        problem(where, fmt::format("index {} out of range: '{}' has {} elements (index {} "
                                   "appends one)",
                                   i, done, a->size(), a->size()));
        return;
      }
      if (last) {
        if (i == a->size())
          value.visit([&](auto&& x) { a->push_back(std::move(x)); });
        else
          value.visit([&](auto&& x) {
            a->replace(a->begin() + static_cast<std::ptrdiff_t>(i), std::move(x));
          });
        mark(*a->get(i), where);
        return;
      }
      if (i == a->size()) {
        a->push_back(toml::table{});
        mark(*a->get(i), where);
      }
      n = a->get(i);
      done += fmt::format("[{}]", i);
    }
    if (n->is_array() && !seg.index) {
      problem(where, fmt::format("'{}' is an array: name one element, e.g. {}[0]", done, done));
      return;
    }
    if (!n->is_table()) {
      problem(where, fmt::format("'{}' is a {}, not a table", done, toml_type_name(*n)));
      return;
    }
    cur = n->as_table();
  }
}

Node load(const Section& schema, std::string_view text, const std::string& source,
          const std::vector<std::string>& overrides) {
  toml::table root;
  const TomlGuard guarded = guard_toml_text(text);
  if (!guarded.ok())
    throw ConfigError(source, {fmt::format("{}:{}", source, guarded.problem(text))});
  try {
    root = toml::parse(guarded.text, source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw ConfigError(source, {fmt::format("{}:{}:{}: TOML syntax error: {}", source, b.line,
                                           b.column, e.description())});
  }
  Validator v(source);
  for (const std::string& o : overrides) v.apply_override(root, o);
  Node resolved = v.section(schema, &root, "", source);
  if (!v.problems.empty()) {
    std::stable_sort(v.problems.begin(), v.problems.end(), [](const auto& a, const auto& b) {
      return std::tie(a.line, a.column) < std::tie(b.line, b.column);
    });
    std::vector<std::string> texts;
    for (auto& p : v.problems) texts.push_back(std::move(p.text));
    throw ConfigError(source, std::move(texts));
  }
  return resolved;
}

} // namespace

ConfigError::ConfigError(const std::string& source, std::vector<std::string> problems)
    : Error(summary(source, problems)), problems_(std::move(problems)) {}

Node load_string(const Section& schema, std::string_view toml_text, std::string_view source_name,
                 const std::vector<std::string>& overrides) {
  return load(schema, toml_text, std::string(source_name), overrides);
}

Node load_file(const Section& schema, const std::filesystem::path& path,
               const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  VELUM_CHECK(in, "cannot read case file '{}': {}", path.string(),
              std::filesystem::exists(path) ? "permission denied or not a file" : "no such file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return load(schema, ss.str(), path.string(), overrides);
}

} // namespace velum::config
