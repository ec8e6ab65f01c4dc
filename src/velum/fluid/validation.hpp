#pragma once
/// \file Verification and validation cases of the fluid solver (validation/<case>/SOURCE.md),
/// exposed as functions for `velum validate` and for the quick unit tests. Each case returns the
/// numbers it measured (velum::Measurement); what they are judged against is data, in
/// validation/<case>/reference.csv.
#include "velum/core/validation_row.hpp"
#include "velum/fluid/navier_stokes.hpp"
#include <string>
#include <vector>

namespace velum::fluid::validation {

/// Errors of one Taylor-Green run against the exact solution.
struct TaylorGreenErrors {
  double l2_u = 0;           ///< RMS error over all velocity unknowns at t_end [m/s]
  double l2_p = 0;           ///< RMS error of p^{n+1/2} vs p(t_end - dt/2), means removed [m^2/s^2]
  double max_div_number = 0; ///< max over steps of max|div u| h / U after projection
  long steps = 0;
};

/// 3D: the Arnold-Beltrami-Childress (ABC) Beltrami flow on [0, 2 pi]^3 (periodic), A = B = C = 1:
/// u = (sin z + cos y, sin x + cos z, sin y + cos x) e^{-nu t}, p = -|u|^2 / 2.
TaylorGreenErrors beltrami_3d_run(int n, double dt, double t_end, double nu, double amplitude = 1.0,
                                  bool semi_discrete = false,
                                  ViscousSolver viscous = ViscousSolver::exact);

/// Grid (n, 2n, 4n) and dt (dt, dt/2, dt/4) convergence: the error ratios per halving and the
/// largest divergence; quick = smaller grids and shorter time.
std::vector<Measurement> taylor_green_3d(bool quick);

/// Lid-driven cavity at Reynolds number re (100 or 1000) on n^2 cells, run to a steady state: the
/// largest deviation, in lid speeds, at the 17 + 17 centreline points from Ghia, Ghia & Shin
/// (1982) Tables I and II (and, at Re = 1000, from Botella & Peyret (1998) Tables 9 and 10), the
/// steady-state residuals and the largest divergence.
std::vector<Measurement> lid_driven_cavity(double re, int n);

/// The case names, as folders under validation/: taylor-green-3d, lid-driven-cavity.
std::vector<std::string> case_names();

/// Runs one case by name; quick = the CI variant (seconds), else the full case (lid-driven-cavity
/// full = Re 100 on 128^2 and Re 1000 on 256^2, minutes). Unknown names throw velum::Error with a
/// did-you-mean and the list of cases.
std::vector<Measurement> run_case(const std::string& name, bool quick);

} // namespace velum::fluid::validation
