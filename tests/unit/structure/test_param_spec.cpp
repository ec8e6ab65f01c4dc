// The parameters of a force term are declared once, in its Params::spec() (param_spec.hpp).
// ParamSpec is tested on a toy struct; then, for every registered style of either dimension,
// Params::from (reached through make_term) is held to the style's case-file schema: an absent
// key behaves as its schema default, a value outside its schema range or choices is refused
// naming the key, a positive value inside it is not refused for that key, and only the schema's
// keys are accepted. A default or a range written a second time in a term's from() makes one of
// these fail.
#include "meshes.hpp"
#include "velum/core/error.hpp"
#include "velum/structure/param_spec.hpp"
#include "velum/structure/term_schema.hpp"
#include "velum/structure/terms.hpp"

#include <gtest/gtest.h>

#include <set>

namespace velum::structure {
namespace {

enum class Mode { one, two };

struct Toy {
  double a = 2.0;
  double c = 0.0;
  int n = -1;
  bool on = true;
  std::string name = "x";
  Mode mode = Mode::two;
  std::vector<double> v;
};

const ParamSpec<Toy>& toy() {
  static const ParamSpec<Toy> s("toy/style", "A toy", [](ParamSpec<Toy>& d) {
    d.number("a", &Toy::a).greater_than(0).unit("m").doc("a length").expect("a length > 0 [m]");
    d.number("c", &Toy::c).at_least(0).positive_unless({"a"});
    d.integer("n", &Toy::n).at_least(-1);
    d.flag("on", &Toy::on);
    d.text("name", &Toy::name);
    d.choice("mode", &Toy::mode, {{"one", Mode::one}, {"two", Mode::two}});
    d.list("v", &Toy::v).length(2, 3).expect("a vector");
  });
  return s;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ParamSpec, DefaultsAreTheStructsInitializers) {
  const auto& sec = toy().section();
  EXPECT_EQ(sec.doc(), "A toy");
  EXPECT_EQ(toy().keys(), (std::vector<std::string>{"a", "c", "n", "on", "name", "mode", "v"}));
  EXPECT_EQ(sec.find("a")->default_node()->to_toml_value(), config::Node(2.0).to_toml_value());
  EXPECT_EQ(sec.find("n")->default_node()->to_toml_value(),
            config::Node(std::int64_t{-1}).to_toml_value());
  EXPECT_EQ(sec.find("on")->default_node()->to_toml_value(), "true");
  EXPECT_EQ(sec.find("name")->default_node()->as_string(), "x");
  EXPECT_EQ(sec.find("mode")->default_node()->as_string(), "two");
  EXPECT_EQ(sec.find("mode")->allowed(), (std::vector<std::string>{"one", "two"}));
  EXPECT_TRUE(sec.find("v")->is_required());
  EXPECT_EQ(sec.find("a")->range_text(), "0 < x");
  EXPECT_EQ(sec.find("a")->unit_text(), "m");
}

TEST(ParamSpec, ReadFillsTheMembers) {
  const Toy p = toy().read({{"v", std::vector<double>{1, 2}},
                            {"c", 0.5},
                            {"n", 3.0},
                            {"on", 0.0},
                            {"name", std::string("y")},
                            {"mode", std::string("one")}});
  EXPECT_EQ(p.a, 2.0);
  EXPECT_EQ(p.c, 0.5);
  EXPECT_EQ(p.n, 3);
  EXPECT_FALSE(p.on);
  EXPECT_EQ(p.name, "y");
  EXPECT_EQ(p.mode, Mode::one);
  EXPECT_EQ(p.v, (std::vector<double>{1, 2}));
}

TEST(ParamSpec, ReadChecksWhatTheSchemaDeclares) {
  const auto v = std::vector<double>{1, 2};
  auto err = [&](ParamTable t) { return error_of([&] { toy().read(t); }); };
  EXPECT_EQ(err({}), "toy/style: key 'v' is required: a vector");
  EXPECT_EQ(err({{"v", v}, {"a", 0.0}}), "toy/style: key 'a' = 0: expected a length > 0 [m]");
  EXPECT_EQ(err({{"v", v}, {"c", -1.0}}), "toy/style: key 'c' = -1: expected float with 0 <= x");
  EXPECT_EQ(err({{"v", v}, {"n", -2.0}}), "toy/style: key 'n' = -2: expected int with -1 <= x");
  EXPECT_EQ(err({{"v", v}, {"mode", std::string("three")}}),
            "toy/style: key 'mode' = 'three': expected string (one of: one, two)");
  EXPECT_NE(err({{"v", v}, {"b", 1.0}}).find("unknown key 'b'"), std::string::npos);
  // c = 0 is fine while a > 0 stands in for it
  EXPECT_EQ(err({{"v", v}}), "");
  ParamTable with_context{{"v", v}, {"a", 0.0}};
  with_context.context = "case.toml:7";
  EXPECT_EQ(err(with_context), "case.toml:7: toy/style: key 'a' = 0: expected a length > 0 [m]");
}

TEST(ParamSpec, PositiveUnlessNamesTheAlternatives) {
  struct Two {
    double k = 0.0, E = 0.0;
  };
  const ParamSpec<Two> s("two/keys", "", [](ParamSpec<Two>& d) {
    d.number("k", &Two::k).at_least(0);
    d.number("E", &Two::E).at_least(0).positive_unless({"k"});
  });
  EXPECT_EQ(error_of([&] { s.read({}); }), "two/keys: key 'E' = 0: expected > 0 (or give 'k')");
  EXPECT_EQ(s.read({{"k", 1.0}}).E, 0.0);
  EXPECT_EQ(s.read({{"E", 3.0}}).E, 3.0);
}

// ------------------------------------------------------------------ every registered style

template <int Dim>
Membrane<Dim> closed_rest() {
  if constexpr (Dim == 2) {
    auto r = testing::ring(11, 1.0);
    Membrane<2> m(r.topo, testing::perturbed<2>(r.x, 0.05, 2));
    m.set_masses({MassDistribution::lumped, 2.0});
    return m;
  } else {
    auto s = testing::icosphere(1, 1.0);
    Membrane<3> m(s.topo, testing::perturbed<3>(s.x, 0.04, 4));
    m.set_masses({MassDistribution::lumped, 2.0});
    return m;
  }
}

/// What a term built from t does at x (energy, forces, velocity forces, to 17 digits), or its
/// error: two tables give the same outcome when from() reads them to the same Params.
template <int Dim>
std::string outcome(const std::string& style, const Membrane<Dim>& rest, const ParamTable& t,
                    const std::vector<Vec<Dim>>& x) {
  try {
    const auto term = make_term<Dim>(style, rest, t);
    std::vector<Vec<Dim>> f(x.size(), Vec<Dim>{}), fv(x.size(), Vec<Dim>{});
    term->add_forces(x, f);
    term->add_velocity_forces(x, x, fv);
    std::string s = fmt::format("{:.17g}", term->energy(x));
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int k = 0; k < Dim; ++k) s += fmt::format(" {:.17g} {:.17g}", f[i][k], fv[i][k]);
    return s;
  } catch (const Error& e) {
    return std::string("error: ") + e.what();
  }
}

ParamTable with(ParamTable t, const std::string& key, ParamValue v) {
  t.set(key, std::move(v));
  return t;
}

ParamTable without(const ParamTable& t, const std::string& key) {
  ParamTable out;
  for (const auto& [k, v] : t.values())
    if (k != key) out.set(k, v);
  return out;
}

template <int Dim>
void check_from_follows_schema() {
  const auto schema = force_schema();
  const auto rest = closed_rest<Dim>();
  const auto x = testing::perturbed<Dim>(rest.positions(), 0.03, 7);
  for (const auto& style : term_registry<Dim>().styles()) {
    const config::Section* sec = schema.find_style(style);
    ASSERT_NE(sec, nullptr) << style << " is registered but not in force_schema()";
    const auto& examples = term_examples<Dim>().at(style);
    ASSERT_FALSE(examples.empty()) << style;
    for (std::size_t e = 0; e < examples.size(); ++e) {
      const ParamTable& ex = examples[e];
      SCOPED_TRACE(fmt::format("{}D {} example {}", Dim, style, e));
      ASSERT_EQ(outcome<Dim>(style, rest, ex, x).rfind("error", 0), std::string::npos)
          << outcome<Dim>(style, rest, ex, x);
      for (const auto& k : sec->keys()) {
        const std::string key = k.name();
        // an absent key is its schema default
        if (k.default_node()) {
          EXPECT_EQ(outcome<Dim>(style, rest, without(ex, key), x),
                    outcome<Dim>(style, rest, with(ex, key, to_param_value(*k.default_node())), x))
              << "key '" << key << "': from() does not default it to the schema's "
              << k.default_node()->to_toml_value();
        }
        // a number outside the schema range is refused, naming the key
        if (k.type() == config::Type::Float || k.type() == config::Type::Int)
          for (double v : {-2.0, -1.0, -0.5, 0.0, 0.1, 0.25, 0.45, 0.5, 1.0, 2.0}) {
            const std::string got = outcome<Dim>(style, rest, with(ex, key, v), x);
            const bool refused =
                got.find(fmt::format("key '{}' = {}:", key, v)) != std::string::npos;
            if (!k.in_range(v)) {
              EXPECT_TRUE(refused) << "key '" << key << "' = " << v << " is outside "
                                   << k.range_text() << " but from() gives: " << got;
            } else if (v > 0.0) { // only positive_unless refuses a value in range, only <= 0
              EXPECT_FALSE(refused) << "key '" << key << "' = " << v << " is inside "
                                    << k.range_text() << " but from() refuses it: " << got;
            }
          }
        // a string outside the schema's choices is refused, naming the key
        if (!k.allowed().empty()) {
          const std::string got =
              outcome<Dim>(style, rest, with(ex, key, std::string("no-such-choice")), x);
          EXPECT_NE(got.find(fmt::format("key '{}' = 'no-such-choice'", key)), std::string::npos)
              << got;
        }
      }
      // a key the schema does not declare is refused
      EXPECT_NE(outcome<Dim>(style, rest, with(ex, "no_such_key", 1.0), x)
                    .find("unknown key 'no_such_key'"),
                std::string::npos);
    }
  }
}

TEST(ParamSpec, FromFollowsTheSchema2D) {
  check_from_follows_schema<2>();
}
TEST(ParamSpec, FromFollowsTheSchema3D) {
  check_from_follows_schema<3>();
}

TEST(ParamSpec, EverySchemaStyleIsRegistered) {
  std::set<std::string> registered;
  for (const auto& s : term_registry<2>().styles()) registered.insert(s);
  for (const auto& s : term_registry<3>().styles()) registered.insert(s);
  const auto names = force_schema().style_names();
  EXPECT_EQ(registered, std::set<std::string>(names.begin(), names.end()));
}

} // namespace
} // namespace velum::structure
