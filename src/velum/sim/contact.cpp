#include "velum/sim/contact.hpp"

#include "velum/core/error.hpp"
#include "velum/mesh/closest_point.hpp"

#include <algorithm>
#include <cmath>

namespace velum::sim {

namespace {

template <int Dim>
std::array<Vec<Dim>, Dim> cell_points(std::span<const Vec<Dim>> x,
                                      const std::array<int, Dim>& cell) {
  std::array<Vec<Dim>, Dim> v;
  for (int a = 0; a < Dim; ++a)
    v[static_cast<std::size_t>(a)] = x[static_cast<std::size_t>(cell[a])];
  return v;
}

// The box of a cell's vertices grown by r on every side.
template <int Dim>
std::pair<Vec<Dim>, Vec<Dim>> grown_box(const std::array<Vec<Dim>, Dim>& v, double r) {
  Vec<Dim> lo = v[0], hi = v[0];
  for (const auto& p : v)
    for (int d = 0; d < Dim; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  for (int d = 0; d < Dim; ++d) {
    lo[d] -= r;
    hi[d] += r;
  }
  return {lo, hi};
}

// Node p against the cell v: r = |p − q|, q = Σ w_a v_a its closest point.
template <int Dim>
double cell_distance(const Vec<Dim>& p, const std::array<Vec<Dim>, Dim>& v,
                     std::array<double, Dim>& w, Vec<Dim>& q) {
  w = mesh::closest_on_cell<Dim>(p, v);
  q = Vec<Dim>{};
  for (int a = 0; a < Dim; ++a)
    q += v[static_cast<std::size_t>(a)] * w[static_cast<std::size_t>(a)];
  return norm(p - q);
}

} // namespace

template <int Dim>
Contact<Dim>::Contact(double distance, double stiffness) : d0_(distance), k_(stiffness) {
  VELUM_CHECK(distance > 0.0 && std::isfinite(distance),
              "contact: distance = {} m: expected a positive range", distance);
  VELUM_CHECK(stiffness > 0.0 && std::isfinite(stiffness),
              "contact: stiffness = {} N/m: expected a positive stiffness", stiffness);
}

template <int Dim>
void Contact<Dim>::add_self(int body, std::shared_ptr<const mesh::Topology<Dim>> topology,
                            std::span<const Vec<Dim>> rest, double exclusion) {
  VELUM_CHECK(exclusion > 0.0 && std::isfinite(exclusion),
              "contact: self-contact exclusion = {} m: expected a positive distance", exclusion);
  VELUM_CHECK(static_cast<int>(rest.size()) == topology->n_nodes(),
              "contact: {} rest points for a membrane of {} nodes", rest.size(),
              topology->n_nodes());
  // The neighbours at rest: (node, cell) pairs closer than the exclusion distance (the cells
  // holding the node among them), found with a cell list of that side.
  Self s;
  s.body = body;
  CellList<Dim> grid;
  grid.build(rest, exclusion);
  std::vector<std::pair<int, int>> pairs; // (node, cell)
  const auto& cells = topology->cells();
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const auto v = cell_points<Dim>(rest, cells[c]);
    const auto [lo, hi] = grown_box<Dim>(v, exclusion);
    grid.for_each_in_box(lo, hi, [&](int i) {
      std::array<double, Dim> w;
      Vec<Dim> q;
      if (cell_distance<Dim>(rest[static_cast<std::size_t>(i)], v, w, q) < exclusion)
        pairs.emplace_back(i, static_cast<int>(c));
    });
  }
  std::sort(pairs.begin(), pairs.end());
  s.start.assign(rest.size() + 1, 0);
  for (const auto& [i, c] : pairs) ++s.start[static_cast<std::size_t>(i) + 1];
  for (std::size_t i = 0; i < rest.size(); ++i) s.start[i + 1] += s.start[i];
  s.cells.reserve(pairs.size());
  for (const auto& [i, c] : pairs) s.cells.push_back(c);
  // The cells around each node (pair_self reaches a cell through its vertices).
  s.incident_start.assign(rest.size() + 1, 0);
  for (const auto& cell : cells)
    for (int v : cell) ++s.incident_start[static_cast<std::size_t>(v) + 1];
  for (std::size_t i = 0; i < rest.size(); ++i) s.incident_start[i + 1] += s.incident_start[i];
  s.incident.resize(static_cast<std::size_t>(s.incident_start.back()));
  auto fill = s.incident_start;
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (int v : cells[c])
      s.incident[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] =
          static_cast<int>(c);
  s.rest.assign(rest.begin(), rest.end());
  s.exclusion = exclusion;
  s.topology = std::move(topology);
  self_.push_back(std::move(s));
}

template <int Dim>
void Contact<Dim>::set_periodic(const Periodicity<Dim>& periodic) {
  for (int d = 0; d < Dim; ++d)
    VELUM_CHECK(periodic.length[d] == 0.0 || periodic.length[d] >= 3.0 * d0_,
                "contact: the period {} m along axis {} is shorter than 3 d0 = {} m",
                periodic.length[d], d, 3.0 * d0_);
  periodic_ = periodic;
}

template <int Dim>
std::size_t Contact<Dim>::excluded_pairs(int body) const {
  for (const auto& s : self_)
    if (s.body == body) return s.cells.size();
  return 0;
}

template <int Dim>
double Contact<Dim>::add_forces(std::span<const std::span<const Vec<Dim>>> positions,
                                std::span<const std::span<Vec<Dim>>> forces) {
  VELUM_CHECK(positions.size() == forces.size(), "contact: {} position sets for {} force sets",
              positions.size(), forces.size());
  energy_ = {};
  if (positions.size() > 1) energy_.between = pair_between(positions, forces);
  for (Self& s : self_)
    energy_.self += pair_self(s, positions[static_cast<std::size_t>(s.body)],
                              forces[static_cast<std::size_t>(s.body)]);
  if (!walls_.empty())
    for (std::size_t b = 0; b < positions.size(); ++b)
      energy_.walls += pair_walls(positions[b], forces[b]);
  return energy_.total();
}

template <int Dim>
double Contact<Dim>::pair_between(std::span<const std::span<const Vec<Dim>>> positions,
                                  std::span<const std::span<Vec<Dim>>> forces) {
  flat_.clear();
  body_of_.clear();
  node_of_.clear();
  for (std::size_t b = 0; b < positions.size(); ++b)
    for (std::size_t i = 0; i < positions[b].size(); ++i) {
      flat_.push_back(positions[b][i]);
      body_of_.push_back(static_cast<int>(b));
      node_of_.push_back(static_cast<int>(i));
    }
  cells_.build(flat_, d0_, periodic_);
  double energy = 0.0;
  const double d2 = d0_ * d0_;
  cells_.for_each_candidate_pair([&](int a, int b) {
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    if (body_of_[ua] == body_of_[ub]) return; // node pairs of different bodies only
    const Vec<Dim> r = periodic_.image(flat_[ua] - flat_[ub]);
    const double rr = dot(r, r);
    if (rr >= d2 || rr == 0.0) return;
    const double dist = std::sqrt(rr), gap = d0_ - dist;
    energy += 0.5 * k_ * gap * gap;
    const Vec<Dim> f = r * (k_ * gap / dist); // −∂W/∂x_a, pushes a away from b
    forces[static_cast<std::size_t>(body_of_[ua])][static_cast<std::size_t>(node_of_[ua])] += f;
    forces[static_cast<std::size_t>(body_of_[ub])][static_cast<std::size_t>(node_of_[ub])] -= f;
  });
  return energy;
}

template <int Dim>
bool Contact<Dim>::list_holds(const Self& s, std::span<const Vec<Dim>> x) const {
  // (C.7b) A node–cell distance changes by at most the largest displacement of its four points
  // relative to any common translation, twice the largest one about the mean displacement.
  if (s.searched_at.size() != x.size()) return false;
  Vec<Dim> mean{};
  for (std::size_t i = 0; i < x.size(); ++i) mean += x[i] - s.searched_at[i];
  mean /= static_cast<double>(x.size());
  double largest2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec<Dim> d = x[i] - s.searched_at[i] - mean;
    largest2 = std::max(largest2, dot(d, d));
  }
  const double skin = skin_fraction * d0_;
  return 4.0 * largest2 < skin * skin;
}

template <int Dim>
void Contact<Dim>::search_self(Self& s, std::span<const Vec<Dim>> x) {
  // A node i within r of a cell is within r + ℓ of each of its vertices (ℓ the longest edge
  // now: every point of a cell is within ℓ of each vertex). So the (node, cell) pairs within
  // d0 + skin come from the node pairs (i, j) closer than ρ = d0 + skin + ℓ, through the cells
  // around j, each cell once (from its lowest vertex). A pair of nodes closer than the
  // exclusion R at rest is skipped at once: every cell around j is then closer than R to i at
  // rest (and the other way round), a neighbour. This leaves the in-plane neighbourhood, most
  // of the candidates, untouched.
  const auto& cells = s.topology->cells();
  double longest2 = 0.0;
  for (const auto& e : s.topology->edges()) {
    const Vec<Dim> d = x[static_cast<std::size_t>(e.a)] - x[static_cast<std::size_t>(e.b)];
    longest2 = std::max(longest2, dot(d, d));
  }
  const double reach = d0_ * (1.0 + skin_fraction);
  const double rho = reach + std::sqrt(longest2), R2 = s.exclusion * s.exclusion;
  cells_.build(x, rho);
  s.near.clear();
  auto visit = [&](int i, int j) { // node i against the cells around node j
    const auto ui = static_cast<std::size_t>(i);
    const auto first = s.cells.begin() + s.start[ui], last = s.cells.begin() + s.start[ui + 1];
    for (int k = s.incident_start[static_cast<std::size_t>(j)];
         k < s.incident_start[static_cast<std::size_t>(j) + 1]; ++k) {
      const int cell = s.incident[static_cast<std::size_t>(k)];
      const auto& cv = cells[static_cast<std::size_t>(cell)];
      if (*std::min_element(cv.begin(), cv.end()) != j) continue; // each cell from one vertex
      if (std::binary_search(first, last, cell)) continue;        // neighbours at rest
      std::array<double, Dim> w;
      Vec<Dim> q;
      if (cell_distance<Dim>(x[ui], cell_points<Dim>(x, cv), w, q) < reach)
        s.near.emplace_back(i, cell);
    }
  };
  const double rho2 = rho * rho;
  cells_.for_each_candidate_pair([&](int i, int j) {
    const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
    const Vec<Dim> d = x[ui] - x[uj], dr = s.rest[ui] - s.rest[uj];
    if (dot(d, d) >= rho2 || dot(dr, dr) < R2) return;
    visit(i, j);
    visit(j, i);
  });
  // Sorted, the pairs in range are visited in one order whenever the list was searched, so the
  // forces do not depend on it (a restarted run rebuilds its list at once).
  std::sort(s.near.begin(), s.near.end());
  s.searched_at.assign(x.begin(), x.end());
  ++self_searches_;
}

template <int Dim>
double Contact<Dim>::pair_self(Self& s, std::span<const Vec<Dim>> x, std::span<Vec<Dim>> f) {
  if (!list_holds(s, x)) search_self(s, x);
  const auto& cells = s.topology->cells();
  double energy = 0.0;
  for (const auto& [i, cell] : s.near) {
    const auto ui = static_cast<std::size_t>(i);
    const auto& cv = cells[static_cast<std::size_t>(cell)];
    std::array<double, Dim> w;
    Vec<Dim> q;
    const double dist = cell_distance<Dim>(x[ui], cell_points<Dim>(x, cv), w, q);
    if (dist >= d0_ || dist == 0.0) continue;
    const double gap = d0_ - dist;
    energy += 0.5 * k_ * gap * gap;
    // −∂W/∂x_i on the node; −w_a times it on vertex a (the envelope theorem, closest_point.hpp).
    const Vec<Dim> fi = (x[ui] - q) * (k_ * gap / dist);
    f[ui] += fi;
    for (int a = 0; a < Dim; ++a)
      f[static_cast<std::size_t>(cv[a])] -= fi * w[static_cast<std::size_t>(a)];
  }
  return energy;
}

template <int Dim>
double Contact<Dim>::pair_walls(std::span<const Vec<Dim>> x, std::span<Vec<Dim>> f) const {
  double energy = 0.0;
  for (const ContactWall& w : walls_)
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double r = w.normal * (x[i][w.axis] - w.position); // < 0 past the wall: still pushed
      if (r >= d0_) continue;
      const double gap = d0_ - r;
      energy += 0.5 * k_ * gap * gap;
      f[i][w.axis] += w.normal * k_ * gap;
    }
  return energy;
}

template class Contact<2>;
template class Contact<3>;

} // namespace velum::sim
