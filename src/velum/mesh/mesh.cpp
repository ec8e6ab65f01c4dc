#include "velum/mesh/mesh.hpp"

#include "velum/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/ranges.h>
#include <numeric>
#include <set>

namespace velum::mesh {

template <int Dim>
void check_mesh(const Mesh<Dim>& mesh, const std::string& what) {
  VELUM_CHECK(mesh.topology != nullptr, "{} has no topology", what);
  VELUM_CHECK(mesh.n_nodes() == mesh.topology->n_nodes(),
              "{} has {} points but its topology has {} nodes", what, mesh.n_nodes(),
              mesh.topology->n_nodes());
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    for (int d = 0; d < Dim; ++d)
      VELUM_CHECK(std::isfinite(mesh.points[i][d]),
                  "{}: point {} has a non-finite coordinate ({} = {})", what, i, "xyz"[d],
                  mesh.points[i][d]);
}

template <int Dim>
void check_geometry(const Mesh<Dim>& mesh, const std::string& what) {
  check_mesh(mesh, what);
  const auto& x = mesh.points;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int d = 0; d < Dim; ++d)
      VELUM_CHECK(std::abs(x[i][d]) <= kMaxCoordinate,
                  "{}: node {} has {} = {:g} m, beyond ±{:g} m (a unit or exponent typo?)", what, i,
                  "xyz"[d], x[i][d], kMaxCoordinate);
  // Exact duplicates: neighbours in lexicographic order.
  std::vector<int> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  auto at = [&](int i) { return x[static_cast<std::size_t>(i)].v; };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return at(a) < at(b); });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (at(order[k - 1]) == at(order[k])) {
      const int a = std::min(order[k - 1], order[k]), b = std::max(order[k - 1], order[k]);
      throw Error(fmt::format("{}: nodes {} and {} are at the same position {}; every node needs "
                              "its own place (to close a curve, connect its last cell to node "
                              "{} instead of repeating it)",
                              what, a, b, fmt::join(at(a), ", "), a));
    }
}

template <int Dim>
std::vector<Mesh<Dim>> replicate(const Mesh<Dim>& mesh, int n, const Vec<Dim>& offset) {
  VELUM_CHECK(n >= 1, "replicate: the number of copies must be at least 1 (got {})", n);
  check_mesh(mesh);
  std::vector<Mesh<Dim>> out(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    auto& m = out[static_cast<std::size_t>(k)];
    m.topology = mesh.topology;
    m.points = mesh.points;
    if (k > 0)
      for (auto& p : m.points) p += static_cast<double>(k) * offset;
  }
  return out;
}

template <int Dim>
std::size_t memory_bytes(const std::vector<Mesh<Dim>>& meshes) {
  std::size_t bytes = meshes.capacity() * sizeof(Mesh<Dim>);
  std::set<const Topology<Dim>*> seen;
  for (const auto& m : meshes) {
    bytes += points_bytes(m);
    if (m.topology && seen.insert(m.topology.get()).second) bytes += m.topology->memory_bytes();
  }
  return bytes;
}

template <int Dim>
std::vector<double> cell_measures(const Mesh<Dim>& mesh) {
  check_mesh(mesh);
  const auto& cells = mesh.topology->cells();
  std::vector<double> out(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const auto& p = mesh.points;
    const auto& v = cells[c];
    if constexpr (Dim == 2) {
      out[c] = norm(p[static_cast<std::size_t>(v[1])] - p[static_cast<std::size_t>(v[0])]);
    } else {
      const Vec3 a = p[static_cast<std::size_t>(v[1])] - p[static_cast<std::size_t>(v[0])];
      const Vec3 b = p[static_cast<std::size_t>(v[2])] - p[static_cast<std::size_t>(v[0])];
      out[c] = 0.5 * norm(cross(a, b)); // thesis (3.2): A = |r_ij x r_ik| / 2
    }
  }
  return out;
}

template <int Dim>
std::vector<Vec<Dim>> cell_centres(const Mesh<Dim>& mesh) {
  check_mesh(mesh);
  const auto& cells = mesh.topology->cells();
  std::vector<Vec<Dim>> out(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    Vec<Dim> s{};
    for (int v : cells[c]) s += mesh.points[static_cast<std::size_t>(v)];
    out[c] = s / static_cast<double>(Dim);
  }
  return out;
}

template struct Mesh<2>;
template struct Mesh<3>;
template void check_mesh(const Mesh<2>&, const std::string&);
template void check_mesh(const Mesh<3>&, const std::string&);
template void check_geometry(const Mesh<2>&, const std::string&);
template void check_geometry(const Mesh<3>&, const std::string&);
template std::vector<Mesh<2>> replicate(const Mesh<2>&, int, const Vec<2>&);
template std::vector<Mesh<3>> replicate(const Mesh<3>&, int, const Vec<3>&);
template std::size_t memory_bytes(const std::vector<Mesh<2>>&);
template std::size_t memory_bytes(const std::vector<Mesh<3>>&);
template std::vector<double> cell_measures(const Mesh<2>&);
template std::vector<double> cell_measures(const Mesh<3>&);
template std::vector<Vec<2>> cell_centres(const Mesh<2>&);
template std::vector<Vec<3>> cell_centres(const Mesh<3>&);

} // namespace velum::mesh
