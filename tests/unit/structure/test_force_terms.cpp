// The generic force-term test: every registered term, both dimensions, random perturbed
// meshes. Central-difference gradient of energy() against add_forces() (relative error < 1e-6,
// truncation error falling as h^2), zero net force and torque for internal terms, zero force
// at the rest shape. It iterates the registry, so a new term is covered automatically.
#include "meshes.hpp"
#include "velum/core/error.hpp"
#include "velum/structure/terms.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace velum::structure {
namespace {

using testing::perturbed;

template <int Dim>
struct Case {
  std::shared_ptr<const mesh::Topology<Dim>> topo;
  std::vector<Vec<Dim>> rest;
  std::string name;
};

std::vector<Case<2>> cases(std::integral_constant<int, 2>) {
  auto l = testing::line(9, 2.0);
  auto r = testing::ring(11, 1.0);
  // A gently curved open chain and a ring, both with random rest shapes.
  auto lx = l.x;
  for (auto& p : lx) p[1] = 0.3 * std::sin(p[0]);
  return {{l.topo, perturbed<2>(lx, 0.05, 1), "open curve"},
          {r.topo, perturbed<2>(r.x, 0.05, 2), "closed ring"}};
}
std::vector<Case<3>> cases(std::integral_constant<int, 3>) {
  auto s = testing::sheet(4, 3, 2.0, 1.5);
  auto ico = testing::icosphere(1, 1.0);
  return {{s.topo, perturbed<3>(s.x, 0.06, 3), "open sheet"},
          {ico.topo, perturbed<3>(ico.x, 0.04, 4), "closed icosphere"}};
}

template <int Dim>
double max_norm(const std::vector<Vec<Dim>>& f) {
  double m = 0.0;
  for (const auto& v : f) m = std::max(m, norm(v));
  return m;
}

template <int Dim>
std::vector<Vec<Dim>> forces(const ForceTerm<Dim>& t, const std::vector<Vec<Dim>>& x) {
  std::vector<Vec<Dim>> f(x.size(), Vec<Dim>{});
  t.add_forces(x, f);
  return f;
}

/// || grad_fd(E) + f || / || f || with central differences of step h.
template <int Dim>
double gradient_error(const ForceTerm<Dim>& t, std::vector<Vec<Dim>> x,
                      const std::vector<Vec<Dim>>& f, double h) {
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int k = 0; k < Dim; ++k) {
      const double x0 = x[i][k];
      x[i][k] = x0 + h;
      const double ep = t.energy(x);
      x[i][k] = x0 - h;
      const double em = t.energy(x);
      x[i][k] = x0;
      const double g = (ep - em) / (2.0 * h);
      num += (g + f[i][k]) * (g + f[i][k]);
      den += f[i][k] * f[i][k];
    }
  return std::sqrt(num / den);
}

template <int Dim>
void check_all_terms() {
  const auto& reg = term_registry<Dim>();
  const auto& examples = term_examples<Dim>();
  const auto all = reg.styles();
  ASSERT_GE(all.size(), Dim == 2 ? 8u : 12u);
  for (const auto& style : all) {
    auto ex = examples.find(style);
    ASSERT_NE(ex, examples.end()) << style << " is registered without example parameters";
    ASSERT_FALSE(ex->second.empty()) << style;
    int evaluated = 0;
    for (const auto& c : cases(std::integral_constant<int, Dim>{})) {
      for (std::size_t e = 0; e < ex->second.size(); ++e) {
        const auto& params = ex->second[e];
        SCOPED_TRACE(fmt::format("{}D {} example {} on {}", Dim, style, e, c.name));
        Membrane<Dim> rest(c.topo, c.rest);
        rest.set_masses({MassDistribution::lumped, 2.0});
        std::unique_ptr<ForceTerm<Dim>> term;
        try {
          term = make_term<Dim>(style, rest, params);
        } catch (const Error& err) {
          // The only accepted refusal: a closed-only term on an open membrane.
          ASSERT_FALSE(c.topo->closed()) << err.what();
          EXPECT_NE(std::string(err.what()).find("needs a closed membrane"), std::string::npos)
              << err.what();
          continue;
        }
        ++evaluated;
        EXPECT_EQ(term->style(), style);
        EXPECT_GT(term->n_elements(), 0u);
        const auto x = perturbed<Dim>(c.rest, 0.05, 17 + static_cast<unsigned>(e));
        const auto f = forces(*term, x);
        const double fmax = max_norm(f);
        // The forces the internal-term check (3) sums: F(x), or a dissipative term's F(x, v).
        std::vector<Vec<Dim>> checked = f;

        if (term->is_conservative()) {
          ASSERT_GT(fmax, 0.0);
          // (1) gradient check, relative error < 1e-6
          const double err = gradient_error(*term, x, f, 1e-6);
          EXPECT_LT(err, 1e-6);
          // (2) truncation error ~ h^2 (linear energies are exact: error at round-off)
          const double e1 = gradient_error(*term, x, f, 2e-2);
          const double e2 = gradient_error(*term, x, f, 1e-2);
          if (e1 > 1e-8) {
            EXPECT_NEAR(e1 / e2, 4.0, 0.6) << "e(2e-2) = " << e1 << ", e(1e-2) = " << e2;
          } else {
            EXPECT_LT(e2, 1e-8);
          }
        } else {
          // dissipative: no position forces, no force at rest, negative power
          EXPECT_EQ(fmax, 0.0);
          EXPECT_EQ(term->energy(x), 0.0);
          std::vector<Vec<Dim>> fv(x.size(), Vec<Dim>{});
          const auto zero = std::vector<Vec<Dim>>(x.size(), Vec<Dim>{});
          term->add_velocity_forces(x, zero, fv);
          EXPECT_EQ(max_norm(fv), 0.0);
          const auto v = perturbed<Dim>(zero, 1.0, 5);
          term->add_velocity_forces(x, v, fv);
          double power = 0.0;
          for (std::size_t i = 0; i < v.size(); ++i) power += dot(fv[i], v[i]);
          EXPECT_LT(power, 0.0);
          checked = fv;
        }
        // (3) internal terms: zero net force and torque
        if (term->is_internal()) {
          Vec<Dim> net{};
          Vec<3> torque{};
          double scale = 0.0, tscale = 0.0;
          for (std::size_t i = 0; i < x.size(); ++i) {
            net += checked[i];
            scale += norm(checked[i]);
            tscale += norm(checked[i]) * norm(x[i]);
            if constexpr (Dim == 2) {
              torque[2] += cross(x[i], checked[i]);
            } else {
              torque += cross(x[i], checked[i]);
            }
          }
          ASSERT_GT(scale, 0.0);
          EXPECT_LT(norm(net), 1e-12 * scale);
          EXPECT_LT(norm(torque), 1e-12 * tscale);
        }
        // (4) zero force at the rest shape
        if (term->zero_at_rest()) {
          const auto f0 = forces(*term, c.rest);
          EXPECT_LT(max_norm(f0), 1e-10 * std::max(fmax, 1.0));
          if (term->is_conservative()) {
            EXPECT_NEAR(term->energy(c.rest), 0.0, 1e-12);
          }
        }
      }
    }
    EXPECT_GT(evaluated, 0) << style << " was never evaluated";
  }
}

TEST(ForceTerms, EveryRegisteredTerm2D) {
  check_all_terms<2>();
}
TEST(ForceTerms, EveryRegisteredTerm3D) {
  check_all_terms<3>();
}

TEST(ForceTerms, RegistryListsAllStyles) {
  auto s2 = term_registry<2>().styles();
  auto s3 = term_registry<3>().styles();
  for (const char* s : {"spring/linear", "area/global", "volume/global", "load/gravity",
                        "load/point", "load/pressure", "damping/viscous", "damping/membrane"}) {
    EXPECT_TRUE(term_registry<2>().contains(s)) << s;
    EXPECT_TRUE(term_registry<3>().contains(s)) << s;
  }
  EXPECT_TRUE(term_registry<2>().contains("bend/angle"));
  EXPECT_TRUE(term_registry<3>().contains("bend/dihedral"));
  EXPECT_TRUE(term_registry<3>().contains("area/local"));
  EXPECT_TRUE(term_registry<3>().contains("hyperelastic/neo-hookean"));
  EXPECT_TRUE(term_registry<3>().contains("hyperelastic/skalak"));
  EXPECT_TRUE(term_registry<3>().contains("spring/wlc-pow"));
  EXPECT_FALSE(term_registry<2>().contains("spring/wlc-pow"));
  EXPECT_FALSE(term_registry<2>().contains("hyperelastic/neo-hookean"));
  EXPECT_FALSE(term_registry<2>().contains("bend/dihedral"));
}

TEST(ForceTerms, UnknownStyleSuggestsAName) {
  auto m = testing::line(4, 1.0);
  Membrane<2> rest(m.topo, m.x);
  try {
    make_term<2>("spring/linaer", rest, {{"k", 1.0}});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("did you mean 'spring/linear'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bend/angle"), std::string::npos) << msg;
  }
}

} // namespace
} // namespace velum::structure
