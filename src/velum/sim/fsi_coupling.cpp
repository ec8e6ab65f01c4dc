#include "velum/sim/fsi_coupling.hpp"

#include "velum/ibm/forced_step.hpp"
#include "velum/sim/forcing_setup.hpp"

#include <algorithm>
#include <cmath>

namespace velum::sim {

template <int Dim>
FsiCoupling<Dim>::FsiCoupling(std::span<MembraneSetup<Dim>> membranes,
                              std::span<BodySetup<Dim>> bodies, fluid::Fluid<Dim>* fluid)
    : membranes_(membranes), bodies_(bodies), fluid_(fluid) {
  body_loads_.resize(bodies_.size());
  for (const auto& s : membranes_)
    contact_force_.emplace_back(static_cast<std::size_t>(s.model().membrane().n_nodes()));
}

template <int Dim>
void FsiCoupling<Dim>::immerse(const config::Node& fl, const fluid::GridSpec<Dim>& grid,
                               bool predict_targets) {
  const ForcingSetup setup = checked_forcing(fl, grid);
  h_ = setup.h;
  if (fluid_) forcing_ = std::make_unique<ibm::DirectForcing<Dim>>(*fluid_, setup.params);
  markers_ = std::make_unique<ibm::Markers<Dim>>();
  std::size_t most_massless = 0;
  for (auto& s : membranes_) {
    const auto& m = s.model().membrane();
    const auto nn = static_cast<std::size_t>(m.n_nodes());
    MarkerWork<Dim> w;
    if (s.with_fluid) { // no markers of the direct forcing: an empty body keeps the indices
      markers_->add_body(s.name, std::vector<Vec<Dim>>{}, std::vector<double>{});
      w.x_half.resize(nn);
      w.u_half.resize(nn);
      w.force.resize(nn);
      most_massless = std::max(most_massless, nn);
      if (s.penalty) { // (I.28) the ghosts start on the nodes, with their velocities
        w.ghost_y.assign(m.positions().begin(), m.positions().end());
        w.ghost_v.assign(m.velocities().begin(), m.velocities().end());
        w.ghost_k.assign(nn, s.penalty_stiffness);
        w.ghost_c.assign(nn, 0.0);
        if (fluid_) { // (I.30) per node
          const auto& fp = fluid_->params();
          // C μ h^{Dim−2}: the explicit limit of (I.27) on K Δt and on c
          const double limit = massless_dt_estimate<Dim>(1.0, fp.nu * fp.density, h_);
          // The step the default K resolves: run.dt, or the adaptive step's largest.
          const double dt = fp.cfl_target > 0.0 ? fp.dt_max : fp.dt;
          VELUM_CHECK(s.penalty_stiffness > 0.0 || std::isfinite(dt),
                      "membrane '{}': the ghosts' springs are chosen from the largest time step, "
                      "and the adaptive step has none (fluid.dt_max is infinite): set "
                      "fluid.dt_max or membrane.penalty_stiffness",
                      s.name);
          for (std::size_t i = 0; i < nn; ++i) {
            const double mi = m.masses()[i];
            if (s.penalty_stiffness == 0.0)
              w.ghost_k[i] = ibm::default_ghost_stiffness(mi, dt, limit / dt, s.stiffness_max);
            w.ghost_c[i] = ibm::default_ghost_damping(mi, w.ghost_k[i], 0.25 * limit);
          }
        }
      }
    } else {
      markers_->add_body(s.name, mesh::Mesh<Dim>{m.positions(), m.topology_ptr()}, h_);
      const auto n = static_cast<std::size_t>(s.solver->n_markers());
      w.position.resize(n);
      w.velocity.resize(n);
      w.volume.resize(n);
      w.load.resize(n);
    }
    w.x_start.resize(nn);
    w.v_mean.resize(nn);
    work_.push_back(std::move(w));
  }
  if (fluid_ && most_massless > 0)
    massless_ =
        std::make_unique<ibm::MasslessTransfer<Dim>>(*fluid_, setup.params.kernel, most_massless);
  for (auto& b : bodies_) add_body_markers(b, *markers_, h_); // after the membranes'
  // Names membranes as membranes (with or without the solver).
  ibm::check_markers_inside(*markers_, grid, 0.0, static_cast<int>(membranes_.size()));
  predict_targets_ = predict_targets;
}

template <int Dim>
void FsiCoupling<Dim>::drive_by_stresses(double delta) {
  stress_.clear();
  for (auto& s : membranes_) stress_.emplace_back(s.model().membrane().topology(), delta);
}

template <int Dim>
double FsiCoupling<Dim>::step(double max_dt, StageTimers& timers) {
  if (!fluid_) {
    auto scope = timers.scope("structure step");
    if (contact_) {
      for (auto& s : membranes_) s.solver->clear_marker_forces();
      apply_contact();
    }
    for (auto& s : membranes_) s.solver->advance(max_dt);
    return max_dt;
  }
  // (C.7) contact at x^n, held over the step: added to the direct membranes' loads and to the
  // force the others spread.
  if (contact_) {
    auto scope = timers.scope("contact");
    compute_contact();
  }
  // The stages of docs/method.md (C.1)-(C.6) in order: (C.1)-(C.4) the forced fluid step.
  ibm::ForcedStepHooks hooks;
  hooks.place = [this](double t_new) {
    place_membrane_markers();
    if (massless_) spread_massless();
    // Rigid bodies: markers and target velocities at t^{n+1} (method.md (I.14)).
    for (const auto& b : bodies_) b.body.place(*markers_, t_new);
  };
  hooks.timers = &timers;
  const ibm::StepTimes t = ibm::forced_step(*fluid_, forcing_.get(), markers_.get(), hooks);
  for (std::size_t k = 0; k < bodies_.size(); ++k) // (I.12), with the internal-fluid term
    body_loads_[k] = bodies_[k].body.load(*forcing_, *markers_, fluid_->params().density,
                                          t.old_time, t.new_time);
  if (forcing_) {
    auto scope = timers.scope("structure step");
    if (massless_) move_massless(fluid_->dt());
    advance_membranes(fluid_->dt());
  }
  return fluid_->dt();
}

template <int Dim>
void FsiCoupling<Dim>::spread_massless() {
  const double dt = fluid_->dt();
  for (std::size_t b = 0; b < membranes_.size(); ++b) {
    if (!membranes_[b].with_fluid) continue;
    auto& w = work_[b];
    const auto& m = membranes_[b].model().membrane();
    const auto& x = m.positions();
    // (I.24) X^{n+½} = X^n + ½Δt U(X^n), and u^n at X^{n+½} for (I.26).
    w.x_start.assign(x.begin(), x.end());
    massless_->velocity_at(x, w.v_mean);
    for (std::size_t i = 0; i < x.size(); ++i) w.x_half[i] = x[i] + (0.5 * dt) * w.v_mean[i];
    massless_->stencils_at(w.x_half, w.stencils_half); // shared by (I.24)–(I.26)
    massless_->velocity_at(w.stencils_half, w.u_half);
    // (I.25) the membrane's forces at X^{n+½} (every term and the external loads), and the
    // ghosts' pull over the step (I.28)–(I.29), spread.
    membranes_[b].model().compute_forces(w.x_half, w.v_mean, w.force);
    if (membranes_[b].penalty)
      ibm::advance_ghosts<Dim>(x, w.v_mean, m.masses(), w.ghost_k, w.ghost_c, dt,
                               {w.ghost_y, w.ghost_v}, w.force);
    if (contact_) // (C.7) at X^n
      for (std::size_t i = 0; i < x.size(); ++i) w.force[i] += contact_force_[b][i];
    massless_->spread(w.stencils_half, w.force);
  }
}

template <int Dim>
void FsiCoupling<Dim>::move_massless(double dt) {
  for (std::size_t b = 0; b < membranes_.size(); ++b) {
    if (!membranes_[b].with_fluid) continue;
    auto& w = work_[b];
    auto& solver = *membranes_[b].solver;
    auto& m = solver.model().membrane();
    // (I.26) U^{n+½} = I[(u^n + u^{n+1})/2](X^{n+½}); X^{n+1} = X^n + Δt U^{n+½}.
    massless_->velocity_at(w.stencils_half, m.velocities());
    auto& x = m.positions();
    for (std::size_t i = 0; i < x.size(); ++i)
      m.velocities()[i] = 0.5 * (m.velocities()[i] + w.u_half[i]);
    const auto& mb = membranes_[b];
    if (mb.hold_volume || mb.hold_area) // (I.31), (I.32)
      ibm::hold_measures<Dim>(m.topology(), w.x_start,
                              {mb.hold_volume ? std::optional(mb.volume_target) : std::nullopt,
                               mb.hold_area ? std::optional(mb.area_target) : std::nullopt},
                              dt, m.velocities(), w.hold);
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = w.x_start[i] + dt * m.velocities()[i];
      // The fluid's work on the membrane: −F·ΔX, the load it exerts balancing the F it spread.
      w.work -= dot(w.force[i], x[i] - w.x_start[i]);
    }
    w.v_mean.assign(m.velocities().begin(), m.velocities().end());
    w.have_mean = true;
    solver.set_time(solver.time() + dt);
  }
}

template <int Dim>
void FsiCoupling<Dim>::place_membrane_markers() {
  // (C.2) markers and their target velocities from the membranes at t^n.
  for (std::size_t b = 0; b < membranes_.size(); ++b) {
    if (membranes_[b].with_fluid) continue; // (I.24)-(I.26) instead
    auto& s = *membranes_[b].solver;
    auto& w = work_[b];
    s.marker_positions(w.position);
    if (predict_targets_) {
      predicted_targets(b, fluid_->dt());
    } else if (w.have_mean) {
      // (C.2) target: the membrane's mean velocity over the last step, (x^n − x^{n−1})/Δt.
      // The sub-cycled stretching modes oscillate faster than the fluid step; their
      // instantaneous velocity at t^n would alias into the forcing and pump energy into them.
      const auto& cells = s.membrane().topology().cells();
      for (std::size_t l = 0; l < cells.size(); ++l) {
        Vec<Dim> v{};
        for (int i : cells[l]) v += w.v_mean[static_cast<std::size_t>(i)];
        w.velocity[l] = v / static_cast<double>(Dim);
      }
    } else {
      s.marker_velocities(w.velocity);
    }
    s.marker_measures(w.volume);
    for (double& v : w.volume) v *= h_; // method.md (I.6): ΔV = h Δs (2D) or h A (3D)
    markers_->set_body(static_cast<int>(b), w.position, w.velocity, w.volume);
  }
}

template <int Dim>
void FsiCoupling<Dim>::predicted_targets(std::size_t b, double dt) {
  // (C.2') a trial step x^n -> x*^{n+1} under the load of the last step (held in the solver),
  // then back to x^n. Targets are the trial step's mean velocity at its midpoint: the fluid is
  // forced with the velocity the membrane will have over this step, not the last one.
  auto& s = *membranes_[b].solver;
  auto& w = work_[b];
  const auto& x = s.membrane().positions();
  s.save(w.snapshot);
  s.advance(dt);
  for (std::size_t i = 0; i < x.size(); ++i) {
    w.v_mean[i] = (x[i] - w.snapshot.x[i]) / dt;
    w.x_start[i] = 0.5 * (x[i] + w.snapshot.x[i]);
  }
  s.restore(w.snapshot);
  const auto& cells = s.membrane().topology().cells();
  for (std::size_t l = 0; l < cells.size(); ++l) {
    Vec<Dim> v{}, p{};
    for (int i : cells[l]) {
      v += w.v_mean[static_cast<std::size_t>(i)];
      p += w.x_start[static_cast<std::size_t>(i)];
    }
    w.velocity[l] = v / static_cast<double>(Dim);
    w.position[l] = p / static_cast<double>(Dim);
  }
}

template <int Dim>
void FsiCoupling<Dim>::advance_membranes(double h) {
  // (C.5) the load on each membrane is exactly minus the force spread into the fluid:
  // −ρ_f F_l ΔV_l with the same ΔV_l, shared 1/2 (2D) or 1/3 (3D) among the cell's nodes. Or,
  // coupling.load = "stress", each cell's share of the load from the fluid's stresses after the
  // step on the membrane at x^n (I.20)–(I.21), shared the same way.
  const auto F = forcing_->marker_forces();
  const double rho = fluid_->params().density;
  for (std::size_t b = 0; b < membranes_.size(); ++b) {
    if (membranes_[b].with_fluid) continue;
    auto& w = work_[b];
    if (!stress_.empty()) {
      const auto& m = membranes_[b].model().membrane();
      const auto* ns = dynamic_cast<const fluid::NavierStokes<Dim>*>(fluid_);
      VELUM_CHECK(ns != nullptr, "coupling.load = \"stress\" samples the fluid's stresses "
                                 "anywhere; it runs in one process only (not under mpirun)");
      (void)stress_[b].evaluate(*ns, m.positions(), m.velocities(), Vec<Dim>{}, w.load);
    } else {
      const auto first = static_cast<std::size_t>(markers_->body_first[b]);
      for (std::size_t l = 0; l < w.load.size(); ++l)
        w.load[l] = F[first + l] * (-rho * w.volume[l]);
    }
    membranes_[b].solver->set_marker_forces(w.load);
  }
  if (contact_) // (C.7) at x^n (step()), held over the step with the load
    for (std::size_t b = 0; b < membranes_.size(); ++b) {
      if (membranes_[b].with_fluid) continue;
      auto& ext = membranes_[b].model().external_forces();
      for (std::size_t i = 0; i < ext.size(); ++i) ext[i] += contact_force_[b][i];
    }
  for (std::size_t b = 0; b < membranes_.size(); ++b) {
    if (membranes_[b].with_fluid) continue;
    auto& w = work_[b];
    auto& solver = *membranes_[b].solver;
    const auto& x = solver.membrane().positions();
    w.x_start.assign(x.begin(), x.end());
    solver.advance(h); // (C.6) K sub-steps with the load held
    // The load is held over the step, so its work is exactly F·Δx (the power balance); the
    // hydrodynamic part only (the contact force subtracted).
    const auto& ext = solver.model().external_forces();
    const auto& con = contact_force_[b];
    for (std::size_t i = 0; i < x.size(); ++i) {
      w.v_mean[i] = (x[i] - w.x_start[i]) / h;
      w.work += dot(ext[i] - con[i], x[i] - w.x_start[i]);
    }
    w.have_mean = true;
  }
}

template <int Dim>
void FsiCoupling<Dim>::compute_contact() {
  // Views into the membranes' arrays; the vectors keep their capacity (no allocation per step).
  contact_x_.clear();
  contact_f_.clear();
  for (std::size_t b = 0; b < membranes_.size(); ++b) {
    contact_x_.emplace_back(membranes_[b].model().membrane().positions());
    std::fill(contact_force_[b].begin(), contact_force_[b].end(), Vec<Dim>{});
    contact_f_.emplace_back(contact_force_[b]);
  }
  contact_->add_forces(contact_x_, contact_f_);
}

template <int Dim>
void FsiCoupling<Dim>::apply_contact() {
  compute_contact();
  for (std::size_t b = 0; b < membranes_.size(); ++b) {
    auto& ext = membranes_[b].model().external_forces();
    for (std::size_t i = 0; i < ext.size(); ++i) ext[i] += contact_force_[b][i];
  }
}

template class FsiCoupling<2>;
template class FsiCoupling<3>;

} // namespace velum::sim
