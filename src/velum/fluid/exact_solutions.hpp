#pragma once
/// \file Closed-form solutions of the incompressible Navier–Stokes equations the solver is verified
/// against (docs/method/fluid.md §8): the decaying Taylor–Green vortex (2D) and ABC (Beltrami) flow
/// (3D), both of unit wavenumber, and the steady channel profile of the discrete equations (F.28).
/// Pressures are kinematic (p/ρ_f, m²/s²). They give the initial fields of
/// `fluid.initial_field` and the exact solutions of the fluid_error / poiseuille_error probes.
#include "velum/core/vec.hpp"

namespace velum::fluid {

/// The decaying fields of `fluid.initial_field`.
enum class DecayingField {
  taylor_green, ///< 2D: u = U (sin x cos y, −cos x sin y) F, p = U² (cos 2x + cos 2y) F² / 4,
                ///< F = exp(−2νt)
  abc,          ///< 3D: u = U (sin z + cos y, sin x + cos z, sin y + cos x) F, p = −|u|²/2,
                ///< F = exp(−νt)
};

/// The velocity of `f` of amplitude `amplitude` [m/s] at x [m] and time t [s], viscosity nu
/// [m²/s]; taylor_green needs Dim = 2, abc Dim = 3 (else velum::Error).
template <int Dim>
Vec<Dim> decaying_velocity(DecayingField f, const Vec<Dim>& x, double t, double nu,
                           double amplitude);
/// Its kinematic pressure [m²/s²].
template <int Dim>
double decaying_pressure(DecayingField f, const Vec<Dim>& x, double t, double nu, double amplitude);

/// The factor κ = (sin(h/2) / (h/2))² by which the second-order Laplacian on spacing h scales the
/// decay rate of a unit-wavenumber mode (F.27): the space-discrete equations' solution is the
/// exact one at time κ t.
double semi_discrete_factor(double h);

/// The steady channel profile of the discrete equations (F.28) at distance y from the wall of a
/// channel of height H with cross-channel spacing h: a y (H − y) + a h²/4 (the wall ghost's
/// linear mirror (F.14) shifts the parabola a y (H − y) by a h²/4); a = g/(2ν) for a body force g.
double poiseuille_profile(double y, double a, double height, double h);

} // namespace velum::fluid
