#include "velum/sim/time_series.hpp"

#include "velum/core/error.hpp"

#include <algorithm>
#include <cmath>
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

double correlation_over(std::span<const double> t, std::span<const double> a,
                        std::span<const double> b, double t_start) {
  double ma = 0, mb = 0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_start) {
      ma += a[k];
      mb += b[k];
      ++n;
    }
  if (n < 2) return 0.0;
  ma /= n;
  mb /= n;
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_start) {
      ab += (a[k] - ma) * (b[k] - mb);
      aa += (a[k] - ma) * (a[k] - ma);
      bb += (b[k] - mb) * (b[k] - mb);
    }
  return ab / std::sqrt(std::max(aa * bb, 1e-300));
}

ExtremeStats analyse_extremes(std::span<const double> t_all, std::span<const double> y_all,
                              double t_start) {
  std::size_t k0 = 0;
  while (k0 < t_all.size() && t_all[k0] < t_start) ++k0;
  const auto t = t_all.subspan(k0), u = y_all.subspan(k0);
  ExtremeStats o;
  if (u.size() < 3) return o;
  const auto [lo_it, hi_it] = std::minmax_element(u.begin(), u.end());
  const double mid = 0.5 * (*lo_it + *hi_it), band = 0.1 * (*hi_it - *lo_it);
  std::vector<double> tmin, vmin, vmax;
  auto refine = [&](std::size_t i, double& tp, double& vp) {
    tp = t[i];
    vp = u[i];
    if (i == 0 || i + 1 >= u.size()) return;
    const double a = u[i - 1], b = u[i], c = u[i + 1], den = a - 2.0 * b + c;
    if (den == 0.0) return;
    const double d = 0.5 * (a - c) / den;
    vp = b - 0.25 * (a - c) * d;
    tp = t[i] + d * (t[i + 1] - t[i]);
  };
  int state = 0; // -1 below the band, +1 above
  std::size_t ext = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    double tp = 0.0, vp = 0.0;
    if (state <= 0 && u[i] > mid + band) {
      if (state < 0) {
        refine(ext, tp, vp);
        tmin.push_back(tp);
        vmin.push_back(vp);
      }
      state = 1;
      ext = i;
    } else if (state >= 0 && u[i] < mid - band) {
      if (state > 0) {
        refine(ext, tp, vp);
        vmax.push_back(vp);
      }
      state = -1;
      ext = i;
    }
    if (state > 0 && u[i] > u[ext]) ext = i;
    if (state < 0 && u[i] < u[ext]) ext = i;
  }
  if (tmin.size() < 2 || vmax.empty()) return o;
  o.n_periods = static_cast<int>(tmin.size()) - 1;
  o.frequency = o.n_periods / (tmin.back() - tmin.front());
  double mn = 0.0, mx = 0.0;
  for (double v : vmin) mn += v;
  for (double v : vmax) mx += v;
  mn /= static_cast<double>(vmin.size());
  mx /= static_cast<double>(vmax.size());
  o.mean = 0.5 * (mx + mn);
  o.amplitude = 0.5 * (mx - mn);
  return o;
}

} // namespace velum::sim
