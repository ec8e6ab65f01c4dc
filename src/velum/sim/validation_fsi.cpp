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
