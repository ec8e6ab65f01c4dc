#include "velum/sim/shape_guard.hpp"

#include "velum/core/error.hpp"
#include "velum/sim/axes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace velum::sim {

namespace {
// Angle between the normals of the two triangles of a 3D hinge (0 when flat).
double hinge_angle(const std::vector<Vec<3>>& x, const mesh::Hinge& h) {
  const auto& a = x[static_cast<std::size_t>(h.nodes[0])];
  const auto& b = x[static_cast<std::size_t>(h.nodes[1])];
  const auto& c = x[static_cast<std::size_t>(h.nodes[2])];
  const auto& d = x[static_cast<std::size_t>(h.nodes[3])];
  // f0 = (a, b, c) and f1 = (b, a, d) counter-clockwise: consistently oriented normals.
  const Vec<3> n0 = cross(b - a, c - a), n1 = cross(a - b, d - b);
  const double den = norm(n0) * norm(n1);
  if (!(den > 0.0)) return std::numbers::pi; // a degenerate triangle counts as folded
  return std::acos(std::clamp(dot(n0, n1) / den, -1.0, 1.0));
}
double triangle_area(const std::vector<Vec<3>>& x, const std::array<int, 3>& t) {
  const auto& a = x[static_cast<std::size_t>(t[0])];
  return 0.5 *
         norm(cross(x[static_cast<std::size_t>(t[1])] - a, x[static_cast<std::size_t>(t[2])] - a));
}
} // namespace

template <int Dim>
ShapeGuard<Dim>::ShapeGuard(std::span<const MembraneSetup<Dim>> membranes, double max_stretch)
    : max_stretch_(max_stretch) {
  for (const auto& s : membranes) {
    const auto& topo = s.model().membrane().topology();
    RestShape r;
    for (const auto& e : topo.edges())
      r.length.push_back(norm(s.reference[static_cast<std::size_t>(e.b)] -
                              s.reference[static_cast<std::size_t>(e.a)]));
    if constexpr (Dim == 3) {
      for (const auto& t : topo.cells()) r.area.push_back(triangle_area(s.reference, t));
      for (const auto& h : topo.hinges()) r.hinge_angle.push_back(hinge_angle(s.reference, h));
    }
    rest_.push_back(std::move(r));
  }
}

template <int Dim>
void ShapeGuard<Dim>::check(std::span<const MembraneSetup<Dim>> membranes, long step,
                            double t) const {
  check_finite(membranes, step, t);
  check_shape(membranes, step, t);
}

template <int Dim>
void ShapeGuard<Dim>::check_finite(std::span<const MembraneSetup<Dim>> membranes, long step,
                                   double t) const {
  for (const auto& s : membranes) {
    const auto& x = s.model().membrane().positions();
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int d = 0; d < Dim; ++d)
        if (!std::isfinite(x[i][d]))
          throw Error(fmt::format(
              "the state blew up at step {} (t = {:.6g}): membrane '{}' node {} has position {} = "
              "{}; reduce run.dt (explicit integrators need dt below ~2/ω_max) or check the "
              "stiffness parameters. The outputs up to the last good step are kept.",
              step, t, s.name, i, axis_name(d), x[i][d]));
  }
}

template <int Dim>
void ShapeGuard<Dim>::check_shape(std::span<const MembraneSetup<Dim>> membranes, long step,
                                  double t_now) const {
  if (max_stretch_ <= 0.0) return;
  const char* advice =
      "the structure is going unstable or the mesh is tearing. Reduce run.dt, or set "
      "membrane.substeps = 0 (automatic) or higher, or check the stiffness and the loads; raise "
      "run.max_stretch (0 disables this check) if such deformation is physical. The outputs up "
      "to the last good step are kept.";
  for (std::size_t b = 0; b < membranes.size(); ++b) {
    const auto& s = membranes[b];
    const auto& m = s.model().membrane();
    const auto& x = m.positions();
    const auto& topo = m.topology();
    const auto& r = rest_[b];
    const auto& edges = topo.edges();
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const double len =
          norm(x[static_cast<std::size_t>(edges[e].b)] - x[static_cast<std::size_t>(edges[e].a)]);
      if (len > max_stretch_ * r.length[e])
        throw Error(fmt::format("the state blew up at step {} (t = {:.6g} s): membrane '{}' edge "
                                "{} (nodes {}-{}) is stretched to {:.4g} × its rest length ({:.4g} "
                                "m > run.max_stretch = {:g} × {:.4g} m): {}",
                                step, t_now, s.name, e, edges[e].a, edges[e].b, len / r.length[e],
                                len, max_stretch_, r.length[e], advice));
    }
    if constexpr (Dim == 3) {
      const auto& cells = topo.cells();
      const double min_area = 1.0 / (max_stretch_ * max_stretch_);
      for (std::size_t t = 0; t < cells.size(); ++t) {
        const double a = triangle_area(x, cells[t]);
        if (!(a >= min_area * r.area[t]))
          throw Error(fmt::format(
              "the state blew up at step {} (t = {:.6g} s): membrane '{}' triangle {} (nodes "
              "{}, {}, {}) collapsed to {:.4g} × its rest area ({:.4g} m² < {:.4g} m², i.e. 1 / "
              "run.max_stretch² = 1/{:g}² of the rest area): {}",
              step, t_now, s.name, t, cells[t][0], cells[t][1], cells[t][2], a / r.area[t], a,
              min_area * r.area[t], max_stretch_, advice));
      }
      const auto& hinges = topo.hinges();
      for (std::size_t h = 0; h < hinges.size(); ++h) {
        const double fold = hinge_angle(x, hinges[h]) - r.hinge_angle[h];
        if (fold > 0.5 * std::numbers::pi)
          throw Error(fmt::format(
              "the state blew up at step {} (t = {:.6g} s): membrane '{}' is folded at edge {}-{} "
              "(triangles {} and {}): their normals turned by {:.1f}° relative to the rest shape "
              "(> 90°, an inverted triangle): {}",
              step, t_now, s.name, hinges[h].nodes[0], hinges[h].nodes[1], hinges[h].faces[0],
              hinges[h].faces[1], fold * 180.0 / std::numbers::pi, advice));
      }
    }
  }
}

template class ShapeGuard<2>;
template class ShapeGuard<3>;

} // namespace velum::sim
