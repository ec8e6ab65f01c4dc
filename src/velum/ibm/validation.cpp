#include "velum/ibm/validation.hpp"

#include "velum/core/error.hpp"
#include "velum/core/log.hpp"
#include "velum/ibm/force_history.hpp"
#include "velum/ibm/forced_step.hpp"
#include "velum/ibm/rigid_body.hpp"
#include "velum/mesh/generators.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace velum::ibm {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Inflow at x−, outflow at x+, slip or periodic on the other faces; D = 1, U = 1.
template <int Dim>
fluid::GridSpec<Dim> stream_grid(int d_over_h, double upstream, double downstream,
                                 double half_width, bool periodic_sides) {
  const double h = 1.0 / d_over_h;
  fluid::GridSpec<Dim> g;
  g.cells[0] = static_cast<int>(std::lround((upstream + downstream) * d_over_h));
  g.origin[0] = -upstream;
  for (int d = 1; d < Dim; ++d) {
    g.cells[d] = static_cast<int>(std::lround(2.0 * half_width * d_over_h));
    g.origin[d] = -half_width;
  }
  for (int d = 0; d < Dim; ++d) g.spacing[d] = h;
  g.face(0, 0).type = fluid::BcType::inflow;
  g.face(0, 0).velocity[0] = 1.0;
  g.face(0, 1).type = fluid::BcType::outflow;
  for (int d = 1; d < Dim; ++d)
    for (int s = 0; s < 2; ++s)
      g.face(d, s).type = periodic_sides ? fluid::BcType::periodic : fluid::BcType::slip;
  return g;
}

fluid::FluidParams stream_params(double re, double cfl, double h, bool quick_fft) {
  fluid::FluidParams fp;
  fp.nu = 1.0 / re;
  fp.density = 1.0;
  fp.cfl_target = cfl;
  fp.dt_max = cfl * h; // U = 1
  fp.store_predictor = true;
  if (quick_fft) { // quick variants: fast planner, no wisdom file (tests leave the cache alone)
    fp.fft.rigor = fluid::FftRigor::estimate;
    fp.fft.wisdom_file = "none";
  }
  return fp;
}

// Recirculation length: from the rear surface x = 0.5 along the axis (y = z = 0) to where u_x
// turns from negative back to non-negative, in D; 0 if u_x never turns negative.
template <int Dim>
double wake_length(const fluid::NavierStokes<Dim>& ns, double x_end) {
  const double h = ns.grid().spacing[0];
  const double dx = 0.125 * h;
  bool negative = false;
  double x_prev = 0.5, u_prev = 0.0;
  for (double x = 0.5; x < x_end; x += dx) {
    Vec<Dim> p{};
    p[0] = x;
    const double u = ns.sample_velocity(p)[0];
    if (u < 0.0) negative = true;
    if (negative && u >= 0.0) {
      const double xs = x_prev + (x - x_prev) * (-u_prev) / (u - u_prev);
      return xs - 0.5;
    }
    x_prev = x;
    u_prev = u;
  }
  return 0.0;
}

template <int Dim>
double max_slip(const DirectForcing<Dim>& forcing, const Markers<Dim>& m, double* rms = nullptr) {
  const auto u = forcing.interpolate_velocity(m.position);
  double s = 0.0, s2 = 0.0;
  for (std::size_t l = 0; l < u.size(); ++l) {
    const double e = norm(u[l] - m.velocity[l]);
    s = std::max(s, e);
    s2 += e * e;
  }
  if (rms != nullptr) *rms = u.empty() ? 0.0 : std::sqrt(s2 / static_cast<double>(u.size()));
  return s;
}

// One step of Uhlmann's sequence (forced_step) with the IB part's time added to `ibm_s`.
// `slip_viscous` (optional) receives max_l |U_l − I u*| after the viscous solve, before the
// projection: where the slip after the step comes from (method.md §Forcing sequence).
template <int Dim>
BodyLoad<Dim> timed_step(fluid::NavierStokes<Dim>& ns, DirectForcing<Dim>& forcing,
                         Markers<Dim>& markers, const RigidBody<Dim>& body, double& ibm_s,
                         double* slip_viscous = nullptr) {
  StageTimers timers;
  ForcedStepHooks hooks;
  hooks.place = [&](double t_new) { body.place(markers, t_new); };
  if (slip_viscous != nullptr)
    hooks.after_viscous = [&] { *slip_viscous = max_slip(forcing, markers); };
  hooks.timers = &timers;
  const StepTimes t = forced_step(ns, &forcing, &markers, hooks);
  ibm_s += timers.stages().at(kForcingStage).seconds;
  return body.load(forcing, markers, ns.params().density, t.old_time, t.new_time);
}

double value_at(const std::vector<double>& t, const std::vector<double>& v, double when) {
  for (std::size_t i = t.size(); i-- > 0;)
    if (t[i] <= when) return v[i];
  return v.empty() ? 0.0 : v.front();
}

} // namespace

// ------------------------------------------------------------------------------- cylinder

CylinderResult cylinder_run(const CylinderParams& p) {
  const auto t_start = Clock::now();
  const double h = 1.0 / p.d_over_h;
  const auto grid =
      stream_grid<2>(p.d_over_h, p.upstream, p.downstream, p.half_width, p.periodic_sides);
  fluid::NavierStokes<2> ns(grid, stream_params(p.re, p.cfl, h, p.d_over_h <= 16));
  const double bump = p.perturbation;
  ns.set_initial([bump](const Vec2& x) {
    // Optional transverse bump behind the body breaks the symmetry (shedding starts sooner).
    const double r2 = (x[0] - 1.5) * (x[0] - 1.5) + x[1] * x[1];
    return Vec2{{1.0, bump * std::exp(-r2)}};
  });
  const int n_nodes = std::max(16, static_cast<int>(std::ceil(M_PI / (p.marker_spacing * h))));
  RigidBody<2> body("cylinder", mesh::circle(n_nodes, Vec2{}, 0.5), Vec2{}, RigidMotion<2>{});
  Markers<2> markers;
  body.add_markers(markers, h, MarkerPlacement::cell_centres, p.retraction);
  DirectForcing<2> forcing(ns, p.forcing);

  CylinderResult r;
  r.cells = grid.n_cells();
  r.markers = markers.size();
  auto log = logger("ibm");
  long next_log = 0;
  while (ns.time() < p.t_end - 1e-12) {
    const bool last = ns.time() + ns.params().dt_max >= p.t_end - 1e-12; // measure near the end
    const BodyLoad<2> load =
        timed_step(ns, forcing, markers, body, r.ibm_seconds, last ? &r.slip_viscous : nullptr);
    r.t.push_back(ns.time());
    r.cd.push_back(force_coefficient(load.force[0], 1.0, 1.0, 1.0));
    r.cl.push_back(force_coefficient(load.force[1], 1.0, 1.0, 1.0));
    if (ns.step_count() >= next_log) {
      log->info("cylinder Re {} D/h {}: step {} t {:.3f} dt {:.4f} Cd {:.4f} Cl {:.4f}", p.re,
                p.d_over_h, ns.step_count(), ns.time(), ns.dt(), r.cd.back(), r.cl.back());
      next_log += 500;
    }
  }
  r.steps = ns.step_count();
  r.slip = max_slip(forcing, markers, &r.slip_rms);
  r.slip_predictor = forcing.stats().slip_predictor;
  r.slip_forced = forcing.stats().slip_forced;
  const double t_avg = p.average_from > 0.0 ? p.average_from : 0.9 * p.t_end;
  const SheddingStats ps = shedding_stats(r.t, r.cd, r.cl, t_avg);
  r.cd_mean = ps.cd_mean;
  r.cl_amplitude = ps.cl_amp;
  r.strouhal = ps.st;
  r.periods = ps.periods;
  r.cd_drift = std::abs(r.cd.back() - value_at(r.t, r.cd, p.t_end - 5.0));
  r.wake_length = wake_length(ns, p.downstream - 1.0);
  r.wall_seconds = seconds_since(t_start);
  return r;
}

// --------------------------------------------------------------------------------- sphere

SphereResult sphere_run(const SphereParams& p) {
  const auto t_start = Clock::now();
  const double h = 1.0 / p.d_over_h;
  const auto grid = stream_grid<3>(p.d_over_h, p.upstream, p.downstream, p.half_width, false);
  // FFTW_ESTIMATE plans: measuring 3D r2r plans on a shared machine takes minutes.
  fluid::NavierStokes<3> ns(grid, stream_params(p.re, p.cfl, h, true));
  ns.set_initial([](const Vec3&) { return Vec3{{1.0, 0.0, 0.0}}; });
  int level = p.ico_level;
  if (level < 0) { // smallest level whose sqrt(area per triangle) <= h
    level = 0;
    while (std::sqrt(M_PI / (20.0 * std::pow(4.0, level))) > h) ++level;
  }
  RigidBody<3> body("sphere", mesh::icosphere(level, Vec3{}, 0.5), Vec3{}, RigidMotion<3>{});
  Markers<3> markers;
  body.add_markers(markers, h, MarkerPlacement::cell_centres, p.retraction);
  DirectForcing<3> forcing(ns, p.forcing);

  SphereResult r;
  r.cells = grid.n_cells();
  r.markers = markers.size();
  const double area = M_PI / 4.0;
  r.blockage = area / (4.0 * p.half_width * p.half_width);
  auto log = logger("ibm");
  long next_log = 0;
  while (ns.time() < p.t_end - 1e-12) {
    const BodyLoad<3> load = timed_step(ns, forcing, markers, body, r.ibm_seconds);
    r.t.push_back(ns.time());
    r.cd.push_back(force_coefficient(load.force[0], 1.0, 1.0, area));
    if (ns.step_count() >= next_log) {
      log->info("sphere Re {} D/h {}: step {} t {:.3f} Cd {:.4f}", p.re, p.d_over_h,
                ns.step_count(), ns.time(), r.cd.back());
      next_log += 100;
    }
  }
  r.steps = ns.step_count();
  r.cd_final = mean_from(r.t, r.cd, p.t_end - 1.0);
  r.cd_drift = std::abs(r.cd.back() - value_at(r.t, r.cd, p.t_end - 5.0));
  r.wake_length = wake_length(ns, p.downstream - 1.0);
  r.slip = max_slip(forcing, markers);
  r.wall_seconds = seconds_since(t_start);
  return r;
}

// ----------------------------------------------------------------- oscillating cylinder

OscillatingResult oscillating_run(const OscillatingParams& p) {
  const auto t_start = Clock::now();
  const double h = 1.0 / p.d_over_h;
  fluid::GridSpec<2> grid;
  const int n = static_cast<int>(std::lround(2.0 * p.half_width * p.d_over_h));
  grid.cells = {n, n};
  grid.origin = Vec2{{-p.half_width, -p.half_width}};
  grid.spacing = Vec2{{h, h}};
  for (auto& f : grid.bc) f.type = fluid::BcType::wall;
  fluid::FluidParams fp;
  fp.nu = 1.0 / p.re; // U_max = D = 1
  fp.density = 1.0;
  fp.cfl_target = p.cfl;
  fp.dt_max = p.cfl * h;
  fp.store_predictor = true;
  if (p.d_over_h <= 16) {
    fp.fft.rigor = fluid::FftRigor::estimate;
    fp.fft.wisdom_file = "none";
  }
  fluid::NavierStokes<2> ns(grid, fp);
  ns.set_initial([](const Vec2&) { return Vec2{}; });

  // x_c = −A sin(2π f t): amplitude A = KC D / (2π), f = U_max / (KC D), phase π.
  RigidMotion<2> motion;
  motion.type = MotionType::oscillating;
  motion.direction = Vec2{{1.0, 0.0}};
  motion.amplitude = p.kc / (2.0 * M_PI);
  motion.frequency = 1.0 / p.kc;
  motion.phase = M_PI;
  const int n_nodes = std::max(16, static_cast<int>(std::ceil(M_PI / (0.9 * h)))); // Δs ≈ 0.9 h
  RigidBody<2> body("cylinder", mesh::circle(n_nodes, Vec2{}, 0.5), Vec2{}, motion);
  Markers<2> markers;
  body.add_markers(markers, h, MarkerPlacement::cell_centres, p.retraction);
  DirectForcing<2> forcing(ns, p.forcing);

  OscillatingResult r;
  r.cells = grid.n_cells();
  const double period = p.kc, t_end = p.cycles * period;
  double ibm_s = 0.0;
  auto log = logger("ibm");
  long next_log = 0;
  while (ns.time() < t_end - 1e-12) {
    BodyLoad<2> load;
    if (p.internal_term) {
      load = timed_step(ns, forcing, markers, body, ibm_s);
    } else {
      ForcedStepHooks hooks;
      hooks.place = [&](double t_new) { body.place(markers, t_new); };
      forced_step(ns, &forcing, &markers, hooks);
      load = forcing.load(markers, body.index(), body.centre(ns.time()));
    }
    r.t.push_back(ns.time());
    r.cd.push_back(force_coefficient(load.force[0], 1.0, 1.0, 1.0));
    if (ns.time() > t_end - period) r.slip = std::max(r.slip, max_slip(forcing, markers));
    if (ns.step_count() >= next_log) {
      log->info("oscillating cylinder D/h {}: step {} t/T {:.3f} Cd {:.4f}", p.d_over_h,
                ns.step_count(), ns.time() / period, r.cd.back());
      next_log += 500;
    }
  }
  r.steps = ns.step_count();
  // Morison fit over the last two cycles (force_history.hpp), u and a the body's prescribed
  // velocity and acceleration at the samples.
  const double t_fit = t_end - std::min(2.0, p.cycles - 1.0) * period;
  std::vector<double> u(r.t.size()), a(r.t.size());
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    u[i] = body.velocity(r.t[i])[0];
    a[i] = body.acceleration(r.t[i])[0];
    if (r.t[i] >= t_fit && r.t[i] > t_end - period)
      r.peak_cd = std::max(r.peak_cd, std::abs(r.cd[i]));
  }
  const MorisonFit fit = morison_fit(r.t, r.cd, u, a, body.enclosed_volume(), t_fit);
  r.morison_cd = fit.cd;
  r.morison_ci = fit.ci;
  r.fit_rms = fit.rms;
  r.wall_seconds = seconds_since(t_start);
  return r;
}

} // namespace velum::ibm
