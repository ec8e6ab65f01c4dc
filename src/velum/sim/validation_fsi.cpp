#include "velum/sim/validation_fsi.hpp"

#include "velum/config/load.hpp"
#include "velum/core/log.hpp"
#include "velum/fluid/fluid_schema.hpp"
#include "velum/ibm/rigid_body.hpp"
#include "velum/mesh/generators.hpp"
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
// One run of validation/filament-huang2007 at L/h = per_L (cells, nodes with Δs = h, and
// dt = dt_factor·h scale together), analysed over the whole flapping periods after t_start.
struct FilamentRun {
  SignalStats y;
  double st = 0, cd = 0, slip = 0, balance = 0, swing = 0;
  double cl = 0;         ///< lift half-amplitude, its last 4 periods after y's t_begin
  double cl_window = -1; ///< the same over de Tullio & Pascazio's window (-1: not reached)
  int substeps = 0;
};

// The time span of de Tullio & Pascazio's digitized lift curve (shared/reference-data Cl.txt).
constexpr double kClWindow[2] = {20.05, 25.99};

FilamentRun run_filament(int per_L, double dt_factor, int substeps, double t_end, double t_start,
                         const std::vector<std::string>& extra = {}) {
  std::vector<std::string> overrides = {
      fmt::format("fluid.grid.cells=[{},{}]", 8 * per_L, 8 * per_L),
      fmt::format("membrane[0].mesh.n_nodes={}", per_L + 1),
      fmt::format("run.dt={}", dt_factor / per_L),
      fmt::format("run.end_time={}", t_end),
      kFixedPlans[0],
      kFixedPlans[1]};
  if (substeps > 0) overrides.push_back(fmt::format("membrane[0].substeps={}", substeps));
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const auto c = config::load_file(
      case_schema(), validation_case_dir("filament-huang2007") / "case.toml", overrides);
  Simulation<2> sim(c, validation_case_dir("filament-huang2007"));
  const auto out = std::filesystem::temp_directory_path() /
                   fmt::format("velum_validate_filament_{}_{}{}", per_L, substeps,
                               extra.empty() ? "" : "_variant");
  std::filesystem::create_directories(out);
  sim.run(out);
  const auto& h = sim.history();
  FilamentRun r;
  r.substeps = sim.membranes()[0].substeps;
  r.y = analyse_signal(h[0], sim.history("tail.y"), t_start, 4);
  // U = L = ρ_f = 1: St = f L / U; Cd = 2 F_x / (ρ U² L), averaged over the same whole
  // flapping periods as the amplitude.
  r.st = r.y.frequency;
  r.cd = 2.0 * mean_over(h[0], sim.history("force.x"), r.y.t_begin, r.y.t_end);
  r.slip = mean_over(h[0], sim.history("slip.rms"), r.y.t_begin, r.y.t_end);
  // Cl = 2 F_y / (ρ U² L): half its peak-to-peak over its own last periods after y's t_begin
  // (the limit cycle in the full run), and over the span of de Tullio & Pascazio's digitized
  // curve (t = 20–26, SOURCE.md), where ours still overshoots.
  const auto& cl = sim.history("coeff.y");
  r.cl = analyse_signal(h[0], cl, r.y.t_begin, 4).amplitude;
  if (h[0].back() >= kClWindow[1]) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t k = 0; k < h[0].size(); ++k)
      if (h[0][k] >= kClWindow[0] && h[0][k] <= kClWindow[1]) {
        lo = std::min(lo, cl[k]);
        hi = std::max(hi, cl[k]);
      }
    r.cl_window = 0.5 * (hi - lo);
  }
  // Power balance over the last flapping period: the fluid's work W(t) − W(t0) against the
  // membrane's energy change E(t) − E(t0), relative to the energy swing within the period.
  const auto& W = sim.history("work");
  const auto& E = sim.history("energy");
  const double t1 = r.y.t_end, t0 = t1 - 1.0 / std::max(r.st, 1e-12);
  std::size_t k0 = 0;
  while (k0 + 1 < h[0].size() && h[0][k0] < t0) ++k0;
  double emin = E[k0], emax = E[k0];
  for (std::size_t k = k0; k < h[0].size() && h[0][k] <= t1; ++k) {
    r.balance = std::max(r.balance, std::abs((W[k] - W[k0]) - (E[k] - E[k0])));
    emin = std::min(emin, E[k]);
    emax = std::max(emax, E[k]);
  }
  r.swing = emax - emin;
  logger("sim")->info(
      "filament L/h = {}, dt = {}/L, K = {}: tail half-amplitude {:.4f}, St "
      "{:.4f}, mean Cd {:.4f}, Cl ±{:.4f}, slip {:.2e}, {} periods in [{:.2f}, {:.2f}]; power "
      "balance max |ΔW − ΔE| = {:.3e} of a swing {:.3e}",
      per_L, dt_factor, r.substeps, r.y.amplitude, r.st, r.cd, r.cl, r.slip, r.y.n_periods,
      r.y.t_begin, r.y.t_end, r.balance, r.swing);
  return r;
}

// A relative change between two runs, changed / base − 1 (checked against 0).
Measurement change(const std::string& quantity, double base, double changed) {
  return measured(quantity, changed / base - 1.0);
}
} // namespace

std::vector<Measurement> validate_filament_huang2007(bool quick) {
  // L/h = 64 (full) or 32 (quick), dt = h/4 (CFL ≈ 0.4). The amplitude overshoots and relaxes
  // for t ≈ 25–60 (SOURCE.md, "limit cycle"), so the full check measures after t = 60; the
  // quick run stops in the overshoot: its comparisons are reported (`velum validate --quick`
  // compares them with their recorded values) and the power balance checked.
  const int per_L = quick ? 32 : 64;
  const double t_end = quick ? 22.0 : 100.0, t_start = quick ? 12.0 : 60.0;
  const FilamentRun r = run_filament(per_L, 0.25, 0, t_end, t_start);
  std::vector<Measurement> m;
  const std::string tag = fmt::format(" (L/h = {})", per_L);
  // The amplitude's reference is the converged value of this case, 0.400–0.407 L (Velum at
  // L/h = 64 and 128), which an independent finite-difference code (cosine-transform pressure
  // solve, moving-least-squares direct forcing, L/h = 64) also gives: 0.407 L. Tolerance 2 %:
  // Velum's own spread, L/h = 64 → 128 (−1.5 %), the Peskin 4-point kernel (−1.8 %), Huang's
  // forcing law in place of direct forcing (−0.5 %), dt halved (+0.05 %) (SOURCE.md). Huang's
  // curve and the second curve are
  // reported beside it: both this code and the independent one flap 21–23 % wider than Huang,
  // as does pyIBM's reproduction (SOURCE.md).
  m.push_back(measured("trailing-edge half-amplitude y/L" + tag, r.y.amplitude));
  m.push_back(measured("trailing-edge half-amplitude y/L vs Huang" + tag, r.y.amplitude));
  m.push_back(
      measured("trailing-edge half-amplitude y/L vs the second curve" + tag, r.y.amplitude));
  m.push_back(measured("Strouhal number fL/U" + tag, r.st));
  // Not a literature value: the fluid's work must equal the membrane's energy change; the
  // mismatch relative to the swing.
  m.push_back(measured("power balance max|ΔW − ΔE| / energy swing, last period" + tag,
                       r.balance / std::max(r.swing, 1e-300)));
  // The no-slip residual after the step (slip probe), which sets the amplitude (SOURCE.md,
  // "no-slip enforcement"): the references' methods leak more.
  m.push_back(measured("no-slip residual RMS |u(X) − U|/U at the markers" + tag, r.slip));
  // The drag is not explained: de Tullio & Pascazio 0.65, the independent code 0.60, Velum 0.74.
  m.push_back(measured("mean drag coefficient" + tag, r.cd));
  if (!quick) {
    // The lift: de Tullio & Pascazio's curve spans t = 20–26, inside our overshoot (the quick
    // run stops at t = 22), so it is checked in that window and on the limit cycle.
    VELUM_CHECK(r.cl_window >= 0.0, "filament-huang2007: the run ended before t = {}",
                kClWindow[1]);
    m.push_back(measured("lift coefficient half-amplitude, t = 20–26" + tag, r.cl_window));
    m.push_back(measured("lift coefficient half-amplitude, limit cycle" + tag, r.cl));
    // The coupled result within 1 % when the fluid dt is halved or the structure sub-steps K
    // doubled; at L/h = 32 over the same limit-cycle window.
    const FilamentRun b = run_filament(32, 0.25, 0, t_end, t_start);
    const FilamentRun d = run_filament(32, 0.125, 0, t_end, t_start);
    const FilamentRun k = run_filament(32, 0.25, 2 * b.substeps, t_end, t_start);
    m.push_back(
        change("half-amplitude change, fluid dt halved (L/h = 32)", b.y.amplitude, d.y.amplitude));
    m.push_back(change("St change, fluid dt halved (L/h = 32)", b.st, d.st));
    m.push_back(
        change(fmt::format("half-amplitude change, K doubled to {} (L/h = 32)", 2 * b.substeps),
               b.y.amplitude, k.y.amplitude));
    m.push_back(change("St change, K doubled (L/h = 32)", b.st, k.st));
    // Huang's own forcing law (his eq. 11; docs/method/ibm.md (I.18)) in place of converged
    // direct forcing: gains α_H = 10³, β_H = 1 in his units, × 1.5 L/h per unit mass here, at the
    // case's dt (stable by (I.19)). Huang's gains are not published; these leave ≈ 1.3 % slip.
    const double gain = 1.5 * per_L;
    const FilamentRun f = run_filament(per_L, 0.25, 0, t_end, t_start,
                                       {"fluid.ibm.method=feedback", "fluid.ibm.stage=predictor",
                                        "fluid.ibm.mdf_iterations=0",
                                        fmt::format("fluid.ibm.feedback_alpha={}", 1e3 * gain),
                                        fmt::format("fluid.ibm.feedback_beta={}", 1.0 * gain)});
    m.push_back(measured(
        "trailing-edge half-amplitude y/L, Huang's feedback law (α_H = 1e3, β_H = 1)" + tag,
        f.y.amplitude));
    // Forcing independence: the same result within 3 %.
    m.push_back(change("half-amplitude change, feedback law instead of direct forcing" + tag,
                       r.y.amplitude, f.y.amplitude));
  }
  return m;
}

namespace {

// The stiff-limit case: a plate of length L = 1 at incidence α in a uniform stream, Re = 20
// (steady), as a clamped, very stiff, damped filament (spring-network) and as a fixed rigid
// immersed body; same grid, same forcing, same dt.
constexpr double kStiffAlpha = 0.3490658503988659; // 20°
constexpr double kStiffRe = 20.0;

std::string stiff_case(int per_L, double t_end, double EI) {
  const double c = std::cos(kStiffAlpha), s = std::sin(kStiffAlpha);
  return fmt::format(R"(dimension = 2
[run]
end_time = {t_end}
dt = {dt}
[fluid]
nu = {nu}
density = 1.0
initial_velocity = [1.0, 0.0]
grid = {{ cells = [{nx}, {nx}], length = [8.0, 8.0], origin = [-2.0, -4.0] }}
  [fluid.ibm]
  mdf_iterations = 3
  [fluid.bc]
  x_min = {{ kind = "inflow", velocity = [1.0, 0.0] }}
  x_max = {{ kind = "outflow" }}
[[membrane]]
name = "plate"
mesh = {{ kind = "line", n_nodes = {nn}, start = [0.0, 0.0], end = [{c}, {ms}] }}
mass = {{ total = 5.0 }}
  [[membrane.force]]
  style = "spring/linear"
  E = 1e5
  h = 1.0
  [[membrane.force]]
  style = "bend/angle"
  EI = {EI}
  kb_from = "segment"
  [[membrane.force]]
  style = "damping/viscous"
  gamma = 2.0
  [[membrane.bc]]
  kind = "clamp"
  patch = "leading_edge"
)",
                     fmt::arg("t_end", t_end), fmt::arg("dt", 0.25 / per_L),
                     fmt::arg("nu", 1.0 / kStiffRe), fmt::arg("nx", 8 * per_L),
                     fmt::arg("nn", per_L + 1), fmt::arg("c", c), fmt::arg("ms", -s),
                     fmt::arg("EI", EI));
}

struct PlateForces {
  double cd = 0, cl = 0; ///< mean over the last time unit, 2F/(ρU²L)
  double tip_offset = 0; ///< flexible: |x_tip − x_tip(rest)| / L at the end
};

// Mean of the last `window` time units of a history.
double tail_mean(const std::vector<double>& t, const std::vector<double>& v, double window) {
  return mean_over(t, v, t.back() - window, t.back());
}

PlateForces flexible_plate(const config::Node& c) {
  Simulation<2> sim(c, ".");
  auto& model = sim.membranes()[0].model();
  const Vec<2> tip0 = model.membrane().positions().back();
  std::vector<double> t, fx, fy;
  const double end = c["run"].get<double>("end_time");
  while (sim.time() < end - 1e-9) {
    sim.step(1.0);
    Vec<2> f{};
    for (const auto& fi : model.external_forces()) f += fi;
    t.push_back(sim.time());
    fx.push_back(2.0 * f[0]);
    fy.push_back(2.0 * f[1]);
  }
  return {tail_mean(t, fx, 1.0), tail_mean(t, fy, 1.0),
          norm(model.membrane().positions().back() - tip0)};
}

PlateForces rigid_plate(const config::Node& c) {
  const config::Node& fl = c["fluid"];
  fluid::FluidParams fp = fluid::fluid_params_from_config<2>(fl);
  fp.dt = c["run"].get<double>("dt");
  fp.store_predictor = true;
  fluid::NavierStokes<2> ns(fluid::grid_from_config<2>(fl), fp);
  const Vec<2> u0 = fluid::initial_velocity_from_config<2>(fl);
  ns.set_initial([u0](const Vec<2>&) { return u0; });
  ibm::DirectForcing<2> forcing(ns, forcing_params_from_config(fl));
  const auto& mt = c.array("membrane")[0]["mesh"];
  const auto a = mt.get<std::vector<double>>("start"), b = mt.get<std::vector<double>>("end");
  const auto mesh = mesh::line(mt.get<int>("n_nodes"), Vec<2>{{a[0], a[1]}}, Vec<2>{{b[0], b[1]}});
  std::vector<ibm::RigidBody<2>> bodies;
  bodies.emplace_back("plate", mesh, Vec<2>{{a[0], a[1]}}, ibm::RigidMotion<2>{});
  ibm::Markers<2> markers;
  bodies[0].add_markers(markers, ns.grid().spacing[0]);
  std::vector<double> t, fx, fy;
  const double end = c["run"].get<double>("end_time");
  while (ns.time() < end - 1e-9) {
    const auto load = ibm::step_with_bodies(ns, forcing, markers, bodies);
    t.push_back(ns.time());
    fx.push_back(2.0 * load[0].force[0]);
    fy.push_back(2.0 * load[0].force[1]);
  }
  return {tail_mean(t, fx, 1.0), tail_mean(t, fy, 1.0), 0.0};
}

} // namespace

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

std::vector<Measurement> validate_stiff_limit(bool quick) {
  const int per_L = quick ? 16 : 32;
  const double t_end = quick ? 6.0 : 15.0;
  std::vector<Measurement> m;
  const auto rigid = rigid_plate(config::load_string(case_schema(), stiff_case(per_L, t_end, 1.0),
                                                     "stiff", {kFixedPlans[0], kFixedPlans[1]}));
  auto log = logger("sim");
  log->info("stiff limit L/h = {}: rigid plate Cd {:.5f} Cl {:.5f}", per_L, rigid.cd, rigid.cl);
  const std::string tag = fmt::format(" (L/h = {})", per_L);
  // The reference of each is the rigid plate's run (reference.csv: computed); only the stiffest
  // is held to 1 %, EI = 1 shows the approach to the limit.
  auto against_rigid = [&](std::string quantity, double value, double rigid_value) {
    Measurement x = measured(std::move(quantity), value);
    x.reference = rigid_value;
    return x;
  };
  for (double EI : {1.0, 100.0}) {
    const auto flex = flexible_plate(config::load_string(
        case_schema(), stiff_case(per_L, t_end, EI), "stiff", {kFixedPlans[0], kFixedPlans[1]}));
    log->info("stiff limit L/h = {}: EI = {}: Cd {:.5f} Cl {:.5f}, tip moved {:.2e} L", per_L, EI,
              flex.cd, flex.cl, flex.tip_offset);
    m.push_back(
        against_rigid(fmt::format("drag coefficient, EI = {}{}", EI, tag), flex.cd, rigid.cd));
    m.push_back(
        against_rigid(fmt::format("lift coefficient, EI = {}{}", EI, tag), flex.cl, rigid.cl));
  }
  return m;
}

} // namespace velum::sim
