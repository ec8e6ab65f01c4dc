#include "velum/structure/forces/loads.hpp"

#include "velum/core/error.hpp"
#include "velum/structure/parallel.hpp"
#include "velum/structure/param_spec.hpp"

#include <algorithm>

namespace velum::structure {

namespace {
template <int Dim>
Vec<Dim> to_vec(const std::vector<double>& v, const char* style, const char* key) {
  VELUM_CHECK(static_cast<int>(v.size()) == Dim,
              "{}: key '{}' has {} components, expected {} (the membrane is {}D)", style, key,
              v.size(), Dim, Dim);
  Vec<Dim> out;
  for (int i = 0; i < Dim; ++i) out[i] = v[i];
  return out;
}
} // namespace

// ---------------------------------------------------------------- load/gravity

const ParamSpec<GravityParams>& GravityParams::spec() {
  using P = GravityParams;
  static const ParamSpec<P> s("load/gravity", "Gravity on every node (force m_i g)",
                              [](ParamSpec<P>& d) {
                                d.list("g", &P::g)
                                    .length(2, 3)
                                    .unit("m/s^2")
                                    .doc("gravitational acceleration, one component per dimension")
                                    .expect("the gravitational acceleration [m/s^2]");
                              });
  return s;
}
GravityParams GravityParams::from(const ParamTable& t) {
  return spec().read(t);
}
template <int Dim>
Gravity<Dim>::Gravity(const Membrane<Dim>& rest, const Params& p)
    : g_(to_vec<Dim>(p.g, name, "g")), m_(rest.masses()) {}
template <int Dim>
std::vector<ParamTable> Gravity<Dim>::examples() {
  return {{{"g", std::vector<double>(Dim, -1.5)}}};
}
template <int Dim>
double Gravity<Dim>::energy(std::span<const VecD> x) const {
  double e = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) e -= m_[i] * dot(g_, x[i]);
  return e;
}
template <int Dim>
void Gravity<Dim>::add_forces(std::span<const VecD>, std::span<VecD> f) const {
  for_items(f.size(), [&](std::size_t i) { f[i] += g_ * m_[i]; });
}

// ---------------------------------------------------------------- load/point

const ParamSpec<PointLoadParams>& PointLoadParams::spec() {
  using P = PointLoadParams;
  static const ParamSpec<P> s(
      "load/point", "A constant point load on a node or spread over a patch", [](ParamSpec<P>& d) {
        d.list("force", &P::force)
            .length(2, 3)
            .unit("N")
            .doc("force (total over a patch)")
            .expect("the force vector [N]");
        d.integer("node", &P::node)
            .at_least(-1)
            .doc("node index, or -1 to use patch")
            .expect("a node index >= 0, or -1 to use 'patch'");
        d.text("patch", &P::patch).doc("patch name (when node = -1)");
      });
  return s;
}
PointLoadParams PointLoadParams::from(const ParamTable& t) {
  PointLoadParams p = spec().read(t);
  VELUM_CHECK((p.node >= 0) != !p.patch.empty(),
              "{}give exactly one of 'node' (a node index >= 0) or 'patch' (a patch name)",
              where(t, spec().style()));
  return p;
}
template <int Dim>
PointLoad<Dim>::PointLoad(const Membrane<Dim>& rest, const Params& p) {
  if (p.node >= 0) {
    VELUM_CHECK(p.node < rest.n_nodes(),
                "load/point: key 'node' = {}: the membrane has {} nodes (0..{})", p.node,
                rest.n_nodes(), rest.n_nodes() - 1);
    nodes_ = {p.node};
  } else {
    nodes_ = rest.topology().patch(p.patch);
  }
  set_force(to_vec<Dim>(p.force, name, "force"));
}
template <int Dim>
void PointLoad<Dim>::set_force(const VecD& total) {
  per_node_ = total / static_cast<double>(nodes_.size());
}
template <int Dim>
std::vector<ParamTable> PointLoad<Dim>::examples() {
  return {{{"force", std::vector<double>(Dim, 0.9)}, {"node", 1.0}}};
}
template <int Dim>
double PointLoad<Dim>::energy(std::span<const VecD> x) const {
  double e = 0.0;
  for (int n : nodes_) e -= dot(per_node_, x[n]);
  return e;
}
template <int Dim>
void PointLoad<Dim>::add_forces(std::span<const VecD>, std::span<VecD> f) const {
  for (int n : nodes_) f[n] += per_node_;
}

// ---------------------------------------------------------------- damping/viscous

const ParamSpec<ViscousDampingParams>& ViscousDampingParams::spec() {
  using P = ViscousDampingParams;
  static const ParamSpec<P> s("damping/viscous", "Viscous damping −γ v on every node (thesis 2.32)",
                              [](ParamSpec<P>& d) {
                                d.number("gamma", &P::gamma)
                                    .required()
                                    .greater_than(0)
                                    .unit("N s/m")
                                    .doc("damping factor per node")
                                    .expect("a damping factor > 0 [N s/m]");
                              });
  return s;
}
ViscousDampingParams ViscousDampingParams::from(const ParamTable& t) {
  return spec().read(t);
}
template <int Dim>
ViscousDamping<Dim>::ViscousDamping(const Membrane<Dim>& rest, const Params& p)
    : gamma_(p.gamma), n_(static_cast<std::size_t>(rest.n_nodes())) {}
template <int Dim>
std::vector<ParamTable> ViscousDamping<Dim>::examples() {
  return {{{"gamma", 0.4}}};
}
template <int Dim>
void ViscousDamping<Dim>::add_velocity_forces(std::span<const VecD>, std::span<const VecD> v,
                                              std::span<VecD> f) const {
  for_items(v.size(), [&](std::size_t i) { f[i] -= v[i] * gamma_; });
}

template <int Dim>
double ViscousDamping<Dim>::max_damping_rate(std::span<const double> m) const {
  double rate = 0.0;
  for (double mi : m)
    if (mi > 0.0) rate = std::max(rate, gamma_ / mi);
  return rate;
}

template class Gravity<2>;
template class Gravity<3>;
template class PointLoad<2>;
template class PointLoad<3>;
template class ViscousDamping<2>;
template class ViscousDamping<3>;

} // namespace velum::structure
