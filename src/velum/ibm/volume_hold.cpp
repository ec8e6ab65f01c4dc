#include "velum/ibm/volume_hold.hpp"

#include "velum/core/error.hpp"
#include "velum/structure/forces/area_volume.hpp"

#include <cmath>

namespace velum::ibm {

template <int Dim>
double hold_volume(const mesh::Topology<Dim>& topo, std::span<const Vec<Dim>> x_start,
                   double target, double dt, std::span<Vec<Dim>> u, VolumeHoldWork<Dim>& w) {
  VELUM_CHECK(topo.closed(), "the volume hold needs a closed membrane");
  VELUM_CHECK(x_start.size() == u.size() && dt > 0.0,
              "volume hold: {} start positions, {} velocities, dt = {}", x_start.size(), u.size(),
              dt);
  const std::size_t n = u.size();
  w.x.resize(n);
  // (I.31) g at the midpoint of the uncorrected move, the direction of the correction.
  for (std::size_t i = 0; i < n; ++i) w.x[i] = x_start[i] + (0.5 * dt) * u[i];
  w.grad.assign(n, Vec<Dim>{});
  structure::enclosed_volume<Dim>(topo, w.x, &w.grad);
  double gg = 0.0;
  for (const auto& g : w.grad) gg += dot(g, g);
  if (!(gg > 0.0)) return 0.0;
  // f(λ) = V(x_start + dt (u − λ g)) − target is a polynomial of degree Dim in λ; Newton from
  // λ = 0 reaches round-off in two or three iterations for the small λ of a leak.
  double lambda = 0.0;
  for (int it = 0; it < 8; ++it) {
    for (std::size_t i = 0; i < n; ++i) w.x[i] = x_start[i] + dt * (u[i] - lambda * w.grad[i]);
    w.grad_end.assign(n, Vec<Dim>{});
    const double f = structure::enclosed_volume<Dim>(topo, w.x, &w.grad_end) - target;
    double df = 0.0;
    for (std::size_t i = 0; i < n; ++i) df -= dt * dot(w.grad_end[i], w.grad[i]);
    if (!(std::abs(df) > 0.0)) break;
    const double step = f / df;
    lambda -= step;
    if (std::abs(f) <= 1e-15 * std::abs(target)) break;
  }
  for (std::size_t i = 0; i < n; ++i) u[i] -= lambda * w.grad[i];
  return lambda;
}

template double hold_volume<2>(const mesh::Topology<2>&, std::span<const Vec2>, double, double,
                               std::span<Vec2>, VolumeHoldWork<2>&);
template double hold_volume<3>(const mesh::Topology<3>&, std::span<const Vec3>, double, double,
                               std::span<Vec3>, VolumeHoldWork<3>&);

} // namespace velum::ibm
