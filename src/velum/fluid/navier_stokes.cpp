#include "velum/fluid/navier_stokes.hpp"

#include "velum/core/error.hpp"
#include "velum/core/log.hpp"
#include "velum/fluid/adi_solver.hpp"
#include "velum/fluid/mac_index.hpp"
#include "velum/fluid/stencils.hpp"
#include "velum/fluid/step_size.hpp"
#include "velum/fluid/velocity_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace velum::fluid {

template <int Dim>
NavierStokes<Dim>::NavierStokes(const GridSpec<Dim>& grid, const FluidParams& params)
    : grid_(grid), params_(params), layout_(grid.cells, 1) {
  grid_.validate();
  detail::check_step_params(params_);
  for (int d = 0; d < Dim; ++d) {
    h_[d] = grid_.spacing[d];
    inv_h_[d] = 1.0 / h_[d];
    inv_h2_[d] = inv_h_[d] * inv_h_[d];
  }
  for (int c = 0; c < Dim; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    u_[cc] = Field<Dim>(layout_);
    nl_prev_[cc] = Field<Dim>(layout_);
    if (params_.store_predictor) utilde_[cc] = Field<Dim>(layout_);
    if (params_.track_change) u_old_[cc] = Field<Dim>(layout_);
    force_[cc] = Field<Dim>(layout_);
  }
  p_ = Field<Dim>(layout_);
  phi_ = Field<Dim>(layout_);

  // Face planes for boundary data (allocated once, never in the time loop).
  boundary_ = BoundaryData<Dim>(grid_, layout_, params_.outflow_velocity);
  // Spectral solvers: one per velocity component (CN) and one for the pressure.
  for (int c = 0; c < Dim; ++c) {
    const Box<Dim> b = unknowns(c);
    std::array<int, Dim> n{};
    std::array<Transform, Dim> k{};
    for (int d = 0; d < Dim; ++d) {
      n[d] = b.hi[d] - b.lo[d];
      k[d] = transform_for(grid_, c, d);
    }
    // Also for nu = 0: its buffer holds the right-hand side (F.7), the transform is then skipped.
    if (params_.viscous_solver == ViscousSolver::adi) {
      auto adi = std::make_unique<AdiSolver<Dim>>(n, k, h_);
      adi_[static_cast<std::size_t>(c)] = adi.get();
      visc_[static_cast<std::size_t>(c)] = std::move(adi);
    } else
      visc_[static_cast<std::size_t>(c)] =
          std::make_unique<SpectralSolver<Dim>>(n, k, h_, params_.fft);
  }
  {
    std::array<Transform, Dim> k{};
    for (int d = 0; d < Dim; ++d) k[d] = transform_for(grid_, -1, d);
    poisson_ = std::make_unique<SpectralSolver<Dim>>(grid_.cells, k, h_, params_.fft);
  }
  save_fft_wisdom(params_.fft);
  if (params_.self_test) {
    const double r = poisson_self_test();
    VELUM_CHECK(r <= 1e-10,
                "fluid: the Poisson solver's self-test failed (relative residual {:.3e} > 1e-10); "
                "this is a bug or a broken FFTW installation",
                r);
    logger("fluid")->debug("Poisson self-test: relative residual {:.2e}", r);
  }
}

template <int Dim>
NavierStokes<Dim>::~NavierStokes() = default;

template <int Dim>
std::size_t NavierStokes<Dim>::memory_doubles() const {
  // p, phi; per component u, N^{n-1}, force [, u~] [, u^n]
  const std::size_t fields =
      2 + Dim * (3 + (params_.store_predictor ? 1 : 0) + (params_.track_change ? 1 : 0));
  std::size_t n = fields * layout_.total + poisson_->memory_doubles();
  for (const auto& v : visc_) n += v->memory_doubles();
  for (const auto& face : boundary_.planes())
    for (const auto& b : face) n += b.size();
  return n;
}

template <int Dim>
std::vector<SpectralSolver<Dim>*> NavierStokes<Dim>::spectral_solvers() {
  std::vector<SpectralSolver<Dim>*> s{poisson_.get()};
  for (auto& v : visc_)
    if (auto* sp = dynamic_cast<SpectralSolver<Dim>*>(v.get())) s.push_back(sp);
  return s;
}

// ----------------------------------------------------------------------------------- geometry

template <int Dim>
Vec<Dim> NavierStokes<Dim>::position(int c, const Index& I) const {
  return mac::position(grid_, c, I);
}

template <int Dim>
Box<Dim> NavierStokes<Dim>::points(int c) const {
  return mac::points(grid_, c);
}

template <int Dim>
Box<Dim> NavierStokes<Dim>::unknowns(int c) const {
  return mac::unknowns(grid_, c);
}

template <int Dim>
std::ptrdiff_t NavierStokes<Dim>::cell_buffer_index(const Index& I) const {
  return mac::cell_buffer_index<Dim>(poisson_->row_stride(), grid_.cells, I);
}

// ------------------------------------------------------------------------------ diagnostics

template <int Dim>
double NavierStokes<Dim>::max_divergence() const {
  std::array<const double*, Dim> up{};
  for (int d = 0; d < Dim; ++d) up[d] = u_[static_cast<std::size_t>(d)].data();
  return max_over_box(layout_, points(-1), [&](std::ptrdiff_t idx, const Index&) {
    double div = 0.0;
    for (int d = 0; d < Dim; ++d) div += (up[d][idx + layout_.stride[d]] - up[d][idx]) * inv_h_[d];
    return std::abs(div);
  });
}

template <int Dim>
void NavierStokes<Dim>::compute_umax() {
  for (int c = 0; c < Dim; ++c) {
    const double* uc = u_[static_cast<std::size_t>(c)].data();
    umax_[c] = max_over_box(layout_, points(c), [&](std::ptrdiff_t idx, const Index&) {
      const double v = uc[idx];
      return std::isfinite(v) ? std::abs(v) : std::numeric_limits<double>::infinity();
    });
    if (!std::isfinite(umax_[c])) throw_nonfinite(c);
  }
}

template <int Dim>
void NavierStokes<Dim>::throw_nonfinite(int c) const {
  const Box<Dim> b = points(c);
  Index bad{};
  double val = 0.0;
  bool found = false;
  for_box(layout_, b, [&](std::ptrdiff_t idx, const Index& I) {
    const double v = u_[static_cast<std::size_t>(c)].data()[idx];
#pragma omp critical(velum_fluid_nonfinite)
    if (!found && !std::isfinite(v)) {
      found = true;
      bad = I;
      val = v;
    }
  });
  throw Error(fmt::format(
      "fluid: non-finite velocity u_{} = {} at step {}, t = {:.6g} s, {}. The flow became "
      "unstable: reduce dt (run.dt, or fluid.cfl; last CFL = {:.3g}, diffusion number = {:.3g}), "
      "refine "
      "the grid if the cell Reynolds number |u| h / nu = {:.3g} is large, and check boundary "
      "conditions and body forces",
      "xyz"[c], val, step_, time_, mac::where(grid_, c, bad), stats_.cfl, stats_.diffusion,
      params_.nu > 0 ? stats_.u_max * h_[0] / params_.nu
                     : std::numeric_limits<double>::infinity()));
}

// ------------------------------------------------------------------------------- set-up

template <int Dim>
void NavierStokes<Dim>::set_initial(const VelocityFn& velocity, const ScalarFn& pressure, double t,
                                    bool project_initial) {
  time_ = t;
  step_ = 0;
  have_prev_nl_ = false;
  dt_ = dt_prev_ = 0.0;
  for (int c = 0; c < Dim; ++c) {
    Field<Dim>& f = u_[static_cast<std::size_t>(c)];
    f.fill(0.0);
    // Sample on the points and one ghost layer so outflow tangential data can start from it.
    Box<Dim> b = points(c);
    for (int d = 0; d < Dim; ++d) {
      b.lo[d] -= 1;
      b.hi[d] += 1;
    }
    for_box(layout_, b, [&](std::ptrdiff_t idx, const Index& I) {
      f.data()[idx] = velocity(position(c, I))[c];
    });
  }
  p_.fill(0.0);
  if (pressure)
    for_box(layout_, points(-1), [&](std::ptrdiff_t idx, const Index& I) {
      p_.data()[idx] = pressure(position(-1, I));
    });
  boundary_.update(u_, t, dt_, true);
  boundary_.fill_velocity_ghosts(u_);
  boundary_.fill_scalar_ghosts(p_);
  if (project_initial) {
    poisson_from_divergence(1.0);
    const double* buf = poisson_->buffer();
    for_box(layout_, points(-1), [&](std::ptrdiff_t idx, const Index& I) {
      phi_.data()[idx] = buf[cell_buffer_index(I)];
    });
    boundary_.fill_scalar_ghosts(phi_);
    for (int c = 0; c < Dim; ++c) {
      double* uc = u_[static_cast<std::size_t>(c)].data();
      const std::ptrdiff_t s = layout_.stride[c];
      for_box(layout_, unknowns(c), [&](std::ptrdiff_t idx, const Index&) {
        uc[idx] -= (phi_.data()[idx] - phi_.data()[idx - s]) * inv_h_[c];
      });
    }
    boundary_.fill_velocity_ghosts(u_);
  }
  compute_umax();
  stats_ = StepStats{};
  stats_.time = t;
  update_div_stats();
}

template <int Dim>
void NavierStokes<Dim>::poisson_from_divergence(double scale) {
  // (F.10): the Poisson buffer := L^{-1}(scale D u), row by row (the buffer rows are the cell
  // rows along x). The caller reads the buffer.
  SpectralSolver<Dim>& ps = *poisson_;
  double* buf = ps.buffer();
  std::array<const double*, Dim> up{};
  for (int d = 0; d < Dim; ++d) up[d] = u_[static_cast<std::size_t>(d)].data();
  Vec<Dim> w;
  for (int d = 0; d < Dim; ++d) w[d] = scale * inv_h_[d];
  detail::divergence_rows<Dim>(layout_, points(-1), up, w,
                               [&](const Index& I) { return buf + cell_buffer_index(I); });
  ps.solve(0.0, 1.0);
}

// ------------------------------------------------------------------------------- the stages

template <int Dim>
void NavierStokes<Dim>::predict() {
  if (params_.track_change)
    for (int c = 0; c < Dim; ++c) {
      const auto cc = static_cast<std::size_t>(c);
      std::copy(u_[cc].data(), u_[cc].data() + layout_.total, u_old_[cc].data());
    }
  // Time step and stability numbers from u^n (umax_ was computed at the end of the last step).
  const detail::StepSize size =
      detail::step_size<Dim>(params_, umax_, inv_h_, inv_h2_, dt_prev_, step_);
  dt_ = size.dt;
  const int worst = size.worst;
  stats_.cfl = size.cfl;
  stats_.diffusion = size.diffusion;
  stats_.dt = dt_;
  if (stats_.cfl > params_.cfl_max) {
    const double* uw = u_[static_cast<std::size_t>(worst)].data();
    Index at{};
    double best = -1.0;
    const Box<Dim> b = points(worst);
    for_box(layout_, b, [&](std::ptrdiff_t idx, const Index& I) {
#pragma omp critical(velum_fluid_cfl)
      if (std::abs(uw[idx]) > best) {
        best = std::abs(uw[idx]);
        at = I;
      }
    });
    throw Error(fmt::format("fluid: CFL number {:.3g} exceeds fluid.cfl_max = {:.3g} at step {}, t "
                            "= {:.6g} s (dt = {:.3g} "
                            "s); the largest contribution is |u_{}| = {:.6g} m/s at {}. Reduce "
                            "run.dt, or set fluid.cfl "
                            "(e.g. 0.5) for adaptive stepping, or raise fluid.cfl_max if the flow "
                            "is known to stay stable",
                            stats_.cfl, params_.cfl_max, step_, time_, dt_, "xyz"[worst], best,
                            mac::where(grid_, worst, at)));
  }

  // method (F.7)-(F.8): explicit right-hand side and predictor. AB2 with variable-step weights;
  // forward Euler on the first step.
  const auto [b0, b1] = detail::ab2_weights(have_prev_nl_, dt_, dt_prev_);
  const double nu = params_.nu, dt = dt_;
  const double* pp = p_.data();
  const bool keep_ut = params_.store_predictor;
  const bool delta = delta_form();
  std::array<const double*, Dim> up{};
  for (int d = 0; d < Dim; ++d) up[d] = u_[static_cast<std::size_t>(d)].data();
  for (int c = 0; c < Dim; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    double* nl = nl_prev_[cc].data();
    double* rhs = visc_[cc]->buffer(); // (F.7) goes straight into the CN solver's buffer
    double* ut = keep_ut ? utilde_[cc].data() : nullptr;
    const double f0 = params_.body_force[cc];
    const Box<Dim> ub = unknowns(c);
    detail::predict_cells<Dim>(
        layout_, ub, c, up, pp, nl, rhs, ut, delta, inv_h_, inv_h2_, b0, b1, nu, dt, f0,
        [&](const Index& I) { return detail::solver_index(*visc_[cc], ub, I); });
    clear_force(c); // what the last step's after-viscous stage left
  }
  force_applied_ = false;
  if (delta) boundary_.keep_old();
  boundary_.update(u_, time_ + dt_, dt_, false);
  if (keep_ut) boundary_.fill_velocity_ghosts(utilde_);
}

template <int Dim>
void NavierStokes<Dim>::clear_force(int c) {
  // Zero where forces were written (force_box_, within the storage: force_in and force() keep it
  // there); the whole field where a writer took it whole (force()).
  const auto cc = static_cast<std::size_t>(c);
  double* fc = force_[cc].data();
  for_box_rows(layout_, force_box_[cc], [&](std::ptrdiff_t idx0, const Index&, int len) {
    std::fill(fc + idx0, fc + idx0 + len, 0.0);
  });
  force_box_[cc] = Box<Dim>{};
}

template <int Dim>
const Field<Dim>& NavierStokes<Dim>::predictor(int c) const {
  VELUM_CHECK(params_.store_predictor,
              "fluid: predictor(c) needs FluidParams::store_predictor = true (set it when an "
              "immersed boundary reads the predictor velocity)");
  return utilde_[static_cast<std::size_t>(c)];
}

template <int Dim>
Field<Dim>& NavierStokes<Dim>::force_in(int c, const Box<Dim>& b) {
  force_active_ = true;
  const auto cc = static_cast<std::size_t>(c);
  force_box_[cc] = hull(force_box_[cc], intersect(b, layout_.storage_box()));
  return force_[cc];
}

template <int Dim>
void NavierStokes<Dim>::add_body_force(int c, const ConstView<Dim>& f) {
  double* fc = force(c).data();
  const double* src = f.data();
  for_box(layout_, unknowns(c), [&](std::ptrdiff_t idx, const Index&) { fc[idx] += src[idx]; });
}

template <int Dim>
bool NavierStokes<Dim>::delta_form() const {
  return adi_[0] != nullptr && params_.nu > 0.0;
}

template <int Dim>
void NavierStokes<Dim>::solve_viscous() {
  // method (F.9): (1 - beta L) u* = rhs + dt f + beta B^{n+1}, beta = nu dt / 2, where B^{n+1}
  // holds the boundary data that the homogeneous transform cannot see (F.18). rhs is already in
  // the solver's buffer (predict()).
  const double beta = 0.5 * params_.nu * dt_;
  const bool delta = delta_form();
  for (int c = 0; c < Dim; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    double* uc = u_[cc].data();
    const double dt = dt_;
    const Box<Dim> ub = unknowns(c);
    HelmholtzSolver<Dim>& vs = *visc_[cc];
    double* buf = vs.buffer();
    auto bidx = [&](const Index& I) { return detail::solver_index(vs, ub, I); };
    if (force_active_ && force_box_[cc].size() > 0 && !force_applied_) {
      const double* fc = force_[cc].data();
      const Box<Dim> fbox = intersect(ub, force_box_[cc]); // f = 0 outside
      for_box_rows(layout_, fbox, [&](std::ptrdiff_t idx0, const Index& I, int len) {
        double* __restrict b = buf + bidx(I);
        const double* __restrict f = fc + idx0;
        for (int q = 0; q < len; ++q) b[q] += dt * f[q];
      });
      // Used: a force found after the viscous solve (add_force_to_velocity) starts from zero,
      // so a body force spread before it (a massless membrane's) is not added twice.
      clear_force(c);
    }
    if (beta > 0.0) {
      // (F.29b) with the delta form: beta (B^{n+1} - B^n); predict() added beta L u^n with B^n
      // in the ghosts.
      detail::add_viscous_boundary<Dim>(grid_, boundary_, layout_, ub, 0, c, beta, inv_h2_, delta,
                                        [&](const Index& I) -> double& { return buf[bidx(I)]; });
      if (delta) { // the buffer holds r - (1 - beta L) u^n; u (still u^n) gets the increment
        double* u0 = uc + layout_.offset(ub.lo);
        adi_[cc]->solve_delta(-beta, u0, layout_.stride, u0);
        continue;
      }
      vs.solve_update(-beta, uc + layout_.offset(ub.lo), layout_.stride);
      continue;
    }
    for_box_rows(layout_, ub, [&](std::ptrdiff_t idx0, const Index& I, int len) {
      const double* b = buf + bidx(I);
      std::copy(b, b + len, uc + idx0);
    });
  }
  boundary_.fill_velocity_ghosts(u_);
}

template <int Dim>
void NavierStokes<Dim>::add_force_to_velocity() {
  if (!force_active_) return;
  for (int c = 0; c < Dim; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    double* uc = u_[cc].data();
    const double* fc = force_[cc].data();
    const double dt = dt_;
    const Box<Dim> fbox = intersect(unknowns(c), force_box_[cc]); // f = 0 outside
    for_box_rows(layout_, fbox, [&](std::ptrdiff_t idx0, const Index&, int len) {
      double* __restrict u = uc + idx0;
      const double* __restrict f = fc + idx0;
      for (int q = 0; q < len; ++q) u[q] += dt * f[q];
    });
  }
  force_applied_ = true;
  boundary_.fill_velocity_ghosts(u_);
}

template <int Dim>
void NavierStokes<Dim>::project() {
  // method (F.10)-(F.12). One fused pass over the cell rows reads phi straight from the Poisson
  // buffer (neighbours: wrap on periodic axes, mirror phi_{-1} = phi_0 on Neumann faces (F.13)),
  // updates p by (F.12) in the form p += phi - (nu dt / 2) L phi (L phi = D u* / dt to
  // round-off) and corrects every velocity component of the row (F.11). Each row writes only its
  // own p and u values, so rows run in parallel.
  poisson_from_divergence(1.0 / dt_);
  const double* buf = poisson_->buffer();
  const double cnu = 0.5 * params_.nu * dt_;
  Vec<Dim> k;
  for (int c = 0; c < Dim; ++c) k[c] = dt_ * inv_h_[c];
  std::array<double*, Dim> up{};
  for (int c = 0; c < Dim; ++c) up[c] = u_[static_cast<std::size_t>(c)].data();
  // The buffer holds no ghosts: a neighbour across a periodic axis is the row at the other end.
  auto phi_row = [&](Index J) {
    for (int d = 1; d < Dim; ++d) J[d] = (J[d] + grid_.cells[d]) % grid_.cells[d];
    return buf + cell_buffer_index(J);
  };
  detail::project_cells<Dim>(grid_, layout_, points(-1), 0, phi_row, p_.data(), up, inv_h2_, k,
                             cnu);
  boundary_.fill_velocity_ghosts(u_);
  boundary_.fill_scalar_ghosts(p_);
}

template <int Dim>
void NavierStokes<Dim>::finish_step() {
  time_ += dt_;
  ++step_;
  dt_prev_ = dt_;
  have_prev_nl_ = true;
  scan_velocity(); // max|u_c| and max|D u| in one pass; throws on non-finite velocity
  if (params_.track_change) {
    double change = 0.0;
    for (int c = 0; c < Dim; ++c) {
      const double* un = u_[static_cast<std::size_t>(c)].data();
      const double* uo = u_old_[static_cast<std::size_t>(c)].data();
      change =
          std::max(change, max_over_box(layout_, points(c), [&](std::ptrdiff_t idx, const Index&) {
                     return std::abs(un[idx] - uo[idx]);
                   }));
    }
    stats_.change_rate = change / dt_;
  }
  stats_.step = step_;
  stats_.time = time_;
  div_stats_from(max_div_);
}

template <int Dim>
void NavierStokes<Dim>::scan_velocity() {
  // One read of each component over the cells gives both max|u_c| (cell faces I_c = 0..n_c-1)
  // and max|D u|; the extra boundary plane I_c = n_c of non-periodic axes is scanned separately.
  std::array<const double*, Dim> up{};
  for (int d = 0; d < Dim; ++d) up[d] = u_[static_cast<std::size_t>(d)].data();
  const std::array<double, Dim + 1> m = scan_cells<Dim>(grid_, layout_, up, inv_h_);
  for (int c = 0; c < Dim; ++c) {
    umax_[c] = m[static_cast<std::size_t>(c)];
    if (!grid_.periodic(c)) { // the last face plane of component c
      Box<Dim> b = points(c);
      b.lo[c] = grid_.cells[c];
      const double* uc = up[c];
      umax_[c] = std::max(umax_[c], max_over_box(layout_, b, [&](std::ptrdiff_t idx, const Index&) {
                            const double v = uc[idx];
                            return std::isfinite(v) ? std::abs(v)
                                                    : std::numeric_limits<double>::infinity();
                          }));
    }
    if (!std::isfinite(umax_[c])) throw_nonfinite(c);
  }
  max_div_ = std::isfinite(m[Dim]) ? m[Dim] : max_divergence();
}

template <int Dim>
void NavierStokes<Dim>::update_div_stats() {
  div_stats_from(max_divergence());
}

template <int Dim>
void NavierStokes<Dim>::div_stats_from(double max_div) {
  detail::set_div_stats<Dim>(stats_, umax_, max_div, h_);
}

template <int Dim>
void NavierStokes<Dim>::refresh() {
  boundary_.fill_velocity_ghosts(u_);
  boundary_.fill_scalar_ghosts(p_);
  compute_umax();
  update_div_stats();
}

template <int Dim>
std::string NavierStokes<Dim>::progress() const {
  return fmt::format("step {}  t {:.6g} s  dt {:.3g} s  CFL {:.3f}  diff {:.3g}  max|div u| {:.2e} "
                     "1/s (h/U: {:.1e})",
                     stats_.step, stats_.time, stats_.dt, stats_.cfl, stats_.diffusion,
                     stats_.max_div, stats_.div_number);
}

template <int Dim>
void NavierStokes<Dim>::step() {
  predict();
  solve_viscous();
  project();
  finish_step();
}

template class NavierStokes<2>;
template class NavierStokes<3>;

} // namespace velum::fluid
