#include "velum/sim/history_functions.hpp"

#include "velum/ibm/force_history.hpp"
#include "velum/sim/time_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace velum::sim {

double history_function(const HistoryCall& call, const std::vector<double>& t,
                        const std::function<const std::vector<double>&(std::string_view)>& column) {
  const auto& h = column(call.columns[0]);
  const std::string_view fn = call.function;
  if (fn == "final") return h.back();
  if (fn == "first") return h.front();
  if (fn == "min") return *std::min_element(h.begin(), h.end());
  if (fn == "max") return *std::max_element(h.begin(), h.end());
  if (fn == "sum") return std::accumulate(h.begin(), h.end(), 0.0);
  if (fn == "half_range") {
    if (t.empty() || t.back() < call.numbers[1]) return std::numeric_limits<double>::quiet_NaN();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= call.numbers[0] && t[k] <= call.numbers[1]) {
        lo = std::min(lo, h[k]);
        hi = std::max(hi, h[k]);
      }
    return 0.5 * (hi - lo);
  }
  if (fn == "window_mean") return mean_over(t, h, call.numbers[0], call.numbers[1]);
  if (fn == "power_balance") {
    const auto& E = column(call.columns[1]);
    const double t0 = call.numbers[0], t1 = call.numbers[1];
    std::size_t k0 = 0;
    while (k0 + 1 < t.size() && t[k0] < t0) ++k0;
    double balance = 0.0, emin = E[k0], emax = E[k0];
    for (std::size_t k = k0; k < t.size() && t[k] <= t1; ++k) {
      balance = std::max(balance, std::abs((h[k] - h[k0]) - (E[k] - E[k0])));
      emin = std::min(emin, E[k]);
      emax = std::max(emax, E[k]);
    }
    return balance / std::max(emax - emin, 1e-300);
  }
  if (fn == "correlation") return correlation_over(t, h, column(call.columns[1]), call.numbers[0]);
  if (fn.starts_with("extreme_")) {
    const auto o = analyse_extremes(t, h, call.numbers[0]);
    if (o.n_periods == 0) return std::numeric_limits<double>::quiet_NaN();
    return fn == "extreme_mean" ? o.mean : fn == "extreme_amplitude" ? o.amplitude : o.frequency;
  }
  // The immersed-body validations' statistics (ibm/force_history.hpp).
  if (fn == "shedding_mean" || fn == "shedding_amplitude" || fn == "shedding_frequency") {
    const auto& cl = fn == "shedding_mean" ? column(call.columns[1]) : h;
    const ibm::SheddingStats s = ibm::shedding_stats(t, h, cl, call.numbers[0]);
    return fn == "shedding_mean" ? s.cd_mean : fn == "shedding_amplitude" ? s.cl_amp : s.st;
  }
  if (fn == "sample_mean") return ibm::mean_from(t, h, call.numbers[0]);
  if (fn == "morison_cd" || fn == "morison_ci") {
    const ibm::MorisonFit f = ibm::morison_fit(
        t, h, column(call.columns[1]), column(call.columns[2]), call.numbers[1], call.numbers[0]);
    return fn == "morison_cd" ? f.cd : f.ci;
  }
  if (fn == "max_after") {
    double m = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] > call.numbers[0]) m = std::max(m, h[k]);
    return m;
  }
  if (fn == "value_at") { // the last sample at t <= t0, scanning back from the end
    for (std::size_t k = t.size(); k-- > 0;)
      if (t[k] <= call.numbers[0]) return h[k];
    return h.front();
  }
  const int periods = call.numbers.size() > 1 ? static_cast<int>(call.numbers[1]) : 0;
  if (fn == "period_mean") {
    const auto s = analyse_signal(t, column(call.columns[1]), call.numbers[0], periods);
    return s.n_periods > 0 ? mean_over(t, h, s.t_begin, s.t_end)
                           : std::numeric_limits<double>::quiet_NaN();
  }
  const auto s = analyse_signal(t, h, call.numbers[0], periods);
  if (fn == "t_begin") return s.t_begin;
  if (fn == "t_end") return s.t_end;
  return fn == "amplitude" ? s.amplitude : fn == "frequency" ? s.frequency : s.mean;
}

} // namespace velum::sim
