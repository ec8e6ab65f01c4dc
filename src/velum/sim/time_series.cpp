#include "velum/sim/time_series.hpp"

#include "velum/core/error.hpp"

#include <algorithm>
#include <vector>

namespace velum::sim {

namespace {
// Trapezoid integral of y over [a, b] for a sampled signal (linear between samples).
double integrate(std::span<const double> t, std::span<const double> y, double a, double b) {
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double lo = std::max(a, t[i]), hi = std::min(b, t[i + 1]);
    if (hi <= lo) continue;
    const double dt = t[i + 1] - t[i];
    auto at = [&](double x) { return y[i] + (y[i + 1] - y[i]) * (x - t[i]) / dt; };
    s += 0.5 * (at(lo) + at(hi)) * (hi - lo);
  }
  return s;
}
} // namespace

double mean_over(std::span<const double> t, std::span<const double> y, double a, double b) {
  VELUM_CHECK(t.size() == y.size() && b > a, "mean_over: bad window [{}, {}]", a, b);
  return integrate(t, y, a, b) / (b - a);
}

SignalStats analyse_signal(std::span<const double> t, std::span<const double> y, double t_start,
                           int max_periods) {
  VELUM_CHECK(t.size() == y.size(), "signal: {} times but {} values", t.size(), y.size());
  std::size_t first = 0;
  while (first < t.size() && t[first] < t_start) ++first;
  SignalStats st;
  if (t.size() - first < 2) return st;
  const auto tw = t.subspan(first), yw = y.subspan(first);
  const auto [mn, mx] = std::minmax_element(yw.begin(), yw.end());
  const double level = 0.5 * (*mn + *mx);
  // Hysteresis: a new upward crossing counts only after the signal went below level - band, so
  // round-off wiggles around the level are not periods.
  const double band = 0.05 * (*mx - *mn);
  std::vector<double> up;
  bool armed = yw[0] < level - band;
  for (std::size_t i = 0; i + 1 < tw.size(); ++i) {
    if (yw[i] < level - band) armed = true;
    if (armed && yw[i] < level && yw[i + 1] >= level) {
      const double s = (level - yw[i]) / (yw[i + 1] - yw[i]);
      up.push_back(tw[i] + s * (tw[i + 1] - tw[i]));
      armed = false;
    }
  }
  if (up.size() >= 2) {
    std::size_t k0 = 0;
    if (max_periods > 0 && up.size() - 1 > static_cast<std::size_t>(max_periods))
      k0 = up.size() - 1 - static_cast<std::size_t>(max_periods);
    st.n_periods = static_cast<int>(up.size() - 1 - k0);
    st.t_begin = up[k0];
    st.t_end = up.back();
    st.frequency = st.n_periods / (st.t_end - st.t_begin);
    st.mean = integrate(tw, yw, st.t_begin, st.t_end) / (st.t_end - st.t_begin);
  } else {
    st.t_begin = tw.front();
    st.t_end = tw.back();
    st.mean = integrate(tw, yw, st.t_begin, st.t_end) / (st.t_end - st.t_begin);
  }
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < tw.size(); ++i)
    if (tw[i] >= st.t_begin && tw[i] <= st.t_end) {
      lo = std::min(lo, yw[i]);
      hi = std::max(hi, yw[i]);
    }
  st.midrange = 0.5 * (lo + hi);
  st.amplitude = 0.5 * (hi - lo);
  return st;
}

} // namespace velum::sim
