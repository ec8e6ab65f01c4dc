#include "velum/structure/forces/springs.hpp"

#include "velum/core/error.hpp"
#include "velum/structure/laws.hpp"
#include "velum/structure/param_spec.hpp"

namespace velum::structure {

const ParamSpec<SpringLinearParams>& SpringLinearParams::spec() {
  using P = SpringLinearParams;
  static const ParamSpec<P> s(
      "spring/linear", "Linear springs on every edge (S: thesis 3.3, 3.4, 2.34, 2.35)",
      [](ParamSpec<P>& d) {
        d.number("k", &P::k)
            .at_least(0)
            .unit("N/m")
            .doc("spring constant of every edge; 0 derives it from E and h")
            .expect("a spring constant > 0 [N/m]");
        d.number("E", &P::E)
            .at_least(0)
            .unit("Pa")
            .doc("Young's modulus (when k = 0)")
            .expect("a Young's modulus > 0 [Pa] (or give 'k')")
            .positive_unless({"k"});
        d.number("h", &P::h)
            .at_least(0)
            .unit("m")
            .doc("thickness (when k = 0)")
            .expect("a thickness > 0 [m]")
            .positive_unless({"k"});
        d.number("b", &P::b)
            .greater_than(0)
            .unit("m")
            .doc("span width (2D)")
            .expect("a span width > 0 [m]");
        d.number("nu", &P::nu)
            .at_least(0)
            .less_than(0.5)
            .doc("Van Gelder's Poisson ratio (3D): 0 selects eq. 2.35, else eq. 2.34; on an "
                 "equilateral lattice the network's Poisson ratio stays 1/3 and this only "
                 "rescales Young's modulus (docs/method/structure.md (S.3))")
            .expect("a Poisson ratio in [0, 0.5)");
      });
  return s;
}

SpringLinearParams SpringLinearParams::from(const ParamTable& t) {
  return spec().read(t);
}

template <int Dim>
SpringLinear<Dim>::SpringLinear(const Membrane<Dim>& rest, const Params& p) {
  const auto& topo = rest.topology();
  const auto& x = rest.positions();
  const auto& edges = topo.edges();
  e_.reserve(edges.size());
  k_.reserve(edges.size());
  L0_.reserve(edges.size());
  std::vector<double> area;
  if constexpr (Dim == 3) area = cell_measures(topo, x);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const auto& e = edges[i];
    const double L0 = norm(x[static_cast<std::size_t>(e.a)] - x[static_cast<std::size_t>(e.b)]);
    VELUM_CHECK(L0 > 0.0, "spring/linear: edge {} ({}-{}) has zero rest length", i, e.a, e.b);
    L0_.push_back(L0);
    double k = p.k;
    if (k == 0.0) {
      if constexpr (Dim == 2) {
        k = p.E * p.h * p.b / L0; // method (S.2), thesis 3.4
      } else {
        k = 0.0;
        for (int f : {e.f0, e.f1}) {
          if (f < 0) continue;
          const double A = area[static_cast<std::size_t>(f)];
          if (p.nu == 0.0) {
            k += p.E * p.h * A / (L0 * L0); // method (S.3a), thesis 2.35
          } else {
            // method (S.3b), thesis 2.34: the other two edges of the triangle.
            const auto& c = topo.cells()[static_cast<std::size_t>(f)];
            int o = -1;
            for (int v : c)
              if (v != e.a && v != e.b) o = v;
            const double La2 =
                norm2(x[static_cast<std::size_t>(o)] - x[static_cast<std::size_t>(e.a)]);
            const double Lb2 =
                norm2(x[static_cast<std::size_t>(o)] - x[static_cast<std::size_t>(e.b)]);
            k += p.E * p.h / (1.0 + p.nu) * A / (L0 * L0) +
                 p.E * p.h * p.nu / (1.0 - p.nu * p.nu) * (La2 + Lb2 - L0 * L0) / (8.0 * A);
          }
        }
        VELUM_CHECK(k > 0.0,
                    "spring/linear: Van Gelder's stiffness (thesis eq. 2.34, nu = {}) is {} <= 0 "
                    "on edge {} ({}-{}): the mesh has obtuse triangles there; use nu = 0 "
                    "(eq. 2.35) or a better mesh",
                    p.nu, k, i, e.a, e.b);
      }
    }
    k_.push_back(k);
    e_.push_back({e.a, e.b, k, L0});
  }
  part_.emplace(e_, topo.n_nodes(), [](const E& s) { return std::array<int, 2>{s.a, s.b}; });
}

template <int Dim>
std::vector<ParamTable> SpringLinear<Dim>::examples() {
  std::vector<ParamTable> ex{{{"E", 3.0}, {"h", 0.2}}, {{"k", 2.5}}};
  if (Dim == 3) ex.push_back({{"E", 3.0}, {"h", 0.2}, {"nu", 0.3}});
  return ex;
}

template <int Dim>
double SpringLinear<Dim>::energy(std::span<const VecD> x) const {
  double e = 0.0;
  VecD fa;
  for (const auto& s : e_) e += law::spring<Dim>(s.k, s.L0, x[s.a], x[s.b], fa);
  return e;
}

template <int Dim>
void SpringLinear<Dim>::add_forces(std::span<const VecD> x, std::span<VecD> f) const {
  part_->for_each([&](std::size_t i) {
    const E& s = e_[i];
    VecD fa;
    law::spring<Dim>(s.k, s.L0, x[s.a], x[s.b], fa);
    f[s.a] += fa;
    f[s.b] -= fa;
  });
}

template class SpringLinear<2>;
template class SpringLinear<3>;

} // namespace velum::structure
