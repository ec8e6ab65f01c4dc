#pragma once
/// \file Rigid-body runs of the immersed-boundary method (validation/<case>/SOURCE.md) for the
/// parameter studies (bench/ibm_study.cpp) and the tests; the validation cases cylinder-re40,
/// cylinder-re100, sphere-re100 and oscillating-cylinder are data (their validate.toml).
/// Non-dimensional units: D = 1, U = 1, ρ_f = 1, ν = 1/Re.
#include "velum/ibm/forcing.hpp"

#include <string>
#include <vector>

namespace velum::ibm {

/// Flow past a fixed circular cylinder (D = 1 at the origin) in a box [−upstream, downstream] ×
/// [−half_width, half_width]: uniform inflow at x−, convective outflow at x+, slip (or periodic)
/// sides; impulsive start from u = U everywhere.
struct CylinderParams {
  double re = 40.0;         ///< Reynolds number U D / ν
  int d_over_h = 40;        ///< grid cells per diameter
  double upstream = 10.0;   ///< inflow face to centre [D]
  double downstream = 20.0; ///< centre to outflow face [D]
  double half_width = 10.0; ///< centre to each side face [D]
  bool periodic_sides = false;
  double cfl = 0.5;            ///< adaptive time step target
  double t_end = 60.0;         ///< simulated time [D/U]
  double average_from = 0.0;   ///< start of the averaging window [D/U] (0: last 10 %)
  double perturbation = 0.0;   ///< initial transverse velocity bump behind the body [U] (Re 100)
  double retraction = 0.0;     ///< markers retracted into the body by this many h (I.17)
  double marker_spacing = 0.9; ///< target node spacing on the circle Δs/h (markers between)
  ForcingParams forcing;       ///< kernel, MDF iterations
};

/// Measured quantities of one cylinder run.
struct CylinderResult {
  std::vector<double> t, cd, cl; ///< history per step
  double cd_mean = 0;        ///< mean Cd over the averaging window (whole lift periods if shedding)
  double cd_drift = 0;       ///< |Cd(t_end) − Cd(t_end − 5)|: steadiness of a steady case
  double cl_amplitude = 0;   ///< half peak-to-peak of Cl over the window
  double strouhal = 0;       ///< f D / U from upward zero crossings of Cl − mean (0 if none)
  int periods = 0;           ///< whole lift periods in the window
  double wake_length = 0;    ///< recirculation length from the rear surface on y = 0 [D]
  double slip = 0;           ///< max_l |U_l − I u^{n+1}| / U at the last step
  double slip_predictor = 0; ///< max_l |U_l − I u~| / U at the last step (before forcing)
  double slip_forced = 0;    ///< max_l |U_l − I(u~ + dt f)| / U predicted after the last pass
  double slip_viscous = 0; ///< max_l |U_l − I u*| / U after the viscous solve, before projection
  double slip_rms = 0;     ///< rms_l |U_l − I u^{n+1}| / U at the last step
  long steps = 0;
  long cells = 0;
  int markers = 0;
  double wall_seconds = 0;
  double ibm_seconds = 0; ///< time spent in DirectForcing::apply
};

CylinderResult cylinder_run(const CylinderParams& p);

/// Steady flow past a fixed sphere (D = 1 at the origin), same boundary set-up as the cylinder.
struct SphereParams {
  double re = 100.0;
  int d_over_h = 16;
  double upstream = 3.0, downstream = 8.0, half_width = 3.0; ///< [D]
  double cfl = 0.5;
  double t_end = 25.0;     ///< [D/U]
  int ico_level = -1;      ///< icosphere subdivisions; -1: the smallest with marker spacing <= h
  double retraction = 0.0; ///< markers retracted into the body by this many h (I.17)
  ForcingParams forcing;
};

struct SphereResult {
  std::vector<double> t, cd;
  double cd_final = 0;    ///< mean Cd over the last 1 D/U
  double cd_drift = 0;    ///< |Cd(t_end) − Cd(t_end − 5)|
  double wake_length = 0; ///< recirculation length behind the rear surface on the axis [D]
  double blockage = 0;    ///< (π D²/4) / cross-section
  double slip = 0;
  long steps = 0;
  long cells = 0;
  int markers = 0;
  double wall_seconds = 0, ibm_seconds = 0;
};

SphereResult sphere_run(const SphereParams& p);

/// Cylinder oscillating in line in fluid at rest (Dütsch et al. 1998): x_c(t) = −A sin(2π f t),
/// Re = U_max D / ν, KC = U_max / (f D); box [−half_width, half_width]² with no-slip walls.
struct OscillatingParams {
  double re = 100.0, kc = 5.0;
  int d_over_h = 32;
  double half_width = 8.0; ///< [D]
  double cfl = 0.4;
  double cycles = 6.0;
  bool internal_term = true; ///< add ρ V dU/dt (I.12) to the IB force
  double retraction = 0.0;   ///< markers retracted into the body by this many h (I.17)
  ForcingParams forcing;
};

struct OscillatingResult {
  std::vector<double> t, cd;             ///< Cd = F_x / (½ ρ U_max² D)
  double morison_cd = 0, morison_ci = 0; ///< least-squares Morison fit over the last 2 cycles
  double fit_rms = 0;                    ///< rms residual of the fit (Cd units)
  double peak_cd = 0;                    ///< max |Cd| over the last cycle
  double slip = 0; ///< max over the last cycle of max_l |U_l − I u^{n+1}| / U_max
  long steps = 0;
  long cells = 0;
  double wall_seconds = 0;
};

OscillatingResult oscillating_run(const OscillatingParams& p);

} // namespace velum::ibm
