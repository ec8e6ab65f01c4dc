#include "velum/sim/run_summary.hpp"

#include "velum/io/summary.hpp"
#include "velum/sim/time_series.hpp"

#include <algorithm>

namespace velum::sim {

void write_run_summary(const std::filesystem::path& path, const config::Node& sm,
                       const std::vector<std::string>& columns,
                       const std::vector<std::vector<double>>& history, const RunFacts& facts,
                       std::vector<std::pair<std::string, double>>& metrics_out) {
  // "status" tells a complete run from an interrupted or failed one.
  io::Json summary = io::Json::object();
  summary["status"] = facts.status;
  if (!facts.error.empty()) summary["error"] = facts.error;
  summary["steps"] = facts.steps;
  summary["end_time"] = facts.end_time;
  summary["dt"] = facts.dt;
  summary["wall_seconds"] = facts.wall_seconds;
  io::Json metrics = io::Json::object();
  metrics_out.clear();
  for (std::size_t c = 1; c < columns.size(); ++c) {
    if (history[c].empty()) continue;
    const auto st = analyse_signal(history[0], history[c], sm.get<double>("t_start"),
                                   sm.get<int>("max_periods"));
    const std::vector<std::pair<std::string, double>> m{
        {"final", history[c].back()}, {"mean", st.mean},
        {"midrange", st.midrange},    {"amplitude", st.amplitude},
        {"frequency", st.frequency},  {"n_periods", static_cast<double>(st.n_periods)},
        {"t_begin", st.t_begin},      {"t_end", st.t_end}};
    io::Json obj = io::Json::object();
    for (const auto& [k, v] : m) {
      if (k == "n_periods")
        obj[k] = st.n_periods;
      else
        obj[k] = v;
      metrics_out.emplace_back(columns[c] + "." + k, v);
    }
    metrics[columns[c]] = obj;
  }
  summary["probes"] = metrics;
  // The analysis window, and why it is empty when it is (a t_start after the run's end gives
  // zeros that would otherwise read as a probe at rest).
  const double t_start = sm.get<double>("t_start");
  const auto& times = history.empty() ? std::vector<double>{} : history[0];
  const auto in_window =
      std::count_if(times.begin(), times.end(), [&](double t) { return t >= t_start; });
  io::Json window = io::Json::object();
  window["t_start"] = t_start;
  window["samples"] = static_cast<long>(in_window);
  if (in_window < 2)
    window["note"] = fmt::format(
        "summary.t_start = {:g} s leaves {} probe sample(s) before the run's end at t = {:g} s: "
        "mean, amplitude and frequency are not measured (0); lower summary.t_start or run "
        "longer",
        t_start, in_window, facts.end_time);
  summary["window"] = window;
  io::write_summary_json(path, summary);
}

} // namespace velum::sim
