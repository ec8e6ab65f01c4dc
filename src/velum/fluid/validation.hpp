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

/// Lid-driven cavity at Reynolds number re (100 or 1000) on n^2 cells, run to a steady state: the
/// largest deviation, in lid speeds, at the 17 + 17 centreline points from Ghia, Ghia & Shin
/// (1982) Tables I and II (and, at Re = 1000, from Botella & Peyret (1998) Tables 9 and 10), the
/// steady-state residuals and the largest divergence.
std::vector<Measurement> lid_driven_cavity(double re, int n);

/// The case names, as folders under validation/: lid-driven-cavity (taylor-green-2d,
/// taylor-green-3d, poiseuille and free-stream are cases as data, validation/<case>/validate.toml).
std::vector<std::string> case_names();

/// Runs one case by name; quick = the CI variant (seconds), else the full case (lid-driven-cavity
/// full = Re 100 on 128^2 and Re 1000 on 256^2, minutes). Unknown names throw velum::Error with a
/// did-you-mean and the list of cases.
std::vector<Measurement> run_case(const std::string& name, bool quick);

} // namespace velum::fluid::validation
