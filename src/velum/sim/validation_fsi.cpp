#include "velum/sim/validation_fsi.hpp"

#include "velum/config/load.hpp"
#include "velum/core/log.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/simulation.hpp"
#include "velum/sim/time_series.hpp"
#include "velum/sim/validation_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace velum::sim {

namespace {
// Correlation coefficient of two sampled signals over t >= t0 (+1 in phase, −1 out of phase).
double phase_correlation(const std::vector<double>& t, const std::vector<double>& a,
                         const std::vector<double>& b, double t0) {
  double ma = 0, mb = 0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0) {
      ma += a[k];
      mb += b[k];
      ++n;
    }
  if (n < 2) return 0.0;
  ma /= n;
  mb /= n;
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0) {
      ab += (a[k] - ma) * (b[k] - mb);
      aa += (a[k] - ma) * (a[k] - ma);
      bb += (b[k] - mb) * (b[k] - mb);
    }
  return ab / std::sqrt(std::max(aa * bb, 1e-300));
}
} // namespace

TwoFilamentResult run_two_filaments(double gap, double t_end, double t_start) {
  // The case file has d = 0.5; place both leading edges at ±gap/2, the filaments parallel.
  const double c = std::cos(0.1 * M_PI), s = std::sin(0.1 * M_PI);
  const std::vector<std::string> overrides = {
      fmt::format("membrane[0].mesh.start=[0.0,{}]", gap / 2),
      fmt::format("membrane[0].mesh.end=[{},{}]", c, gap / 2 + s),
      fmt::format("membrane[1].mesh.start=[0.0,{}]", -gap / 2),
      fmt::format("membrane[1].mesh.end=[{},{}]", c, -gap / 2 + s),
      fmt::format("run.end_time={}", t_end),
      "fluid.output_interval=1000",
      "run.output_interval=1000",
      kFixedPlans[0],
      kFixedPlans[1]};
  const auto dir = validation_case_dir("two-filaments");
  const auto cfg = config::load_file(case_schema(), dir / "case.toml", overrides);
  Simulation<2> sim(cfg, dir);
  const auto out = std::filesystem::temp_directory_path() /
                   fmt::format("velum_validate_two_filaments_{}", static_cast<int>(gap * 100));
  std::filesystem::create_directories(out);
  sim.run(out);
  const auto& h = sim.history();
  const auto& yu = sim.history("upper.tail.y");
  const auto& yl = sim.history("lower.tail.y");
  TwoFilamentResult r;
  r.gap = gap;
  r.correlation = phase_correlation(h[0], yu, yl, t_start);
  const auto su = analyse_signal(h[0], yu, t_start), sl = analyse_signal(h[0], yl, t_start);
  r.amplitude_upper = su.amplitude;
  r.amplitude_lower = sl.amplitude;
  r.strouhal = su.frequency;
  r.min_tail_gap = 1e300;
  for (std::size_t k = 0; k < h[0].size(); ++k)
    r.min_tail_gap = std::min(r.min_tail_gap, yu[k] - yl[k]);
  const auto& dist = sim.history("gap.min_distance");
  const auto& cross = sim.history("gap.crossings");
  r.min_distance = *std::min_element(dist.begin() + 1, dist.end()); // after the first step
  r.crossings = *std::max_element(cross.begin(), cross.end());
  return r;
}

std::vector<Measurement> validate_two_filaments(bool quick) {
  // Gaps d/L; quick: the one that settles fastest (d = 0.8, out of phase by t ≈ 25).
  const std::vector<double> gaps =
      quick ? std::vector<double>{0.8} : std::vector<double>{0.2, 0.4, 0.8, 1.2};
  const double t_end = quick ? 32.0 : 60.0, t_start = quick ? 27.0 : 40.0;
  std::vector<Measurement> m;
  for (double d : gaps) {
    const auto r = run_two_filaments(d, t_end, t_start);
    logger("sim")->info("two filaments d/L = {}: phase correlation {:.3f}, half-amplitudes "
                        "{:.3f} / {:.3f}, St {:.4f}, min trailing-edge y gap {:.3f} L, min "
                        "distance {:.4f} L, crossing edges {}",
                        d, r.correlation, r.amplitude_upper, r.amplitude_lower, r.strouhal,
                        r.min_tail_gap, r.min_distance, r.crossings);
    // Out-of-phase (mirror) flapping: correlation −1. Reported (the paper's separations could
    // not be read); `velum validate --quick` compares the quick d = 0.8 value with its record.
    m.push_back(
        measured(fmt::format("trailing-edge phase correlation, d/L = {}", d), r.correlation));
    // The filaments must never interpenetrate: no crossing edges at any probe sample (the
    // trailing edges may pass beside each other in y when they are apart in x). The bound is
    // min distance >= 0; touching (0) or a crossing edge makes the row fail.
    Measurement g = measured(
        fmt::format("min filament distance / L (crossing edges: {}), d/L = {}", r.crossings, d),
        r.min_distance);
    g.usable = r.min_distance > 0.0 && r.crossings == 0.0;
    m.push_back(std::move(g));
  }
  return m;
}

} // namespace velum::sim
