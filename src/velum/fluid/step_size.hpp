#pragma once
/// \file The checks of the time-step parameters, the time step and its stability numbers from
/// max |u_d| of u^n, the variable-step Adams-Bashforth weights (docs/method/fluid.md §2, (F.7)),
/// and the divergence statistics of StepStats: what NavierStokes and the distributed step
/// (fluid/distributed/slab_step.hpp) compute the same way.
#include "velum/core/error.hpp"
#include "velum/core/vec.hpp"
#include "velum/fluid/navier_stokes.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace velum::fluid::detail {

/// Throws velum::Error for a negative or non-finite nu, a non-positive cfl_max, and a time step
/// that is neither fixed (dt > 0) nor adaptive (0 < cfl_target <= cfl_max, dt_max > 0).
inline void check_step_params(const FluidParams& params) {
  VELUM_CHECK(params.nu >= 0.0 && std::isfinite(params.nu),
              "fluid: nu = {} m^2/s; the kinematic viscosity must be >= 0", params.nu);
  VELUM_CHECK(params.cfl_max > 0.0, "fluid: cfl_max = {} must be positive", params.cfl_max);
  if (params.cfl_target > 0.0) {
    VELUM_CHECK(params.cfl_target <= params.cfl_max,
                "fluid: cfl_target = {} exceeds cfl_max = {}; lower cfl_target", params.cfl_target,
                params.cfl_max);
    VELUM_CHECK(params.dt_max > 0.0, "fluid: dt_max = {} s must be positive", params.dt_max);
  } else {
    VELUM_CHECK(params.dt > 0.0 && std::isfinite(params.dt),
                "fluid: dt = {} s; give a positive fixed dt or set fluid.cfl > 0 for adaptive "
                "stepping",
                params.dt);
  }
}

/// dt (fixed, or adaptive from cfl_target, capped by dt_max and dt_growth dt_prev), the CFL
/// number dt sum_d max|u_d| / h_d, the diffusion number nu dt sum_d 1/h_d^2, and the axis with
/// the largest max|u_d| / h_d (for the CFL error's location).
struct StepSize {
  double dt = 0.0;
  double cfl = 0.0;
  double diffusion = 0.0;
  int worst = 0;
};

/// Throws velum::Error when the adaptive dt is undefined (fluid at rest, dt_max infinite).
template <int Dim>
StepSize step_size(const FluidParams& params, const std::array<double, Dim>& umax,
                   const Vec<Dim>& ih, const Vec<Dim>& ih2, double dt_prev, long step) {
  StepSize s;
  double rate = 0.0;
  for (int d = 0; d < Dim; ++d) {
    rate += umax[d] * ih[d];
    if (umax[d] * ih[d] > umax[s.worst] * ih[s.worst]) s.worst = d;
  }
  if (params.cfl_target > 0.0) {
    double dt = rate > 0.0 ? params.cfl_target / rate : params.dt_max;
    dt = std::min(dt, params.dt_max);
    if (dt_prev > 0.0) dt = std::min(dt, params.dt_growth * dt_prev);
    VELUM_CHECK(std::isfinite(dt) && dt > 0.0,
                "fluid: adaptive dt is undefined at step {} (the fluid is at rest and dt_max is "
                "infinite); set fluid.dt_max",
                step);
    s.dt = dt;
  } else {
    s.dt = params.dt;
  }
  double diff = 0.0;
  for (int d = 0; d < Dim; ++d) diff += ih2[d];
  s.cfl = s.dt * rate;
  s.diffusion = params.nu * s.dt * diff;
  return s;
}

/// The AB2 weights (b0, b1) of (F.7) for dt after dt_prev; forward Euler (1, 0) on the first
/// step (no N^{n-1}).
inline std::array<double, 2> ab2_weights(bool have_prev, double dt, double dt_prev) {
  if (!have_prev || dt_prev <= 0.0) return {1.0, 0.0};
  const double r = dt / dt_prev;
  return {1.0 + 0.5 * r, -0.5 * r};
}

/// StepStats::u_max, max_div and div_number = max|D u| h_min / max|u| from max|u_c| per
/// component and max|D u|.
template <int Dim>
void set_div_stats(StepStats& stats, const std::array<double, Dim>& umax, double max_div,
                   const Vec<Dim>& h) {
  stats.u_max = *std::max_element(umax.begin(), umax.end());
  stats.max_div = max_div;
  double hmin = h[0];
  for (int d = 1; d < Dim; ++d) hmin = std::min(hmin, h[d]);
  stats.div_number = stats.u_max > 0.0 ? stats.max_div * hmin / stats.u_max : 0.0;
}

} // namespace velum::fluid::detail
