#pragma once
/// \file Simulation<Dim>: owns the modules of a case (membranes, and the fluid when the case has
/// a grid) and runs the time loop: probes, outputs, summary. Without a fluid it is the
/// standalone spring-network solver of thesis ch. 4.1.
#include "velum/config/node.hpp"
#include "velum/core/timer.hpp"
#include "velum/fluid/navier_stokes.hpp"
#include "velum/ibm/forcing.hpp"
#include "velum/ibm/markers.hpp"
#include "velum/sim/body_setup.hpp"
#include "velum/sim/checkpoint.hpp"
#include "velum/sim/contact.hpp"
#include "velum/sim/membrane_setup.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace velum::sim {

/// Options of one run beyond the case file.
struct RunControl {
  std::uint64_t case_hash = 0;         ///< case_hash() of the resolved case, kept in checkpoints
  const Checkpoint* restart = nullptr; ///< continue from this state (load_state) instead of t = 0
  int threads = 0;                     ///< OpenMP threads, recorded in checkpoints
};

/// How a run ended (errors, e.g. a blow-up, are thrown instead).
struct RunResult {
  bool interrupted = false;
  int signal = 0;                   ///< the signal that interrupted it (SIGINT, SIGTERM)
  std::filesystem::path checkpoint; ///< the last checkpoint written (empty: none)
};

/// One probe: a named quantity of one membrane (a node, or the mean over a patch), of one rigid
/// body, or of the fluid at a point.
struct ProbeSpec {
  std::string prefix;            ///< column prefix
  int membrane = 0;              ///< index into the simulation's membranes
  int body = -1;                 ///< index into the simulation's rigid bodies (-1: none)
  std::string quantity;          ///< position | displacement | velocity | *_energy | fluid_*
  std::vector<int> nodes;        ///< nodes averaged (one node or a patch)
  std::array<double, 3> point{}; ///< fluid probes (quantity fluid_*): the sampled point
  double scale = 1.0;            ///< force_coefficient: 2 / (ρ_f U² L_ref)
  double radius = 0.0;           ///< self_contact: rest separation of non-adjacent parts
};

/// The direct-forcing settings of [fluid.ibm] (kernel, MDF passes and relaxation): one reader
/// for the coupled simulation and for rigid bodies run on the same case.
ibm::ForcingParams forcing_params_from_config(const config::Node& fluid);

/// What a Simulation builds: everything (to run), or all but the fluid solver's arrays (to
/// check a case: membranes, bodies, markers and probes are built and checked against the grid
/// spec, the grid's memory is estimated, nothing of the size of the grid is allocated).
enum class Build { run, check };

/// Fixed-step runs of more steps than this are refused (run.end_time / run.dt).
inline constexpr double kMaxSteps = 1e12;

template <int Dim>
class Simulation {
public:
  /// Builds every membrane and probe of the validated case `c`; throws velum::Error naming the
  /// offending key. With Build::check the fluid solver is not built (fluid() is nullptr) and
  /// the object can only be inspected, not run.
  Simulation(const config::Node& c, const std::filesystem::path& case_dir,
             Build build = Build::run);

  /// Runs from t = 0 (or from `ctl.restart`) to run.end_time, writing the outputs into `out`
  /// (which must exist), checkpoints every run.checkpoint_interval and at the end. Stops after
  /// the current step when SIGINT/SIGTERM arrives (signal_handler.hpp): writes a checkpoint, the
  /// outputs and summary.json and returns interrupted. Throws velum::Error when the state blows
  /// up (NaN/Inf, CFL above fluid.cfl_max, run.max_stretch exceeded, a folded triangle), after
  /// writing summary.json with status "failed"; the outputs up to the last good step are kept.
  RunResult run(const std::filesystem::path& out, const RunControl& ctl = {});

  /// The dynamic state (fluid, membranes, coupling buffers, time, step, probe history, output
  /// counters) into `ck`; everything else is rebuilt from the case.
  void save_state(Checkpoint& ck) const;
  /// Restores save_state() into a simulation built from the same case; throws velum::Error
  /// naming what does not fit.
  void load_state(const Checkpoint& ck);
  /// Throws velum::Error when the state blew up: a non-finite position, an edge stretched beyond
  /// run.max_stretch × its rest length, or (3D) a triangle folded over its neighbour (> 90°
  /// relative to the rest shape) or collapsed (area < rest / max_stretch²). The message names
  /// step, time, membrane, element, quantity, value and what to change.
  void check_state() const;
  /// The metrics of summary.json as flat (name, value) pairs: "<column>.mean", ... (after run).
  const std::vector<std::pair<std::string, double>>& summary_metrics() const { return metrics_; }

  std::vector<MembraneSetup<Dim>>& membranes() { return membranes_; }
  /// The rigid bodies of `[[body]]` and the fluid's load on each over the last step.
  const std::vector<BodySetup<Dim>>& bodies() const { return bodies_; }
  const std::vector<ibm::BodyLoad<Dim>>& body_loads() const { return body_loads_; }
  /// The fluid solver (nullptr for a structure-only case).
  fluid::NavierStokes<Dim>* fluid() { return fluid_.get(); }
  const std::vector<ProbeSpec>& probes() const { return probes_; }
  /// Probe column names ("time" first) and their sampled history.
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<double>>& history() const { return history_; }
  /// The sampled history of the probe column `name`; throws velum::Error naming the column, with
  /// a did-you-mean, if there is none.
  const std::vector<double>& history(std::string_view name) const;
  double time() const { return t_; }
  /// Takes one time step (at most `max_dt`; with a fluid, the fluid's dt) without outputs and
  /// returns the dt taken: structure only, or the coupled sequence of docs/method.md (C.1)–(C.6).
  double step(double max_dt);
  long steps() const { return step_; }
  const StageTimers& timers() const { return timers_; }

private:
  std::vector<double> sample() const;
  /// A `[[probe]]` of rigid body `name` (probe.body); fails at the probe's key.
  void add_body_probe(const config::Node& p, const std::string& name, ProbeSpec s);
  void sample_body(const ProbeSpec& p, std::vector<double>& row) const;
  void check_finite() const;
  void check_shape() const;
  void write_summary(const std::filesystem::path& out, double wall, const std::string& status,
                     const std::string& error);
  /// Markers and direct forcing for membranes and rigid bodies immersed in the fluid.
  void setup_coupling(const config::Node& fluid_table);

  /// Per-membrane buffers of the coupling, allocated once (markers of one membrane).
  struct MarkerWork {
    std::vector<Vec<Dim>> position, velocity;
    std::vector<double> volume;    ///< ΔV_l
    std::vector<Vec<Dim>> load;    ///< −ρ_f F_l ΔV_l on the structure
    std::vector<Vec<Dim>> x_start; ///< node positions before the last structure advance
    std::vector<Vec<Dim>> v_mean;  ///< node velocities averaged over the last advance
    bool have_mean = false;
    typename structure::SolverInterface<Dim>::Snapshot snapshot; ///< state before a trial step
    double work = 0.0; ///< Σ_steps Σ_i F_i^hyd · (x_i^{n+1} − x_i^n): work of the fluid [J(/m)]
  };
  /// (C.2') targets from a trial structure step with the last load (coupling.targets).
  void predicted_targets(std::size_t b, double dt);

  /// Throws velum::Error naming the membrane or body and the first of its markers outside a
  /// non-periodic side of the domain at t = 0 (later steps: DirectForcing::check_inside).
  void check_markers_inside() const;

  const config::Node& case_;
  std::vector<MembraneSetup<Dim>> membranes_;
  bool has_fluid_ = false;      ///< the case has a fluid grid (built or, Build::check, not)
  fluid::GridSpec<Dim> grid_{}; ///< the fluid grid (when has_fluid_)
  double fluid_density_ = 0.0;  ///< ρ_f (when has_fluid_)
  std::unique_ptr<fluid::NavierStokes<Dim>> fluid_;
  std::unique_ptr<ibm::Markers<Dim>> markers_;
  std::unique_ptr<ibm::DirectForcing<Dim>> forcing_;
  std::vector<MarkerWork> work_;
  std::vector<BodySetup<Dim>> bodies_;         ///< after the membranes in markers_
  std::vector<ibm::BodyLoad<Dim>> body_loads_; ///< (I.12), over the last step
  double h_ = 0.0;                             ///< grid spacing (the IBM needs it uniform)
  bool predict_targets_ = false;               ///< coupling.targets = "predicted"
  /// [contact] between membranes (C.7): the force of the last step per membrane and node, held
  /// with the hydrodynamic load over the step's sub-steps; zero (and unused) when off.
  std::unique_ptr<Contact<Dim>> contact_;
  std::vector<std::vector<Vec<Dim>>> contact_force_;
  std::vector<std::span<const Vec<Dim>>> contact_x_; ///< apply_contact's views, kept allocated
  std::vector<std::span<Vec<Dim>>> contact_f_;
  /// Adds the contact forces at the current positions to each membrane's external forces.
  void apply_contact();
  /// Smallest distance from membrane b's nodes to another membrane's edges, and (2D) the
  /// number of crossing edge pairs between b and the others (probe membrane_gap).
  std::pair<double, long> membrane_gap(std::size_t b) const;
  std::vector<ProbeSpec> probes_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> history_; // one vector per column
  double t_ = 0.0;
  long step_ = 0;
  double next_output_ = -1.0, next_fluid_ = 0.0; ///< output counters (-1: not started)
  double max_stretch_ = 0.0;                     ///< run.max_stretch (0: no shape check)
  /// Rest shape per membrane for check_shape(): edge lengths; 3D triangle areas and the angle
  /// between the normals of each hinge's two triangles.
  struct RestShape {
    std::vector<double> length, area, hinge_angle;
  };
  std::vector<RestShape> rest_;
  std::vector<std::pair<std::string, double>> metrics_;
  StageTimers timers_;
};

} // namespace velum::sim
