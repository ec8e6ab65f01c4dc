#pragma once
/// \file Periodic-signal metrics for summary.json: mean, amplitude (half peak-to-peak) and
/// frequency of a sampled history over its last N periods, periods detected from the signal.
#include <span>
#include <string>

namespace velum::sim {

struct SignalStats {
  int n_periods = 0;      ///< full periods found in the window (0: not periodic there)
  double mean = 0.0;      ///< time average over the full periods (window average if none)
  double midrange = 0.0;  ///< (max + min) / 2, the "mean" of Turek & Hron (2006)
  double amplitude = 0.0; ///< (max - min) / 2 over the analysed span
  double frequency = 0.0; ///< full periods / their duration (0 when n_periods == 0)
  double t_begin = 0.0, t_end = 0.0; ///< the analysed span
};

/// Analyses y(t) for t >= t_start, using at most the last `max_periods` periods (0: all).
/// Periods are delimited by upward crossings of the midrange level, located by linear
/// interpolation between samples; crossings closer than `min_period_fraction` of the median
/// period are treated as noise and merged.
/// Time average of the sampled y(t) over [a, b] (linear between samples).
double mean_over(std::span<const double> t, std::span<const double> y, double a, double b);

SignalStats analyse_signal(std::span<const double> t, std::span<const double> y,
                           double t_start = -1e300, int max_periods = 0);

/// The correlation coefficient of two signals sampled at the same times t, over t >= t_start:
/// +1 in phase, −1 in antiphase (0 with fewer than two samples there).
double correlation_over(std::span<const double> t, std::span<const double> a,
                        std::span<const double> b, double t_start);

/// An oscillation from its extremes, as Turek & Hron (2006) define mean and amplitude.
struct ExtremeStats {
  int n_periods = 0;      ///< minima − 1 (0: fewer than two minima or no maximum)
  double mean = 0.0;      ///< (mean of the maxima + mean of the minima) / 2
  double amplitude = 0.0; ///< (mean of the maxima − mean of the minima) / 2
  double frequency = 0.0; ///< n_periods / (time of the last minimum − time of the first)
};

/// Analyses y(t) for t >= t_start from its extremes. The signal is split into excursions below
/// and above its midrange with a hysteresis of 10 % of its range, so small fast oscillations on
/// a slow one (the axial modes of a bending bar) do not count as extremes; each extreme is refined
/// by the parabola through its sample and the two beside it.
ExtremeStats analyse_extremes(std::span<const double> t, std::span<const double> y,
                              double t_start = -1e300);

} // namespace velum::sim
