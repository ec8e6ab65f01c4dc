#include "velum/sim/time_series.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

using velum::sim::analyse_signal;

TEST(Signal, SineMeanAmplitudeFrequency) {
  // y = 0.3 + 2 sin(2π·1.7 t), sampled finely: exact values are known.
  std::vector<double> t, y;
  for (int i = 0; i <= 200000; ++i) {
    t.push_back(i * 1e-4);
    y.push_back(0.3 + 2.0 * std::sin(2 * M_PI * 1.7 * t.back()));
  }
  const auto s = analyse_signal(t, y, 2.0);
  EXPECT_GE(s.n_periods, 28);
  EXPECT_NEAR(s.frequency, 1.7, 1e-6);
  EXPECT_NEAR(s.mean, 0.3, 1e-6);
  EXPECT_NEAR(s.midrange, 0.3, 1e-6);
  EXPECT_NEAR(s.amplitude, 2.0, 1e-6);
}

TEST(Signal, LastPeriodsOnlyOfAGrowingOscillation) {
  // Amplitude saturating: the last periods must see the saturated amplitude 1.
  std::vector<double> t, y;
  for (int i = 0; i <= 100000; ++i) {
    t.push_back(i * 1e-3);
    y.push_back((1.0 - std::exp(-t.back() / 5.0)) * std::sin(2 * M_PI * 0.5 * t.back()));
  }
  const auto s = analyse_signal(t, y, 0.0, 3);
  EXPECT_EQ(s.n_periods, 3);
  EXPECT_NEAR(s.frequency, 0.5, 1e-5);
  EXPECT_NEAR(s.amplitude, 1.0, 1e-6);
}

TEST(Signal, NonPeriodicSignalHasNoPeriods) {
  std::vector<double> t{0, 1, 2, 3}, y{0, 1, 2, 3};
  const auto s = analyse_signal(t, y);
  EXPECT_EQ(s.n_periods, 0);
  EXPECT_EQ(s.frequency, 0.0);
  EXPECT_NEAR(s.mean, 1.5, 1e-14);
}

TEST(Signal, MeanOverAWindowIsExactForLinearPieces) {
  std::vector<double> t{0, 1, 2, 3}, y{0, 2, 2, 0};
  EXPECT_NEAR(velum::sim::mean_over(t, y, 0.0, 3.0), 4.0 / 3.0, 1e-14);
  EXPECT_NEAR(velum::sim::mean_over(t, y, 1.0, 2.0), 2.0, 1e-14);
  EXPECT_NEAR(velum::sim::mean_over(t, y, 0.5, 1.5), 1.75, 1e-14);
}

TEST(Signal, ExtremesOfASlowOscillationWithAFastRipple) {
  // y = m + a cos(2π f t) plus a ripple of 2 % at 23 f: the hysteresis keeps the ripple's
  // extremes out, so mean, amplitude and frequency are those of the slow oscillation (the
  // ripple shifts each extreme by at most its own amplitude).
  const double m = -0.06, a = 0.065, f = 1.1;
  std::vector<double> t, y;
  for (int i = 0; i <= 100000; ++i) {
    t.push_back(i * 1e-4);
    y.push_back(m + a * std::cos(2 * M_PI * f * t.back()) +
                0.02 * a * std::sin(2 * M_PI * 23.0 * f * t.back()));
  }
  const auto o = velum::sim::analyse_extremes(t, y, 0.0);
  EXPECT_EQ(o.n_periods, 10); // 11 minima at (k + 1/2)/f, k = 0..10, in t <= 10
  EXPECT_NEAR(o.frequency, f, 2e-3 * f);
  EXPECT_NEAR(o.mean, m, 0.03 * a);
  EXPECT_NEAR(o.amplitude, a, 0.03 * a);
  // Without the ripple, the parabola through three samples finds the extremes to O(Δt²).
  for (std::size_t i = 0; i < t.size(); ++i) y[i] = m + a * std::cos(2 * M_PI * f * t[i]);
  const auto c = velum::sim::analyse_extremes(t, y, 0.0);
  EXPECT_NEAR(c.frequency, f, 1e-9);
  EXPECT_NEAR(c.mean, m, 1e-9);
  EXPECT_NEAR(c.amplitude, a, 1e-9);
  // From t0 = 5 on, only the minima after 5 count.
  EXPECT_LT(velum::sim::analyse_extremes(t, y, 5.0).n_periods, c.n_periods);
  // A monotone signal has no periods.
  EXPECT_EQ(velum::sim::analyse_extremes(t, t, 0.0).n_periods, 0);
}
