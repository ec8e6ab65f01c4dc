#pragma once
/// \file The error of a NavierStokes state against an exact solution over the whole grid: the
/// fluid_error and poiseuille_error probes (sim/probes.cpp) and the verification cases
/// (validation/taylor-green-2d, taylor-green-3d, poiseuille, free-stream).
#include "velum/fluid/navier_stokes.hpp"

namespace velum::fluid {

/// Velocity and pressure errors [m/s, m²/s² (kinematic)].
struct FieldError {
  double u_l2 = 0.0;  ///< RMS of u_c − u_exact,c over every velocity unknown of every component
  double u_max = 0.0; ///< max |u_c − u_exact,c| over every stored point, boundary faces included
  double p_l2 = 0.0;  ///< RMS over the cells of (p − mean p) − (p_exact − mean p_exact)
  double p_max = 0.0; ///< max of that difference's magnitude
};

/// The error of ns's velocity against `u` and of its pressure against `p` (both evaluated at the
/// staggered points' positions; the pressure's mean, which the projection leaves free on a
/// periodic or closed domain, removed from both).
template <int Dim>
FieldError field_error(const NavierStokes<Dim>& ns, const typename NavierStokes<Dim>::VelocityFn& u,
                       const typename NavierStokes<Dim>::ScalarFn& p);

/// The errors of a channel flow along x between walls at y_min and y_max of the grid, against
/// the steady solution of the discrete equations: u = poiseuille_profile(y − y_min, a, H, h_y)
/// (F.28), no cross flow, dp/dx = −G.
struct ChannelError {
  double u_max = 0.0;     ///< max |u − u_exact| over every stored x-velocity point [m/s]
  double cross_max = 0.0; ///< max |v| (3D: and |w|) over every stored point [m/s]
  /// mean over the x-velocity unknowns of u − a y (H − y), less the wall-ghost offset a h²/4 of
  /// (F.28) [m/s]
  double offset = 0.0;
  double dpdx_max = 0.0; ///< max |∂p/∂x + G| over the x-velocity unknowns (interior faces) [m/s²]
};

template <int Dim>
ChannelError channel_error(const NavierStokes<Dim>& ns, double a, double pressure_gradient);

} // namespace velum::fluid
