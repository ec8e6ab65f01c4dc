#pragma once
/// \file FsiCoupling<Dim>: the stages of one time step of a case's modules, in the order of
/// docs/method.md (C.1)–(C.7). With a fluid: the forced fluid step (ibm::forced_step) with the
/// membranes' markers and targets at t^n (C.2, C.2') and the rigid bodies at t^{n+1} (I.14),
/// then the loads on the bodies (I.12) and membranes (C.5), contact (C.7) and the structure
/// advance (C.6). Without one: contact and the structure advance.
#include "velum/config/node.hpp"
#include "velum/core/timer.hpp"
#include "velum/fluid/navier_stokes.hpp"
#include "velum/ibm/forcing.hpp"
#include "velum/ibm/markers.hpp"
#include "velum/ibm/massless.hpp"
#include "velum/ibm/penalty_mass.hpp"
#include "velum/ibm/stress_load.hpp"
#include "velum/ibm/volume_hold.hpp"
#include "velum/sim/body_setup.hpp"
#include "velum/sim/contact.hpp"
#include "velum/sim/membrane_setup.hpp"

#include <memory>
#include <span>
#include <vector>

namespace velum::sim {

/// Per-membrane buffers of the coupling, allocated once (markers of one membrane).
template <int Dim>
struct MarkerWork {
  std::vector<Vec<Dim>> position, velocity;
  std::vector<double> volume;    ///< ΔV_l
  std::vector<Vec<Dim>> load;    ///< −ρ_f F_l ΔV_l on the structure
  std::vector<Vec<Dim>> x_start; ///< node positions before the last structure advance
  std::vector<Vec<Dim>> v_mean;  ///< node velocities averaged over the last advance
  bool have_mean = false;
  typename structure::SolverInterface<Dim>::Snapshot snapshot; ///< state before a trial step
  double work = 0.0; ///< Σ_steps Σ_i F_i^hyd · (x_i^{n+1} − x_i^n): work of the fluid [J(/m)]
  /// A massless membrane (ibm.md (I.24)–(I.26)), per node: X^{n+½}, the velocity u^n there, and
  /// the force F^{n+½} spread into the fluid (empty for the others)
  std::vector<Vec<Dim>> x_half, u_half, force;
  std::vector<ibm::MarkerStencil<Dim>> stencils_half; ///< the kernel stencils at X^{n+½}
  /// coupling = "penalty" (ibm.md (I.28)–(I.30)), per node: the ghosts' positions and velocities
  /// and their springs' stiffness and dashpots (empty for the others)
  std::vector<Vec<Dim>> ghost_y, ghost_v;
  std::vector<double> ghost_k, ghost_c;
  ibm::VolumeHoldWork<Dim> hold; ///< membrane.hold_volume/hold_area: scratch of (I.31)/(I.32)
};

template <int Dim>
class FsiCoupling {
public:
  /// Couples `membranes` and `bodies` (storage that outlives this object and is not resized)
  /// through `fluid` (nullptr: the structure alone, or a case built only to be checked).
  FsiCoupling(std::span<MembraneSetup<Dim>> membranes, std::span<BodySetup<Dim>> bodies,
              fluid::Fluid<Dim>* fluid);

  /// Markers and direct forcing for the membranes and bodies immersed in the fluid on `grid`,
  /// with the `[fluid]` table's forcing (checked_forcing()); `predict_targets`: coupling.targets
  /// = "predicted" (C.2'). Throws velum::Error naming the membrane or body and the first of its
  /// markers outside a non-periodic side of the domain at t = 0 (later steps:
  /// DirectForcing::check_inside). Without a fluid solver (a case being checked) only the
  /// markers are made.
  void immerse(const config::Node& fluid_table, const fluid::GridSpec<Dim>& grid,
               bool predict_targets);
  /// Drives the membranes with the load from the fluid's stresses (coupling.load = "stress",
  /// docs/method/ibm.md (I.20)–(I.21)) on the control surface offset by `delta` [m], in place of
  /// minus the force the forcing spreads (C.5). After immerse().
  void drive_by_stresses(double delta);
  /// Contact between membranes (C.7), held with the load over each step.
  void set_contact(std::unique_ptr<Contact<Dim>> contact) { contact_ = std::move(contact); }

  /// One step: with a fluid, of the fluid's dt, the stages (C.1)–(C.7); without, of `max_dt`,
  /// contact and the structure advance. Returns the dt taken; each stage is timed in `timers`.
  double step(double max_dt, StageTimers& timers);

  /// The fluid's load on each rigid body over the last step (I.12).
  const std::vector<ibm::BodyLoad<Dim>>& body_loads() const { return body_loads_; }
  /// The contact force of the last step per membrane and node (zero when contact is off).
  std::vector<std::vector<Vec<Dim>>>& contact_forces() { return contact_force_; }
  const std::vector<std::vector<Vec<Dim>>>& contact_forces() const { return contact_force_; }
  /// The coupling buffers of each membrane (empty without markers).
  std::vector<MarkerWork<Dim>>& marker_work() { return work_; }
  const std::vector<MarkerWork<Dim>>& marker_work() const { return work_; }
  /// The direct forcing (nullptr: nothing immersed, or no fluid solver) and its markers.
  ibm::DirectForcing<Dim>* forcing() { return forcing_.get(); }
  const ibm::DirectForcing<Dim>* forcing() const { return forcing_.get(); }
  const ibm::Markers<Dim>* markers() const { return markers_.get(); }

private:
  /// (C.2) each membrane's markers, target velocities and volumes at t^n into the marker set.
  void place_membrane_markers();
  /// (C.2') targets from a trial structure step with the last load (coupling.targets).
  void predicted_targets(std::size_t b, double dt);
  /// (I.24)–(I.25) the membranes moved with the fluid, after the predictor (u still holds u^n):
  /// X^{n+½} and the forces there (with a penalty mass, the ghosts' pull (I.28)), spread into the
  /// fluid.
  void spread_massless();
  /// (I.26) after the fluid step: X^{n+1} = X^n + Δt U^{n+½}.
  void move_massless(double dt);
  /// (C.5)–(C.7) the membranes' loads, contact, and their advance over `dt`.
  void advance_membranes(double dt);
  /// The contact forces at the current positions into contact_force_.
  void compute_contact();
  /// compute_contact(), then adds them to each membrane's external forces (structure only).
  void apply_contact();

  std::span<MembraneSetup<Dim>> membranes_;
  std::span<BodySetup<Dim>> bodies_; ///< after the membranes in markers_
  fluid::Fluid<Dim>* fluid_ = nullptr;
  std::unique_ptr<ibm::Markers<Dim>> markers_;
  std::unique_ptr<ibm::DirectForcing<Dim>> forcing_;
  std::vector<MarkerWork<Dim>> work_;
  /// coupling.load = "stress": each membrane's control surface (empty: the forcing's load)
  std::vector<ibm::StressSurface<Dim>> stress_;
  /// The transfers of the massless membranes (nullptr: none)
  std::unique_ptr<ibm::MasslessTransfer<Dim>> massless_;
  std::vector<ibm::BodyLoad<Dim>> body_loads_; ///< (I.12), over the last step
  double h_ = 0.0;                             ///< grid spacing (the IBM needs it uniform)
  bool predict_targets_ = false;               ///< coupling.targets = "predicted"
  /// [contact] between membranes (C.7): the force of the last step per membrane and node, held
  /// with the hydrodynamic load over the step's sub-steps; zero (and unused) when off.
  std::unique_ptr<Contact<Dim>> contact_;
  std::vector<std::vector<Vec<Dim>>> contact_force_;
  std::vector<std::span<const Vec<Dim>>> contact_x_; ///< apply_contact's views, kept allocated
  std::vector<std::span<Vec<Dim>>> contact_f_;
};

} // namespace velum::sim
