#include "velum/sim/simulation.hpp"

#include "velum/core/log.hpp"
#include "velum/core/strings.hpp"
#include "velum/fluid/fluid_schema.hpp"
#include "velum/fluid/processes.hpp"
#include "velum/sim/progress.hpp"
#include "velum/sim/run_outputs.hpp"
#include "velum/sim/run_summary.hpp"
#include "velum/sim/signal_handler.hpp"
#include "velum/sim/static_run.hpp"
#ifdef VELUM_MPI
#include "velum/fluid/distributed/slab_step.hpp"
#include "velum/io/distributed/fluid_pvti_series.hpp"
#endif

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <memory>

namespace velum::sim {

namespace {

// A name that becomes a file name (membranes, bodies: NAME.pvd, NAME_NNNNNN.vtu) or a probe
// column: letters, digits, '_', '-', '.', not starting with '.'.
void check_name(const config::Node& t, const char* what) {
  const std::string name = t.get<std::string>("name");
  const bool ok = !name.empty() && name.size() <= 100 && name.front() != '.' &&
                  std::all_of(name.begin(), name.end(), [](unsigned char ch) {
                    return std::isalnum(ch) || ch == '_' || ch == '-' || ch == '.';
                  });
  if (!ok)
    t.fail("name", fmt::format("a {} name names its output files: 1 to 100 letters, digits, '_', "
                               "'-' or '.', not starting with '.'",
                               what));
}

// Keys of [fluid] and [coupling] the case sets (in the file or with --set) although it has no
// fluid grid: they would be ignored without a word.
void reject_fluid_keys_without_grid(const config::Node& n) {
  for (const std::string& k : n.keys()) {
    const config::Node& v = n[k];
    if (v.is_table()) {
      reject_fluid_keys_without_grid(v);
    } else if (k != "enabled" && v.origin().find("(default)") == std::string::npos) {
      n.fail(k, "the case has no fluid (fluid.grid.cells is absent), so this key would be "
                "ignored: remove it, or give the fluid a grid");
    }
  }
}

} // namespace

template <int Dim>
Simulation<Dim>::Simulation(const config::Node& c, const std::filesystem::path& case_dir,
                            Build build)
    : case_(c) {
  std::map<std::string, std::shared_ptr<const mesh::Topology<Dim>>> topologies;
  const auto& tables = c.array("membrane");
  const config::Node& fl = c["fluid"];
  const config::Node& run = c["run"];
  has_fluid_ = fluid::has_fluid(fl);
  if (is_static(c)) {
    check_static_case(c, has_fluid_);
  } else {
    for (const char* key : {"end_time", "dt"})
      if (!run.has(key))
        run.fail(fmt::format("a dynamic run needs run.{} (or run.mode = \"static\" for the "
                             "equilibrium under the loads)",
                             key));
    if (run.get<double>("end_time") / run.get<double>("dt") > kMaxSteps &&
        fl.get<double>("cfl") == 0)
      run.fail("end_time",
               fmt::format("run.end_time / run.dt = {:.3g} steps, more than {:g}: the "
                           "run would not end; check both values",
                           run.get<double>("end_time") / run.get<double>("dt"), kMaxSteps));
  }
  if (run.get<double>("steady_tolerance") > 0.0 && !has_fluid_)
    run.fail("steady_tolerance", "the steady-state stop watches the fluid's velocity, and the "
                                 "case has no fluid (fluid.grid.cells): remove the key");
  if (has_fluid_) {
    fluid::FluidParams fp = fluid::fluid_params_from_config<Dim>(fl);
    fp.dt = run.get<double>("dt");
    fp.track_change =
        run.get<double>("steady_tolerance") > 0.0 ||
        std::any_of(c.array("probe").begin(), c.array("probe").end(), [](const config::Node& p) {
          return p.get<std::string>("quantity") == "fluid_change";
        });
    // The direct forcing at the predictor stage reads the predictor u~.
    const ibm::ForcingParams forcing = forcing_params_from_config(fl);
    fp.store_predictor = (!tables.empty() || !c.array("body").empty()) &&
                         forcing.stage == ibm::ForcingStage::predictor &&
                         forcing.method == ibm::ForcingMethod::direct;
    grid_ = fluid::grid_from_config<Dim>(fl);         // refuses a grid that cannot fit in memory
    (void)fluid::decaying_field_from_config<Dim>(fl); // velum check sees a wrong initial field
    fluid_density_ = fp.density;
    if (build == Build::run) {
      fluid_ = fluid::make_fluid<Dim>(grid_, fp); // split over MPI ranks under mpirun
      fluid_->set_initial(fluid::initial_velocity_from_config<Dim>(fl),
                          fluid::initial_pressure_from_config<Dim>(fl, fp.dt));
    }
  } else if (tables.empty()) {
    c.fail("membrane", "the case has neither a [[membrane]] nor a fluid grid (fluid.grid.cells)");
  } else {
    reject_fluid_keys_without_grid(fl);
    reject_fluid_keys_without_grid(c["coupling"]);
  }
  // Memory estimated so far: each mesh is checked against what the grid and the earlier meshes
  // leave.
  double tally =
      has_fluid_ ? static_cast<double>(grid_.n_cells()) * fluid::grid_bytes_per_cell(Dim) : 0.0;
  std::vector<std::string> names;
  for (const config::Node& t : tables) {
    check_name(t, "membrane");
    membranes_.push_back(build_membrane<Dim>(t, case_dir, topologies,
                                             is_static(c) ? 0.0 : run.get<double>("dt"), &tally));
    const std::string& name = membranes_.back().name;
    if (std::find(names.begin(), names.end(), name) != names.end())
      t.fail("name", fmt::format("two membranes are named '{}'; names must be unique", name));
    names.push_back(name);
  }
  for (const config::Node& t : c.array("body")) {
    if (!has_fluid_) t.fail("a rigid body needs a fluid (fluid.grid.cells)");
    check_name(t, "body");
    bodies_.push_back(build_body<Dim>(t, case_dir, &tally));
    const std::string& name = bodies_.back().body.name();
    if (std::find(names.begin(), names.end(), name) != names.end())
      t.fail("name",
             fmt::format("'{}' names another body or membrane; names must be unique", name));
    names.push_back(name);
  }
  coupling_ = std::make_unique<FsiCoupling<Dim>>(membranes_, bodies_, fluid_.get());
  if (has_fluid_ && (!membranes_.empty() || !bodies_.empty()))
    coupling_->immerse(fl, grid_, c["coupling"].get<std::string>("targets") == "predicted");
  for (std::size_t b = 0; b < membranes_.size(); ++b)
    if (membranes_[b].with_fluid && !has_fluid_)
      tables[b].fail("coupling",
                     fmt::format("a membrane with coupling = \"{}\" moves with a fluid; the case "
                                 "has none (fluid.grid.cells)",
                                 membranes_[b].penalty ? "penalty" : "massless"));
  if (c["coupling"].get<std::string>("load") == "stress") {
    if (!has_fluid_ || membranes_.empty())
      c["coupling"].fail("load", "the stress-based load drives membranes in a fluid; the case has "
                                 "none to drive: remove the key");
    if (fluid_)
      coupling_->drive_by_stresses(c["coupling"].get<double>("stress_offset") * grid_.spacing[0]);
  }
  const config::Node& ct = c["contact"];
  const double d0 = ct.get<double>("distance");
  if (d0 > 0.0) {
    // (C.7) the pairs: between membranes, self-contact, walls.
    const bool self = ct.get<bool>("self"), walls = ct.get<bool>("walls");
    if (membranes_.empty())
      ct.fail("distance", "contact acts on membranes; the case has none: remove [contact]");
    if (membranes_.size() < 2 && !self && !walls)
      ct.fail("distance", "contact acts between membranes and the case has one: set self = true "
                          "or walls = true, add a membrane, or remove [contact]");
    auto contact = std::make_unique<Contact<Dim>>(d0, ct.get<double>("stiffness"));
    if (self) {
      const double ex = ct.get<double>("self_exclusion");
      for (std::size_t b = 0; b < membranes_.size(); ++b)
        contact->add_self(static_cast<int>(b), membranes_[b].model().membrane().topology_ptr(),
                          membranes_[b].reference, ex > 0.0 ? ex : 2.0 * d0);
    } else if (ct["self_exclusion"].origin().find("(default)") == std::string::npos) {
      ct.fail("self_exclusion", "self_exclusion applies to self-contact: set self = true or "
                                "remove the key");
    }
    if (walls) {
      if (!has_fluid_)
        ct.fail("walls", "contact with walls needs a fluid with wall faces (fluid.bc); the case "
                         "has no fluid");
      int n_walls = 0;
      for (int axis = 0; axis < Dim; ++axis)
        for (int side = 0; side < 2; ++side)
          if (grid_.face(axis, side).type == fluid::BcType::wall) {
            const double at = grid_.origin[axis] + (side == 1 ? grid_.length()[axis] : 0.0);
            contact->add_wall({.axis = axis, .position = at, .normal = side == 0 ? 1.0 : -1.0});
            ++n_walls;
          }
      if (n_walls == 0)
        ct.fail("walls", "the fluid has no wall faces (fluid.bc kind = \"wall\"): remove the key");
    }
    if (has_fluid_) { // pairs across a periodic face by their shortest image
      Periodicity<Dim> periodic;
      periodic.origin = grid_.origin;
      for (int axis = 0; axis < Dim; ++axis)
        if (grid_.periodic(axis))
          periodic.length[static_cast<std::size_t>(axis)] = grid_.length()[axis];
      contact->set_periodic(periodic);
    }
    coupling_->set_contact(std::move(contact));
  }
  probes_ = ProbeSet<Dim>(
      c.array("probe"),
      {.membranes = membranes_,
       .bodies = bodies_,
       .grid = has_fluid_ ? &grid_ : nullptr,
       .fluid_density = fluid_density_,
       .fluid = has_fluid_ ? &fl : nullptr,
       .stress_offset =
           has_fluid_ ? c["coupling"].get<double>("stress_offset") * grid_.spacing[0] : 0.0});
  history_.resize(probes_.columns().size());
  // The blow-up guard's reference: the rest shape (the mesh as generated).
  guard_ = ShapeGuard<Dim>(membranes_, c["run"].get<double>("max_stretch"));
}

template <int Dim>
const std::vector<double>& Simulation<Dim>::history(std::string_view name) const {
  const auto& columns = probes_.columns();
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) {
    const std::string hint = did_you_mean(name, columns);
    throw Error(fmt::format("no probe column '{}'{}", name,
                            hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
  }
  return history_[static_cast<std::size_t>(it - columns.begin())];
}

template <int Dim>
std::vector<double> Simulation<Dim>::sample() const {
  ProbeSources<Dim> at{.time = t_,
                       .step = step_,
                       .membranes = membranes_,
                       .bodies = bodies_,
                       .coupling = coupling_.get(),
                       .solver = fluid_.get(),
                       .fluid = fluid()};
  // Split over ranks, a probe that reads the fluid anywhere (a point's interpolation, a field
  // error, the stress-based load) reads the whole field gathered on rank 0 into a NavierStokes
  // of the whole grid, so that it is the serial probe on the same state (docs/method/fluid.md
  // §10); rank 0's row then goes to every rank, whose histories stay the same.
  const bool gather = fluid_ != nullptr && at.fluid == nullptr && probes_.reads_whole_fluid();
  if (gather) {
    const auto state = fluid_->state(); // collective: the whole arrays on rank 0
    if (fluid::process_group().root()) {
      if (!whole_fluid_) {
        // It never steps: its plans only need to exist (no planning time, no wisdom file).
        fluid::FluidParams params = fluid_->params();
        params.fft.rigor = fluid::FftRigor::estimate;
        params.fft.wisdom_file = "none";
        params.self_test = false;
        whole_fluid_ = std::make_unique<fluid::NavierStokes<Dim>>(fluid_->grid(), params);
      }
      whole_fluid_->set_state(state);
    }
    at.fluid = whole_fluid_.get(); // null on the other ranks
    at.whole_fluid_on_root = true;
  }
  std::vector<double> row = probes_.sample(at);
  if (gather) fluid::broadcast_from_root(row);
  return row;
}

template <int Dim>
void Simulation<Dim>::check_state() const {
  guard_.check(membranes_, step_, t_);
}

template <int Dim>
double Simulation<Dim>::step(double max_dt) {
  ++step_;
  const double dt = coupling_->step(max_dt, timers_); // (C.1)-(C.7), or the structure alone
  t_ += dt;
  return dt;
}

template <int Dim>
void Simulation<Dim>::write_summary(const std::filesystem::path& out, double wall,
                                    const std::string& status, const std::string& error) {
  if (!fluid::process_group().root()) return; // written once, by rank 0
  RunFacts facts;
  facts.status = status;
  facts.error = error;
  facts.steps = step_;
  facts.end_time = t_;
  facts.dt = fluid_ ? fluid_->dt() : is_static(case_) ? 0.0 : case_["run"].get<double>("dt");
  facts.wall_seconds = wall;
  write_run_summary(out / "summary.json", case_["summary"], probes_.columns(), history_, facts,
                    metrics_);
}

template <int Dim>
void Simulation<Dim>::record_probes(RunOutputs<Dim>* outputs) {
  auto scope = timers_.scope("probes");
  const auto row = sample(); // on every rank: a probe may sum over the ranks
  for (std::size_t c = 0; c < row.size(); ++c) history_[c].push_back(row[c]);
  if (outputs != nullptr) outputs->write_probes(row);
}

template <int Dim>
void Simulation<Dim>::write_structures(RunOutputs<Dim>* outputs) {
  if (outputs == nullptr) return;
  auto scope = timers_.scope("output");
  outputs->write_structures(membranes_, bodies_, t_);
}

template <int Dim>
void Simulation<Dim>::end_failed_run(const std::filesystem::path& out, Progress& progress,
                                     const Error& e) {
  progress.finish(step_, t_, "stopped");
  try {
    write_summary(out, progress.elapsed(), "failed", e.what());
  } catch (const Error&) {
    // A full disk may refuse summary.json too: the first error is the one to report.
  }
}

template <int Dim>
RunResult Simulation<Dim>::end_run(const std::filesystem::path& out, Progress& progress,
                                   const RunResult& result) {
  progress.finish(step_, t_,
                  result.interrupted ? "interrupted"
                  : result.steady    ? "steady"
                                     : "done");
  write_summary(out, progress.elapsed(),
                result.interrupted ? "interrupted"
                : result.steady    ? "steady"
                                   : "completed",
                "");
  return result;
}

template <int Dim>
bool Simulation<Dim>::steady_reached(double tolerance, double window) {
  if (tolerance <= 0.0) return false;
  if (fluid_->stats().change_rate >= tolerance) {
    steady_since_ = -1.0;
    return false;
  }
  if (steady_since_ < 0.0) steady_since_ = t_ - fluid_->dt(); // this step began below
  return t_ - steady_since_ >= window * (1.0 - 1e-9);
}

template <int Dim>
RunResult Simulation<Dim>::run(const std::filesystem::path& out, const RunControl& ctl) {
  VELUM_CHECK(fluid_ || !has_fluid_,
              "a simulation built to check a case (Build::check) cannot run");
  if (is_static(case_)) return run_static(out, ctl);
  const config::Node& r = case_["run"];
  const double end_time = r.get<double>("end_time");
  const double dt = r.get<double>("dt");
  double output_interval = r.get<double>("output_interval");
  if (output_interval <= 0.0) output_interval = end_time / 50.0;
  const long probe_every = r.get<long>("probe_every");
  const double checkpoint_interval = r.get<double>("checkpoint_interval");
  const int checkpoint_keep = r.get<int>("checkpoint_keep");
  const double steady_tolerance = r.get<double>("steady_tolerance");
  const double steady_window = r.get<double>("steady_window");
  // Time comparisons tolerate round-off of summed steps; independent of end_time, so that a run
  // extended by a restart takes the same decisions as an uninterrupted one.
  const double eps = 1e-9 * dt;
  const bool resumed = ctl.restart != nullptr;
  set_interrupt_mode(InterruptMode::stop_after_step); // set-up is over: a signal now stops cleanly
  if (resumed) load_state(*ctl.restart);

  auto log = logger("sim");
  for (const auto& s : membranes_) {
    if (s.with_fluid) {
      // (I.27) the explicit elastic force: Δt below C μ h^{Dim−2} / K, with K the membrane's
      // K_max plus, with a penalty mass, the ghosts' stiffest spring (I.30).
      const double mu = fluid_->params().nu * fluid_density_;
      double k = s.stiffness_max, k_ghost = 0.0;
      if (s.penalty) { // a dashpot c acts on the explicitly moved node as a spring c/Δt
        const auto& w = coupling_->marker_work()[static_cast<std::size_t>(&s - membranes_.data())];
        for (std::size_t i = 0; i < w.ghost_k.size(); ++i)
          k_ghost = std::max(k_ghost, w.ghost_k[i] + w.ghost_c[i] / dt);
        k += k_ghost;
      }
      const double limit = massless_dt_estimate<Dim>(k, mu, grid_.spacing[0]);
      // (I.27b) a global area penalty's whole-membrane mode, which K_max does not see.
      const double area_limit =
          global_area_dt_estimate(s.area_modulus, mu, s.model().membrane().measure());
      // (I.27c) a membrane viscosity, explicit in the node velocities: the fluid's inertia
      // within the kernel's reach must absorb the dissipative force of one step (3D only).
      const double viscous_limit =
          Dim == 3 ? membrane_viscosity_dt_estimate(s.membrane_viscosity, fluid_density_,
                                                    grid_.spacing[0])
                   : std::numeric_limits<double>::infinity();
      if (s.penalty)
        log->info("membrane '{}': {} nodes moved with the fluid, their mass on ghosts tied by "
                  "springs and dashpots up to K + c/Δt = {:.3g} (docs/method/ibm.md "
                  "(I.28)–(I.30)); the explicit coupling's step estimate {:.3g} s",
                  s.name, s.model().membrane().n_nodes(), k_ghost, limit);
      else
        log->info("membrane '{}': {} nodes, massless (moved with the fluid); the explicit "
                  "coupling's step estimate {:.3g} s (docs/method/ibm.md (I.27)){}{}",
                  s.name, s.model().membrane().n_nodes(), limit,
                  std::isfinite(area_limit)
                      ? fmt::format(", {:.3g} s for its area/global penalty (I.27b)", area_limit)
                      : "",
                  std::isfinite(viscous_limit)
                      ? fmt::format(", {:.3g} s for its membrane viscosity (I.27c)", viscous_limit)
                      : "");
      if (dt > limit)
        log->warn("membrane '{}': run.dt = {:g} s exceeds the explicit coupling's estimate "
                  "{:.3g} s = C μ h^{}/K (K = {:.3g}{}): it will likely be unstable; lower "
                  "run.dt, or soften the membrane{}",
                  s.name, dt, limit, Dim - 2, k,
                  s.penalty ? fmt::format(", the ghosts' {:.3g}", k_ghost) : "",
                  s.penalty ? " or its ghosts' springs (membrane.penalty_stiffness)" : "");
      if (dt > area_limit)
        log->warn("membrane '{}': run.dt = {:g} s exceeds the step estimate of its area/global "
                  "penalty, {:.3g} s = C_A μ R/kA (kA = {:.3g}, R = √(A/4π); docs/method/ibm.md "
                  "(I.27b)): it will likely be unstable; lower run.dt or kA",
                  s.name, dt, area_limit, s.area_modulus);
      if (dt > viscous_limit)
        log->warn("membrane '{}': run.dt = {:g} s exceeds the step estimate of its membrane "
                  "viscosity, {:.3g} s = C_η ρ h³/γ_C (γ_C = {:.3g}; docs/method/ibm.md (I.27c)): "
                  "it will likely be unstable; lower run.dt or eta_m",
                  s.name, dt, viscous_limit, s.membrane_viscosity);
      continue;
    }
    // Explicit integrators: stable for ω_max·(dt/K) below ~2 (symplectic) or 2.8 (RK4).
    const double w = s.omega_max * dt / s.substeps, rd = s.damping_rate * dt / s.substeps;
    log->info(
        "membrane '{}': {} nodes, {} terms, {}, {} sub-step(s) per step; ω_max·dt/K = {:.3g}{}",
        s.name, s.model().membrane().n_nodes(), s.model().terms().size(), s.integrator, s.substeps,
        w, rd > 0.0 ? fmt::format(", the damping's rate·dt/K = {:.3g} (S.43)", rd) : "");
    if (s.substeps > 10000)
      log->warn("membrane '{}': {} structural sub-steps per time step: each step is slow, and an "
                "interrupt (Ctrl-C, SIGTERM) waits for the step to finish",
                s.name, s.substeps);
    if (w > 2.0)
      log->warn("membrane '{}': ω_max·dt/K = {:.3g} > 2: explicit integration will likely be "
                "unstable; set membrane.substeps = 0 (automatic) or at least {:.0f}",
                s.name, w, std::ceil(s.omega_max * dt / 1.0));
    if (rd > 2.0)
      log->warn("membrane '{}': the damping's rate·dt/K = {:.3g} > 2 (docs/method/structure.md "
                "(S.43)): explicit integration will likely be unstable; set membrane.substeps = 0 "
                "(automatic) or at least {:.0f}",
                s.name, rd, std::ceil(s.damping_rate * dt / 1.0));
  }
  if (fluid_) {
    const auto& g = fluid_->grid();
    log->info("fluid: {} cells, nu = {:.4g} m²/s, dt = {}", g.n_cells(), fluid_->params().nu,
              fluid_->params().cfl_target > 0
                  ? fmt::format("adaptive (CFL {})", fluid_->params().cfl_target)
                  : fmt::format("{:.4g} s", dt));
  }
  if (resumed)
    log->info("continuing from step {} (t = {:.6g} s) to t = {:.6g} s", step_, t_, end_time);
  if (resumed && t_ >= end_time - eps)
    log->warn("the checkpoint is at t = {:.6g} s, not before run.end_time = {:.6g} s: nothing to "
              "run; raise run.end_time (--set run.end_time=...) to extend the run",
              t_, end_time);

  // Split over MPI ranks, the membranes and bodies are the same on every rank (replicated,
  // docs/method/ibm.md §distributed): rank 0 writes the outputs, every rank takes the steps.
  const fluid::ProcessGroup group = fluid::process_group();
  std::unique_ptr<RunOutputs<Dim>> outputs;
  if (group.root())
    outputs = std::make_unique<RunOutputs<Dim>>(
        out, case_["output"].get<std::string>("encoding"), membranes_, bodies_,
        fluid_ != nullptr && fluid() != nullptr, resumed, t_, probes_.columns(), history_);
#ifdef VELUM_MPI
  // Split over ranks: the fluid snapshots as partitioned images, one piece per rank (collective).
  const auto* slab = dynamic_cast<const fluid::distributed::SlabStep<Dim>*>(fluid_.get());
  std::unique_ptr<io::distributed::FluidPvtiSeries<Dim>> pieces;
  if (slab != nullptr) {
    pieces = std::make_unique<io::distributed::FluidPvtiSeries<Dim>>(slab->slabs(), out,
                                                                     slab->params().density);
    if (resumed) pieces->resume(t_);
  }
#endif
  // Fluid snapshots are large: they have their own interval (fluid.output_interval).
  double fluid_interval = case_["fluid"].get<double>("output_interval");
  if (fluid_interval <= 0.0) fluid_interval = output_interval;
  auto write_fluid = [&](bool force) {
    if (!fluid_ || (!force && t_ < next_fluid_ - eps)) return;
    auto scope = timers_.scope("output");
    if (outputs && fluid()) outputs->write_fluid(*fluid());
#ifdef VELUM_MPI
    if (pieces) pieces->write(*slab);
#endif
    while (next_fluid_ <= t_ + eps) next_fluid_ += fluid_interval;
  };
  RunResult result;
  auto checkpoint = [&] {
    auto scope = timers_.scope("checkpoint");
    Checkpoint ck;
    ck.case_hash = ctl.case_hash;
    save_state(ck);
    ck.texts["threads"] = std::to_string(ctl.threads);
    const auto path = out / checkpoint_name(step_);
    if (group.root()) {
      write_checkpoint(path, ck);
      prune_checkpoints(out, step_, checkpoint_keep);
    }
    result.checkpoint = path;
  };
  // Checkpoints at multiples of checkpoint_interval (not part of the state: the interval may
  // change on restart).
  double next_checkpoint = std::numeric_limits<double>::infinity();
  if (checkpoint_interval > 0.0)
    next_checkpoint = (std::floor((t_ + eps) / checkpoint_interval) + 1.0) * checkpoint_interval;

  Progress progress(t_, end_time, r.get<long>("progress_every"), group.root() ? stderr : nullptr);
  try {
    if (!resumed) {
      write_structures(outputs.get());
      write_fluid(true);
      record_probes(outputs.get());
      next_output_ = output_interval;
    }
    long checkpointed_at = -1;
    while (t_ < end_time - eps) {
      // The last step is shortened to end on end_time (structure only; the fluid keeps its dt).
      step(end_time - t_ < dt * (1.0 - 1e-9) ? end_time - t_ : dt);
      {
        auto scope = timers_.scope("blow-up guard");
        check_state(); // stop within one step
      }
      result.steady = steady_reached(steady_tolerance, steady_window) && t_ < end_time - eps;
      const bool last = t_ >= end_time - eps || result.steady;
      const bool out_now = t_ >= next_output_ - eps || last;
      if (step_ % probe_every == 0 || out_now) record_probes(outputs.get());
      if (out_now) {
        write_structures(outputs.get());
        while (next_output_ <= t_ + eps) next_output_ += output_interval;
      }
      write_fluid(last);
      std::string extra;
      if (fluid_) {
        const auto& st = fluid_->stats();
        extra = fmt::format("CFL {:.3g} div {:.2g}", st.cfl, st.max_div);
      }
      progress.update(step_, t_, fluid_ ? fluid_->dt() : dt, extra);
      // A signal that reached any rank stops every rank after this step.
      const bool stop = fluid::on_any_process(interrupt_requested()) && !last;
      if (stop) {
        acknowledge_interrupt();
        // Finish cleanly: a snapshot of the current state (unless just written), a checkpoint
        // and the summary. The probe history stays that of an uninterrupted run.
        result.interrupted = true;
        result.signal = fluid::max_over_processes(interrupt_signal()); // the rank that got it
        if (!out_now) write_structures(outputs.get());
        write_fluid(true);
      }
      if (t_ >= next_checkpoint - eps || stop) {
        while (next_checkpoint <= t_ + eps) next_checkpoint += checkpoint_interval;
        checkpoint();
        checkpointed_at = step_;
      }
      if (stop) break;
      if (result.steady) {
        log->info("steady at t = {:.6g} s: max|u^(n+1) - u^n|/dt = {:.3g} m/s², below "
                  "run.steady_tolerance = {:.3g} at every step for {:.6g} s",
                  t_, fluid_->stats().change_rate, steady_tolerance, t_ - steady_since_);
        break;
      }
    }
    // A final checkpoint (also at the natural end, so the run can be extended later).
    if (checkpointed_at != step_) checkpoint();
  } catch (const Error& e) {
    end_failed_run(out, progress, e);
    throw;
  }
  return end_run(out, progress, result);
}

template class Simulation<2>;
template class Simulation<3>;

} // namespace velum::sim
