#pragma once
/// \file flag-huang-sung2010: the three-dimensional flapping flag (Huang & Sung 2010, JFM 653),
/// run through validation/flag-huang-sung2010/case.toml.
#include "velum/sim/validation.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace velum::sim {

/// One flag run and what it measured.
struct FlagRun {
  int per_L = 0;     ///< L/h
  double beta = 0.0; ///< D/(ρ_f U² L³)
  double peak_to_peak = 0.0, mean_y = 0.0, strouhal = 0.0, cd = 0.0;
  int n_periods = 0;
  double t_begin = 0.0, t_end = 0.0; ///< the analysed whole periods
  long intersections = 0;            ///< intersecting triangle pairs, summed over the samples
  double min_gap = 0.0;              ///< smallest gap between parts ≥ 0.1 L apart at rest
  long steps = 0;
  double wall_seconds = 0.0;
};

/// Runs the case at L/h = per_L (fluid cells 6n × 6n × 2n, 4-triangle mesh of n × n cells:
/// four markers per h², adaptive dt at CFL 0.55) with bending β to t_end, writing into `out`;
/// analyses the trailing-edge midpoint's y over the whole periods after t_start. `extra` are
/// further case overrides (`key=value`), applied last.
FlagRun run_flag(int per_L, double beta, double t_end, double t_start,
                 const std::filesystem::path& out, const std::vector<std::string>& extra = {});

/// flag-huang-sung2010: trailing-edge peak-to-peak amplitude and Strouhal number vs the
/// digitized Huang & Sung (2010) curve (5 %), no self-intersection, the β trend
/// (validation/flag-huang-sung2010/SOURCE.md). Full: L/h = 32 for β = 1e-4, and β ∈ {1e-4,
/// 1e-3, 1e-2} at L/h = 16; quick: L/h = 12, one period (a coarse regression check).
std::vector<Measurement> validate_flag_huang_sung2010(bool quick);

} // namespace velum::sim
