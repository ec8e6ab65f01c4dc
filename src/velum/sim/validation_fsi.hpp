#pragma once
/// \file The coupled (fluid–structure) validation case measured in C++ (two-filaments),
/// run through the case files in validation/<case>/; the other coupled cases are data
/// (validation/<case>/validate.toml, sim/validation_case_file.hpp).
#include "velum/sim/validation.hpp"

namespace velum::sim {

/// One run of validation/two-filaments/case.toml with leading edges at y = ±gap/2.
struct TwoFilamentResult {
  double gap = 0;             ///< d / L
  double correlation = 0;     ///< of the two trailing-edge y(t) over t >= t_start
  double amplitude_upper = 0; ///< half peak-to-peak of the upper trailing edge
  double amplitude_lower = 0;
  double strouhal = 0;     ///< of the upper trailing edge
  double min_tail_gap = 0; ///< min over the run of y_upper − y_lower at the trailing edges
  double min_distance = 0; ///< min over the run of the node–edge distance between the two
  double crossings = 0;    ///< max over the run of crossing edge pairs (0: never interpenetrate)
};
TwoFilamentResult run_two_filaments(double gap, double t_end, double t_start);

/// two-filaments: the flapping regime (phase correlation of the
/// trailing edges) at d/L = 0.2, 0.4, 0.8, 1.2 (quick: 0.8, shorter).
std::vector<Measurement> validate_two_filaments(bool quick);

} // namespace velum::sim
