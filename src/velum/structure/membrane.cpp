#include "velum/structure/membrane.hpp"

#include "velum/core/error.hpp"

#include <set>

namespace velum::structure {

template <int Dim>
Membrane<Dim>::Membrane(std::shared_ptr<const Topo> topology, std::vector<VecD> positions)
    : topology_(std::move(topology)), x_(std::move(positions)) {
  VELUM_CHECK(topology_ != nullptr, "a membrane needs a topology");
  VELUM_CHECK(static_cast<int>(x_.size()) == topology_->n_nodes(),
              "the membrane has {} positions but its mesh has {} nodes", x_.size(),
              topology_->n_nodes());
  v_.assign(x_.size(), VecD{});
  m_.assign(x_.size(), 1.0);
  pinned_.assign(x_.size(), 0);
}

template <int Dim>
std::vector<double> cell_measures(const mesh::Topology<Dim>& topology,
                                  const std::vector<Vec<Dim>>& x) {
  std::vector<double> out;
  out.reserve(topology.cells().size());
  for (const auto& c : topology.cells()) {
    const auto& p0 = x[static_cast<std::size_t>(c[0])];
    const auto& p1 = x[static_cast<std::size_t>(c[1])];
    if constexpr (Dim == 2) {
      out.push_back(norm(p1 - p0));
    } else {
      const auto& p2 = x[static_cast<std::size_t>(c[2])];
      out.push_back(0.5 * norm(cross(p1 - p0, p2 - p0)));
    }
  }
  return out;
}

template <int Dim>
double Membrane<Dim>::measure() const {
  double s = 0.0;
  for (double a : cell_measures(*topology_, x_)) s += a;
  return s;
}

template <int Dim>
void Membrane<Dim>::set_masses(const MassParams& p) {
  double total = p.total;
  if (total <= 0.0) {
    VELUM_CHECK(p.total == 0.0, "mass: key 'total' = {}: expected a total mass > 0 [kg]", p.total);
    VELUM_CHECK(p.density > 0.0,
                "mass: key 'density' = {}: expected > 0 [kg/m^3] (or give 'total' > 0)", p.density);
    VELUM_CHECK(p.thickness > 0.0, "mass: key 'thickness' = {}: expected > 0 [m]", p.thickness);
    VELUM_CHECK(Dim == 3 || p.width > 0.0, "mass: key 'width' = {}: expected > 0 [m]", p.width);
    total = p.density * p.thickness * (Dim == 2 ? p.width : 1.0) * measure();
  }
  const auto n = x_.size();
  if (p.distribution == MassDistribution::equal) {
    m_.assign(n, total / static_cast<double>(n));
    return;
  }
  const auto cm = cell_measures(*topology_, x_);
  double sum = 0.0;
  for (double a : cm) sum += a;
  VELUM_CHECK(sum > 0.0, "mass: the mesh has zero {}", Dim == 2 ? "length" : "area");
  m_.assign(n, 0.0);
  const auto& cells = topology_->cells();
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (int v : cells[c]) m_[static_cast<std::size_t>(v)] += total * cm[c] / (Dim * sum);
}

template <int Dim>
void Membrane<Dim>::pin(int node) {
  VELUM_CHECK(node >= 0 && node < n_nodes(), "cannot pin node {}: the membrane has {} nodes", node,
              n_nodes());
  pinned_[static_cast<std::size_t>(node)] = 1;
}

template <int Dim>
void Membrane<Dim>::pin_patch(const std::string& patch) {
  for (int v : topology_->patch(patch)) pin(v);
}

template <int Dim>
void Membrane<Dim>::pin_two_rows(const std::string& patch) {
  const auto& nodes = topology_->patch(patch);
  if constexpr (Dim == 3)
    VELUM_CHECK(
        nodes.size() >= 2,
        "cannot pin two rows at patch '{}': it has {} node, a clamped side needs at least 2 "
        "(use pin for a single node)",
        patch, nodes.size());
  std::set<int> in(nodes.begin(), nodes.end());
  for (int v : nodes) pin(v);
  for (const auto& e : topology_->edges()) {
    if (in.count(e.a)) pin(e.b);
    if (in.count(e.b)) pin(e.a);
  }
}

template <int Dim>
void Membrane<Dim>::unpin_all() {
  pinned_.assign(pinned_.size(), 0);
}

template <int Dim>
int Membrane<Dim>::n_pinned() const {
  int n = 0;
  for (auto p : pinned_) n += p ? 1 : 0;
  return n;
}

template <int Dim>
double Membrane<Dim>::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < x_.size(); ++i) e += 0.5 * m_[i] * norm2(v_[i]);
  return e;
}

template class Membrane<2>;
template class Membrane<3>;
template std::vector<double> cell_measures<2>(const mesh::Topology<2>&, const std::vector<Vec<2>>&);
template std::vector<double> cell_measures<3>(const mesh::Topology<3>&, const std::vector<Vec<3>>&);

} // namespace velum::structure
