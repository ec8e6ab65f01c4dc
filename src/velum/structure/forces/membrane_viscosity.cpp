#include "velum/structure/forces/membrane_viscosity.hpp"

#include <cmath>

namespace velum::structure {

const ParamSpec<MembraneViscosityParams>& MembraneViscosityParams::spec() {
  using P = MembraneViscosityParams;
  static const ParamSpec<P> s(
      "damping/membrane",
      "The membrane's viscosity: a dissipative central force on every edge, −γ_C (Δv·ê) ê with "
      "γ_C = 4 η_m/√3 (Fedosov et al. 2010; (S.41), (S.42))",
      [](ParamSpec<P>& d) {
        d.number("eta_m", &P::eta_m)
            .required()
            .greater_than(0)
            .unit("N s/m")
            .doc("2D membrane shear viscosity (a red cell: 0.2–1 µN s/m)")
            .expect("a membrane viscosity > 0 [N s/m]");
      });
  return s;
}
MembraneViscosityParams MembraneViscosityParams::from(const ParamTable& t) {
  return spec().read(t);
}

template <int Dim>
MembraneViscosity<Dim>::MembraneViscosity(const Membrane<Dim>& rest, const Params& p)
    : gamma_c_(4.0 * p.eta_m / std::sqrt(3.0)) { // (S.42)
  const auto& edges = rest.topology().edges();
  e_.reserve(edges.size());
  for (const auto& e : edges) e_.push_back({e.a, e.b});
  part_.emplace(e_, rest.n_nodes(), [](const E& s) { return std::array<int, 2>{s.a, s.b}; });
}

template <int Dim>
std::vector<ParamTable> MembraneViscosity<Dim>::examples() {
  return {{{"eta_m", 0.3}}};
}

template <int Dim>
void MembraneViscosity<Dim>::add_velocity_forces(std::span<const VecD> x, std::span<const VecD> v,
                                                 std::span<VecD> f) const {
  // (S.41): the edge's rate of extension, (v_a − v_b)·(x_a − x_b)/|x_a − x_b|², times the edge.
  part_->for_each([&](std::size_t i) {
    const E& s = e_[i];
    const VecD d = x[s.a] - x[s.b];
    const double l2 = norm2(d);
    if (l2 == 0.0) return;
    const VecD fa = d * (-gamma_c_ * dot(v[s.a] - v[s.b], d) / l2);
    f[s.a] += fa;
    f[s.b] -= fa;
  });
}

template <int Dim>
double MembraneViscosity<Dim>::max_damping_rate(std::span<const double> m) const {
  // (S.43) Row i of Γ holds γ_C ê êᵀ on the diagonal and −γ_C ê êᵀ off it for each of its
  // edges, each of norm γ_C: its Gershgorin radius and centre add up to 2 γ_C deg_i.
  std::vector<int> degree(m.size(), 0);
  for (const E& s : e_) {
    ++degree[static_cast<std::size_t>(s.a)];
    ++degree[static_cast<std::size_t>(s.b)];
  }
  double rate = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i)
    if (m[i] > 0.0) rate = std::max(rate, 2.0 * gamma_c_ * degree[i] / m[i]);
  return rate;
}

template class MembraneViscosity<2>;
template class MembraneViscosity<3>;

} // namespace velum::structure
