#include "velum/structure/model.hpp"

#include "velum/core/error.hpp"
#include "velum/structure/parallel.hpp"
#include "velum/structure/terms.hpp"

#include <algorithm>
#include <cmath>

namespace velum::structure {

template <int Dim>
Model<Dim>::Model(Membrane<Dim> membrane)
    : membrane_(std::move(membrane)),
      external_(static_cast<std::size_t>(membrane_.n_nodes()), VecD{}) {}

template <int Dim>
ForceTerm<Dim>& Model<Dim>::add(const std::string& style, const ParamTable& params) {
  return add(make_term<Dim>(style, membrane_, params));
}

template <int Dim>
ForceTerm<Dim>& Model<Dim>::add(std::unique_ptr<ForceTerm<Dim>> term) {
  VELUM_CHECK(term != nullptr, "Model::add: null term");
  std::vector<std::unique_ptr<ForceTerm<Dim>>> ghosts;
  for (const auto& c : clamps_)
    if (auto g = term->clamp_term(c)) ghosts.push_back(std::move(g));
  terms_.push_back(std::move(term));
  ForceTerm<Dim>& added = *terms_.back();
  for (auto& g : ghosts) terms_.push_back(std::move(g));
  return added;
}

template <int Dim>
void Model<Dim>::clamp_patch(const std::string& patch) {
  const auto& nodes = membrane_.topology().patch(patch);
  auto geometry = clamp_geometry(membrane_, nodes, patch);
  // A site (2D: the end node; 3D: the boundary edge) held twice would double its ghost hinge;
  // patches can alias one another (leading_edge and start on a line).
  for (const auto& g : geometry) {
    const auto site = std::make_pair(std::min(g.nodes[0], g.nodes[Dim == 2 ? 0 : 1]),
                                     std::max(g.nodes[0], g.nodes[Dim == 2 ? 0 : 1]));
    const auto [it, fresh] = clamped_.emplace(site, patch);
    VELUM_CHECK(fresh, "cannot clamp patch '{}': {} {} is already clamped by patch '{}'", patch,
                Dim == 2 ? "node" : "the boundary edge at node", g.nodes[0], it->second);
  }
  const std::size_t n = terms_.size(); // not the ghost terms appended below
  for (std::size_t i = 0; i < n; ++i)
    if (auto g = terms_[i]->clamp_term(geometry)) terms_.push_back(std::move(g));
  membrane_.pin_patch(patch);
  clamps_.push_back(std::move(geometry));
}

template <int Dim>
void Model<Dim>::set_load_factor(double lambda) {
  VELUM_CHECK(std::isfinite(lambda), "Model::set_load_factor: {} is not a number", lambda);
  load_factor_ = lambda;
}

template <int Dim>
bool Model<Dim>::is_load(const ForceTerm<Dim>& t) {
  return t.style().starts_with("load/");
}

template <int Dim>
void Model<Dim>::compute_forces(std::span<const VecD> x, std::span<const VecD> v,
                                std::span<VecD> f) const {
  for_items(f.size(), [&](std::size_t i) { f[i] = external_[i]; });
  for (const auto& t : terms_) {
    if (load_factor_ != 1.0 && is_load(*t)) {
      load_scratch_.assign(f.size(), VecD{});
      t->add_forces(x, load_scratch_);
      const double lambda = load_factor_;
      for_items(f.size(), [&](std::size_t i) { f[i] += lambda * load_scratch_[i]; });
      continue;
    }
    t->add_forces(x, f);
    if (!t->is_conservative()) t->add_velocity_forces(x, v, f);
  }
  const auto& pinned = membrane_.pinned();
  for_items(f.size(), [&](std::size_t i) {
    if (pinned[i]) f[i] = VecD{};
  });
}

template <int Dim>
double Model<Dim>::potential_energy(std::span<const VecD> x) const {
  double e = 0.0;
  for (const auto& t : terms_)
    if (t->is_conservative())
      e += load_factor_ != 1.0 && is_load(*t) ? load_factor_ * t->energy(x) : t->energy(x);
  return e;
}

template <int Dim>
double Model<Dim>::total_energy() const {
  return membrane_.kinetic_energy() + potential_energy(membrane_.positions());
}

template class Model<2>;
template class Model<3>;

} // namespace velum::structure
