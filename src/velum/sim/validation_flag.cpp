#include "velum/sim/validation_flag.hpp"

#include "velum/config/load.hpp"
#include "velum/core/log.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/simulation.hpp"
#include "velum/sim/time_series.hpp"
#include "velum/sim/validation_data.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace velum::sim {

namespace {
const char* kName = "flag-huang-sung2010";

std::string run_note(const FlagRun& r) {
  return fmt::format("L/h = {}, β = {:g}, {} periods in t = [{:.2f}, {:.2f}], {} steps, {:.0f} s",
                     r.per_L, r.beta, r.n_periods, r.t_begin, r.t_end, r.steps, r.wall_seconds);
}

// A measurement with the run's details in its note.
Measurement flag_measured(std::string quantity, const FlagRun& r, double value) {
  return measured(std::move(quantity), value, run_note(r));
}
} // namespace

FlagRun run_flag(int per_L, double beta, double t_end, double t_start,
                 const std::filesystem::path& out, const std::vector<std::string>& extra) {
  VELUM_CHECK(per_L >= 4 && per_L % 2 == 0, "{}: L/h must be even and >= 4 (got {})", kName, per_L);
  const int nx = per_L; // nodes h apart (case.toml: with 2h the flapping died out)
  std::vector<std::string> overrides = {
      fmt::format("fluid.grid.cells=[{},{},{}]", 6 * per_L, 6 * per_L, 2 * per_L),
      fmt::format("membrane[0].mesh.nx={}", nx), fmt::format("membrane[0].mesh.ny={}", nx),
      fmt::format("membrane[0].force[1].B={}", beta),
      fmt::format("probe[0].node={}", nx + (nx / 2) * (nx + 1)),
      fmt::format("probe[1].node={}", nx), fmt::format("run.dt={}", 0.55 / per_L),
      // Adaptive dt at CFL 0.55 (Σ_d max|u_d| dt/h): with a fixed dt = h/4 the L/h = 32 run
      // stopped at t = 2.57 when the trailing-edge vortex pushed the CFL past 0.8. The inflow
      // keeps max|u_x| >= U, so dt <= 0.55 h = run.dt, for which the sub-steps are chosen.
      "fluid.cfl=0.55", "fluid.cfl_max=0.9", fmt::format("run.end_time={}", t_end), kFixedPlans[0],
      kFixedPlans[1]};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const auto dir = validation_case_dir("flag-huang-sung2010");
  const auto c = config::load_file(case_schema(), dir / "case.toml", overrides);
  Simulation<3> sim(c, dir);
  std::filesystem::create_directories(out);
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(out);
  FlagRun r;
  r.per_L = per_L;
  r.beta = beta;
  r.steps = sim.steps();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& h = sim.history();
  const auto y = analyse_signal(h[0], sim.history("tail.y"), t_start);
  r.peak_to_peak = 2.0 * y.amplitude;
  r.mean_y = y.mean;
  r.strouhal = y.frequency; // L = U = 1
  r.n_periods = y.n_periods;
  r.t_begin = y.t_begin;
  r.t_end = y.t_end;
  // Cd = F_x / (½ ρ U² L²) with the flag's area L² = 1 (SOURCE.md), over the same periods.
  r.cd = y.n_periods > 0 ? 2.0 * mean_over(h[0], sim.history("force.x"), y.t_begin, y.t_end)
                         : std::numeric_limits<double>::quiet_NaN();
  const auto& hits = sim.history("contact.intersections");
  const auto& gap = sim.history("contact.min_gap");
  for (double v : hits) r.intersections += static_cast<long>(v);
  r.min_gap = *std::min_element(gap.begin(), gap.end());
  logger("sim")->info("flag L/h = {}, β = {:g}: tail peak-to-peak {:.4f} (mean {:+.4f}), St "
                      "{:.4f}, Cd {:.4f}, {} periods in [{:.2f}, {:.2f}]; intersections {}, "
                      "min gap {:.4f}; {} steps in {:.1f} s",
                      per_L, beta, r.peak_to_peak, r.mean_y, r.strouhal, r.cd, r.n_periods,
                      r.t_begin, r.t_end, r.intersections, r.min_gap, r.steps, r.wall_seconds);
  return r;
}

std::vector<Measurement> validate_flag_huang_sung2010(bool quick) {
  const auto tmp = std::filesystem::temp_directory_path();
  auto dir = [&](int n, double beta) {
    return tmp / fmt::format("velum_validate_flag_{}_{:g}", n, beta);
  };
  std::vector<Measurement> m;
  auto shape = [&](const FlagRun& r, const std::string& tag) {
    m.push_back(flag_measured("trailing-edge peak-to-peak A/L" + tag, r, r.peak_to_peak));
    m.push_back(flag_measured("Strouhal number fL/U" + tag, r, r.strouhal));
  };
  // The self-intersection goal: no intersecting pair in any sampled state.
  auto contact = [&](const FlagRun& r, const std::string& tag) {
    m.push_back(flag_measured("intersecting triangle pairs (all samples)" + tag, r,
                              static_cast<double>(r.intersections)));
    m.push_back(flag_measured("min gap between parts >= 0.1 L apart at rest" + tag, r, r.min_gap));
  };
  if (quick) {
    // L/h = 12 (12 x 12 plate cells), one period: a coarse regression check of the 3D coupling.
    // Amplitude and St are far from converged there (St 15 % below the published value): both
    // are reported, and `velum validate --quick` compares them with their recorded values; the
    // flag must not intersect itself. At L/h = 8 the flutter decays (half-swings 0.23 -> 0.07 L
    // from t = 2.5 to 10.5), so that grid cannot serve.
    const FlagRun r = run_flag(12, 1e-4, 10.0, 3.0, dir(12, 1e-4));
    const std::string tag = " (L/h = 12, quick)";
    shape(r, tag);
    contact(r, tag);
    return m;
  }
  // The goal: L/h = 32, 5 % on A/L and St, to t = 20:
  // the whole periods after t = 7 (three), past the release swing, whose first period is longer
  // and wider in the digitized references too (docs/validation/flag-huang-sung2010.md).
  const double t_settled = 7.0;
  {
    const FlagRun r = run_flag(32, 1e-4, 20.0, t_settled, dir(32, 1e-4));
    const std::string tag = " (L/h = 32)";
    shape(r, tag);
    m.push_back(flag_measured("mean Cd = F_x/(ρU²L²/2)" + tag, r, r.cd));
    contact(r, tag);
    // Huang & Sung's own forcing law (the feedback law of Huang, Shin & Sung 2007 eq. 11;
    // docs/method/ibm.md (I.18)) in place of direct forcing. Their gains were not found: α_H =
    // 100, β_H = 0.25 in their units, × M L/h = 32 per unit mass here; λΔt(αΔt + 2β) = 0.10–0.18
    // at the run's CFL-limited dt, 0.61 at its cap, against the limit 4 of (I.19)
    // (docs/validation/flag-huang-sung2010.md).
    const int n = 32;
    const double per_mass = 1.0 * n; // M L/h with the case's mass ratio M = 1
    const FlagRun f = run_flag(n, 1e-4, 20.0, t_settled, dir(n, 1e-4).string() + "_feedback",
                               {"fluid.ibm.method=feedback", "fluid.ibm.stage=predictor",
                                "fluid.ibm.mdf_iterations=0",
                                fmt::format("fluid.ibm.feedback_alpha={}", 100.0 * per_mass),
                                fmt::format("fluid.ibm.feedback_beta={}", 0.25 * per_mass)});
    const std::string ftag = " (L/h = 32, Huang's feedback law α_H = 100, β_H = 0.25)";
    shape(f, ftag);
    contact(f, ftag);
  }
  // The β trend at L/h = 16: only β = 1e-4 has a published curve; all are reported.
  for (double beta : {1e-4, 1e-3, 1e-2}) {
    const FlagRun r = run_flag(16, beta, 20.0, t_settled, dir(16, beta));
    const std::string tag = fmt::format(" (L/h = 16, β = {:g})", beta);
    shape(r, tag);
    contact(r, tag);
  }
  return m;
}

} // namespace velum::sim
