#include "velum/ibm/markers.hpp"

#include "velum/core/error.hpp"
#include "velum/core/log.hpp"
#include "velum/core/strings.hpp"

#include <algorithm>
#include <cmath>

namespace velum::ibm {

MarkerPlacement placement_from_name(const std::string& name) {
  if (name == "cell_centres") return MarkerPlacement::cell_centres;
  if (name == "nodes") return MarkerPlacement::nodes;
  const std::vector<std::string> known{"cell_centres", "nodes"};
  const std::string hint = did_you_mean(name, known);
  throw Error(fmt::format("unknown marker placement '{}'{}; known: {}", name,
                          hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                          join(known)));
}

template <int Dim>
void mesh_markers(const mesh::Mesh<Dim>& m, double h, MarkerPlacement placement,
                  std::vector<Vec<Dim>>& positions, std::vector<double>& volumes,
                  std::vector<double>& spacing) {
  VELUM_CHECK(h > 0.0 && std::isfinite(h), "ibm: grid spacing h = {} m must be positive", h);
  mesh::check_mesh(m, "immersed-boundary mesh");
  const std::vector<double> measure = mesh::cell_measures(m); // Δs (2D) or A (3D)
  const auto& cells = m.topology->cells();
  // method.md (I.6): ΔV = h Δs (2D) / h A (3D); spacing Δs (2D) / sqrt(A) (3D).
  auto spacing_of = [](double meas) { return Dim == 2 ? meas : std::sqrt(meas); };
  if (placement == MarkerPlacement::cell_centres) {
    positions = mesh::cell_centres(m);
    volumes.resize(measure.size());
    spacing.resize(measure.size());
    for (std::size_t l = 0; l < measure.size(); ++l) {
      volumes[l] = h * measure[l];
      spacing[l] = spacing_of(measure[l]);
    }
  } else {
    positions = m.points;
    std::vector<double> share(m.points.size(), 0.0);
    for (std::size_t e = 0; e < cells.size(); ++e)
      for (int v : cells[e]) share[static_cast<std::size_t>(v)] += measure[e] / Dim;
    volumes.resize(share.size());
    spacing.resize(share.size());
    for (std::size_t l = 0; l < share.size(); ++l) {
      volumes[l] = h * share[l];
      spacing[l] = spacing_of(share[l]);
    }
  }
}

template <int Dim>
int Markers<Dim>::add_body(const std::string& name, std::vector<Vec<Dim>> positions,
                           std::vector<double> volumes) {
  VELUM_CHECK(positions.size() == volumes.size(),
              "ibm: membrane or body '{}' has {} marker positions but {} volumes", name,
              positions.size(), volumes.size());
  const int b = n_bodies();
  body_names.push_back(name);
  body_first.push_back(size());
  body_count.push_back(static_cast<int>(positions.size()));
  for (std::size_t l = 0; l < positions.size(); ++l) {
    VELUM_CHECK(volumes[l] > 0.0 && std::isfinite(volumes[l]),
                "ibm: marker {} of membrane or body '{}' has volume {} m^{}; it must be positive",
                l, name, volumes[l], Dim);
    position.push_back(positions[l]);
    volume.push_back(volumes[l]);
    velocity.push_back(Vec<Dim>{});
    body.push_back(b);
  }
  return b;
}

template <int Dim>
int Markers<Dim>::add_body(const std::string& name, const mesh::Mesh<Dim>& m, double h,
                           MarkerPlacement placement) {
  std::vector<Vec<Dim>> x;
  std::vector<double> dv, spacing;
  mesh_markers(m, h, placement, x, dv, spacing);
  if (!spacing.empty()) {
    const auto [lo, hi] = std::minmax_element(spacing.begin(), spacing.end());
    if (*lo < (0.5 - 1e-9) * h || *hi > (1.0 + 1e-9) * h) // Δs = h exactly is fine
      logger("ibm")->warn(
          "membrane or body '{}': marker spacing {:.3g}–{:.3g} h (h = {:.4g} m) leaves the "
          "recommended 0.5–1.0 h: markers sparser than h let fluid leak through "
          "the boundary, markers denser than h/2 make the forcing "
          "ill-conditioned. Refine or coarsen the mesh",
          name, *lo / h, *hi / h, h);
  }
  return add_body(name, std::move(x), std::move(dv));
}

template <int Dim>
void Markers<Dim>::set_body(int b, std::span<const Vec<Dim>> positions,
                            std::span<const Vec<Dim>> velocities, std::span<const double> volumes) {
  VELUM_CHECK(b >= 0 && b < n_bodies(), "ibm: no body {} (there are {})", b, n_bodies());
  const auto bb = static_cast<std::size_t>(b);
  const auto n = static_cast<std::size_t>(body_count[bb]);
  VELUM_CHECK(
      positions.size() == n && velocities.size() == n && volumes.size() == n,
      "ibm: membrane or body '{}' has {} markers; got {} positions, {} velocities, {} volumes",
      body_names[bb], n, positions.size(), velocities.size(), volumes.size());
  const auto first = static_cast<std::size_t>(body_first[bb]);
  for (std::size_t i = 0; i < n; ++i) {
    position[first + i] = positions[i];
    velocity[first + i] = velocities[i];
    volume[first + i] = volumes[i];
  }
}

template <int Dim>
mesh::Mesh<Dim> retracted(const mesh::Mesh<Dim>& m, double distance) {
  mesh::check_mesh(m, "immersed-boundary mesh");
  VELUM_CHECK(m.topology->closed(),
              "ibm: marker retraction needs a closed mesh (it moves markers into the body); "
              "this one is open");
  const auto& cells = m.topology->cells();
  // Area-weighted cell normals summed at the nodes; their orientation from the signed volume.
  std::vector<Vec<Dim>> normal(m.points.size(), Vec<Dim>{});
  double signed_volume = 0.0;
  for (const auto& cell : cells) {
    const auto& a = m.points[static_cast<std::size_t>(cell[0])];
    const auto& b = m.points[static_cast<std::size_t>(cell[1])];
    Vec<Dim> n{};
    if constexpr (Dim == 2) {
      n = Vec<2>{{b[1] - a[1], a[0] - b[0]}}; // edge a→b rotated clockwise, |n| = length
      signed_volume += 0.5 * cross(a, b);
    } else {
      const auto& c = m.points[static_cast<std::size_t>(cell[2])];
      n = cross(b - a, c - a) * 0.5; // |n| = area
      signed_volume += dot(a, cross(b, c)) / 6.0;
    }
    for (int v : cell) normal[static_cast<std::size_t>(v)] += n;
  }
  // 2D: the clockwise-rotated edge points outward for a counter-clockwise ring (positive
  // signed area); 3D: (b−a)×(c−a) points outward when the signed volume is positive.
  const double orient = signed_volume >= 0.0 ? 1.0 : -1.0;
  const std::vector<double> measure = mesh::cell_measures(m);
  const double min_cell = *std::min_element(measure.begin(), measure.end());
  const double size = Dim == 2 ? min_cell : std::sqrt(min_cell);
  VELUM_CHECK(std::abs(distance) < 0.1 * std::pow(std::abs(signed_volume), 1.0 / Dim) &&
                  std::isfinite(distance),
              "ibm: retraction distance {} m is not small against the body (size {} m; cells {} m)",
              distance, std::pow(std::abs(signed_volume), 1.0 / Dim), size);
  mesh::Mesh<Dim> out = m;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const double len = norm(normal[i]);
    if (len == 0.0) continue;
    out.points[i] -= normal[i] * (orient * distance / len);
  }
  return out;
}

template struct Markers<2>;
template struct Markers<3>;
template void mesh_markers<2>(const mesh::Mesh<2>&, double, MarkerPlacement, std::vector<Vec<2>>&,
                              std::vector<double>&, std::vector<double>&);
template mesh::Mesh<2> retracted<2>(const mesh::Mesh<2>&, double);
template mesh::Mesh<3> retracted<3>(const mesh::Mesh<3>&, double);
template void mesh_markers<3>(const mesh::Mesh<3>&, double, MarkerPlacement, std::vector<Vec<3>>&,
                              std::vector<double>&, std::vector<double>&);

} // namespace velum::ibm
