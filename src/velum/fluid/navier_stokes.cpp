#include "velum/fluid/navier_stokes.hpp"

#include "velum/core/error.hpp"
#include "velum/core/log.hpp"
#include "velum/fluid/adi_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

namespace velum::fluid {

namespace {

/// Values per x-y plane tile of the predictor's sweep (for_box_rows_tiled): 15 rows of 256
/// cells (4096 / the 259-value row stride), so the tiles of the planes k-1..k+1 that the
/// stencils (F.6) read stay in a core's L2 (docs/method/fluid.md §9, "Tiled predictor sweep": -8 to
/// -13 % predictor time on 256 x 128 x 128; 2048 and 8192 gain less, and the projection's
/// pass got 7 % slower tiled, so it is not).
constexpr std::ptrdiff_t kPredictorTile = 4096;

bool dirichlet_type(BcType t) {
  return t == BcType::wall || t == BcType::inflow || t == BcType::outflow;
}

/// Transform along axis d for component c (c = -1: pressure), docs/method/fluid.md §5.
template <int Dim>
Transform transform_for(const GridSpec<Dim>& g, int c, int d) {
  if (g.periodic(d)) return Transform::periodic;
  if (c == -1) return Transform::neumann_neumann;    // method (F.10): dp/dn = 0 on every face
  if (c == d) return Transform::dirichlet_nodes;     // normal component known on the face
  const bool lo = dirichlet_type(g.face(d, 0).type); // tangential: Dirichlet unless slip
  const bool hi = dirichlet_type(g.face(d, 1).type);
  if (lo && hi) return Transform::dirichlet_dirichlet;
  if (!lo && !hi) return Transform::neumann_neumann;
  return lo ? Transform::dirichlet_neumann : Transform::neumann_dirichlet;
}

/// Position of point I of box ub (the unknowns of a component) in its solver's buffer.
template <int Dim, class Index>
std::ptrdiff_t solver_index(const HelmholtzSolver<Dim>& s, const Box<Dim>& ub, const Index& I) {
  std::ptrdiff_t row = 0;
  for (int d = Dim - 1; d >= 1; --d) row = row * (ub.hi[d] - ub.lo[d]) + (I[d] - ub.lo[d]);
  return row * s.row_stride() + (I[0] - ub.lo[0]);
}

/// The predictor kernel (F.5)-(F.8) for component C on one x-row, with the component a template
/// parameter so the d-loops resolve at compile time and the inner loop vectorises (UT: store the
/// predictor; a template parameter, as a run-time branch in the loop blocks vectorisation).
template <int Dim, int C, bool UT, bool DELTA>
void predict_row(const std::array<const double*, Dim>& u, const double* __restrict p,
                 double* __restrict nl, double* __restrict rhs, double* __restrict ut,
                 const std::array<std::ptrdiff_t, Dim>& s, const Vec<Dim>& ih, const Vec<Dim>& ih2,
                 double b0, double b1, double nu, double dt, double f0, std::ptrdiff_t idx0,
                 std::ptrdiff_t bi0, int len) {
  const double* __restrict uc = u[C];
  const std::ptrdiff_t sc = s[C];
  // The averaging weights 1/2 (squared: 1/4) and 1/4 are folded into ih/4: scaling by a power
  // of two is exact, so (F.6) gives the same digits as with the weights applied first (except
  // where a product under- or overflows, |u| below ~1e-154 or above ~1e153).
  Vec<Dim> q4;
  for (int d = 0; d < Dim; ++d) q4[d] = 0.25 * ih[d];
  for (int q = 0; q < len; ++q) {
    const std::ptrdiff_t i = idx0 + q;
    double n = 0.0, lu = 0.0;
    for (int d = 0; d < Dim; ++d) { // unrolled: Dim and C are constants
      const std::ptrdiff_t sd = s[d];
      if (d == C) {
        const double hi = uc[i] + uc[i + sd];
        const double lo = uc[i - sd] + uc[i];
        n += (hi * hi - lo * lo) * q4[d];
      } else {
        const double* __restrict ud = u[d];
        const double hi = (uc[i] + uc[i + sd]) * (ud[i + sd - sc] + ud[i + sd]);
        const double lo = (uc[i - sd] + uc[i]) * (ud[i - sc] + ud[i]);
        n += (hi - lo) * q4[d];
      }
      lu += (uc[i - sd] - 2.0 * uc[i] + uc[i + sd]) * ih2[d];
    }
    const double gp = (p[i] - p[i - sc]) * ih[C];
    const double ex = -(b0 * n + b1 * nl[i]) - gp + 0.5 * nu * lu + f0;
    if constexpr (DELTA) {
      // (F.29b): the factorised solve's right-hand side r - (1 - beta L_h) u^n, less the
      // boundary terms solve_viscous() adds: dt ex + beta L u^n (beta = nu dt / 2).
      const double r = dt * ex + 0.5 * dt * nu * lu;
      rhs[bi0 + q] = r;
      if constexpr (UT) ut[i] = uc[i] + r;
    } else {
      const double r = uc[i] + dt * ex;
      rhs[bi0 + q] = r;
      if constexpr (UT) ut[i] = r + 0.5 * dt * nu * lu;
    }
    nl[i] = n;
  }
}

} // namespace

template <int Dim>
NavierStokes<Dim>::NavierStokes(const GridSpec<Dim>& grid, const FluidParams& params)
    : grid_(grid), params_(params), layout_(grid.cells, 1) {
  grid_.validate();
  VELUM_CHECK(params_.nu >= 0.0 && std::isfinite(params_.nu),
              "fluid: nu = {} m^2/s; the kinematic viscosity must be >= 0", params_.nu);
  VELUM_CHECK(params_.cfl_max > 0.0, "fluid: cfl_max = {} must be positive", params_.cfl_max);
  if (params_.cfl_target > 0.0) {
    VELUM_CHECK(params_.cfl_target <= params_.cfl_max,
                "fluid: cfl_target = {} exceeds cfl_max = {}; lower cfl_target", params_.cfl_target,
                params_.cfl_max);
    VELUM_CHECK(params_.dt_max > 0.0, "fluid: dt_max = {} s must be positive", params_.dt_max);
  } else {
    VELUM_CHECK(params_.dt > 0.0 && std::isfinite(params_.dt),
                "fluid: dt = {} s; give a positive fixed dt or set fluid.cfl > 0 for adaptive "
                "stepping",
                params_.dt);
  }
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
    force_[cc] = Field<Dim>(layout_);
  }
  p_ = Field<Dim>(layout_);
  phi_ = Field<Dim>(layout_);

  // Face planes for boundary data (allocated once, never in the time loop).
  for (int d = 0; d < Dim; ++d) {
    std::ptrdiff_t s = 1;
    for (int e = 0; e < Dim; ++e) {
      if (e == d) {
        plane_stride_[d][e] = 0;
        continue;
      }
      plane_stride_[d][e] = s;
      s *= layout_.ext[e];
    }
    for (int side = 0; side < 2; ++side) {
      if (grid_.periodic(d)) continue;
      for (int c = 0; c < Dim; ++c)
        bvals_[face_index(d, side)][static_cast<std::size_t>(c)].assign(static_cast<std::size_t>(s),
                                                                        0.0);
    }
  }

  bvals_old_ = bvals_;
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
  // p, phi; per component u, N^{n-1}, force [, u~]
  const std::size_t fields = 2 + Dim * (3 + (params_.store_predictor ? 1 : 0));
  std::size_t n = fields * layout_.total + poisson_->memory_doubles();
  for (const auto& v : visc_) n += v->memory_doubles();
  for (const auto& face : bvals_)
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
  Vec<Dim> x;
  for (int d = 0; d < Dim; ++d) x[d] = grid_.origin[d] + (I[d] + (d == c ? 0.0 : 0.5)) * h_[d];
  return x;
}

template <int Dim>
Box<Dim> NavierStokes<Dim>::points(int c) const {
  Box<Dim> b;
  for (int d = 0; d < Dim; ++d) {
    b.lo[d] = 0;
    b.hi[d] = grid_.cells[d] + ((d == c && !grid_.periodic(d)) ? 1 : 0);
  }
  return b;
}

template <int Dim>
Box<Dim> NavierStokes<Dim>::unknowns(int c) const {
  Box<Dim> b = points(-1);
  if (c >= 0 && !grid_.periodic(c)) b.lo[c] = 1; // faces 1..n-1; faces 0 and n are boundary data
  return b;
}

template <int Dim>
std::string NavierStokes<Dim>::where(int c, const Index& I) const {
  const Vec<Dim> x = position(c, I);
  if constexpr (Dim == 2)
    return fmt::format("(i, j) = ({}, {}), (x, y) = ({:.6g}, {:.6g}) m", I[0], I[1], x[0], x[1]);
  else
    return fmt::format("(i, j, k) = ({}, {}, {}), (x, y, z) = ({:.6g}, {:.6g}, {:.6g}) m", I[0],
                       I[1], I[2], x[0], x[1], x[2]);
}

// ------------------------------------------------------------------------- boundary handling

template <int Dim>
bool NavierStokes<Dim>::dirichlet_tangential(int face) const {
  return dirichlet_type(grid_.bc[static_cast<std::size_t>(face)].type);
}

template <int Dim>
std::size_t NavierStokes<Dim>::plane_index(int face, const Index& I) const {
  const int d = face / 2;
  std::ptrdiff_t o = 0;
  for (int e = 0; e < Dim; ++e) o += (I[e] + layout_.g) * plane_stride_[d][e];
  return static_cast<std::size_t>(o);
}

template <int Dim>
double& NavierStokes<Dim>::bval(int face, int c, const Index& I) {
  return bvals_[face][static_cast<std::size_t>(c)][plane_index(face, I)];
}
template <int Dim>
double NavierStokes<Dim>::bval(int face, int c, const Index& I) const {
  return const_cast<NavierStokes*>(this)->bval(face, c, I);
}

template <int Dim>
void NavierStokes<Dim>::fill_velocity_ghosts(std::array<Field<Dim>, Dim>& f) const {
  // method §4: (1) normal components on non-periodic faces take their boundary data,
  // (2) tangential ghosts mirror about the face (Dirichlet: 2g - u_0, slip: u_0) (F.14)-(F.15),
  // (3) periodic axes copy last, over the whole stored plane, so edges and corners are right.
  for (int c = 0; c < Dim; ++c) {
    if (grid_.periodic(c)) continue;
    double* uc = f[static_cast<std::size_t>(c)].data();
    const std::ptrdiff_t s = layout_.stride[c];
    const int n = grid_.cells[c];
    for (int side = 0; side < 2; ++side) {
      const int face = face_index(c, side);
      Box<Dim> b = points(c);
      b.lo[c] = side == 0 ? 0 : n;
      b.hi[c] = b.lo[c] + 1;
      for_box(layout_, b, [&](std::ptrdiff_t idx, const Index& I) {
        uc[idx] = bval(face, c, I);
        const std::ptrdiff_t out = side == 0 ? -s : s; // outward neighbour (ghost)
        uc[idx + out] = 2.0 * uc[idx] - uc[idx - out];
      });
    }
  }
  for (int c = 0; c < Dim; ++c) {
    double* uc = f[static_cast<std::size_t>(c)].data();
    for (int d = 0; d < Dim; ++d) {
      if (d == c || grid_.periodic(d)) continue;
      const std::ptrdiff_t s = layout_.stride[d];
      const int n = grid_.cells[d];
      for (int side = 0; side < 2; ++side) {
        const int face = face_index(d, side);
        const bool dir = dirichlet_tangential(face);
        Box<Dim> b = points(c);
        b.lo[d] = side == 0 ? -1 : n; // the ghost layer
        b.hi[d] = b.lo[d] + 1;
        const std::ptrdiff_t in = side == 0 ? s : -s; // towards the first interior value
        for_box(layout_, b, [&](std::ptrdiff_t idx, const Index& I) {
          uc[idx] = dir ? 2.0 * bval(face, c, I) - uc[idx + in] : uc[idx + in];
          if (side == 1) uc[idx + s] = uc[idx]; // the spare layer n+1: never read by stencils
        });
      }
    }
  }
  for (int c = 0; c < Dim; ++c) {
    double* uc = f[static_cast<std::size_t>(c)].data();
    for (int d = 0; d < Dim; ++d) {
      if (!grid_.periodic(d)) continue;
      const int n = grid_.cells[d];
      const std::ptrdiff_t s = layout_.stride[d];
      for (int gi : {-1, n, n + 1}) {
        Box<Dim> b = layout_.storage_box();
        b.lo[d] = gi;
        b.hi[d] = gi + 1;
        const int src = ((gi % n) + n) % n;
        const std::ptrdiff_t shift = static_cast<std::ptrdiff_t>(src - gi) * s;
        for_box(layout_, b, [&](std::ptrdiff_t idx, const Index&) { uc[idx] = uc[idx + shift]; });
      }
    }
  }
}

template <int Dim>
void NavierStokes<Dim>::fill_scalar_ghosts(Field<Dim>& f) const {
  // Cell-centred scalars (p, phi): zero normal gradient on non-periodic faces (F.13), wrap on
  // periodic axes.
  double* a = f.data();
  for (int d = 0; d < Dim; ++d) {
    const int n = grid_.cells[d];
    const std::ptrdiff_t s = layout_.stride[d];
    for (int gi : {-1, n, n + 1}) {
      Box<Dim> b = layout_.storage_box();
      b.lo[d] = gi;
      b.hi[d] = gi + 1;
      const int src = grid_.periodic(d) ? ((gi % n) + n) % n : (gi < 0 ? 0 : n - 1);
      const std::ptrdiff_t shift = static_cast<std::ptrdiff_t>(src - gi) * s;
      for_box(layout_, b, [&](std::ptrdiff_t idx, const Index&) { a[idx] = a[idx + shift]; });
    }
  }
}

template <int Dim>
void NavierStokes<Dim>::update_boundary_values(double t_new, bool initial) {
  // method §4: boundary data at t^{n+1}. Walls and slip faces are fixed; inflow is evaluated at
  // t^{n+1}; outflow advances the convective equation (F.16) explicitly from u^n.
  for (int d = 0; d < Dim; ++d) {
    if (grid_.periodic(d)) continue;
    const int n = grid_.cells[d];
    const std::ptrdiff_t s = layout_.stride[d];
    for (int side = 0; side < 2; ++side) {
      const int face = face_index(d, side);
      const FaceBc<Dim>& bc = grid_.bc[static_cast<std::size_t>(face)];
      const double x_face = grid_.origin[d] + (side == 0 ? 0.0 : n * h_[d]);
      double uc_speed = 0.0;
      if (bc.type == BcType::outflow && !initial) {
        if (params_.outflow_velocity > 0.0) {
          uc_speed = params_.outflow_velocity;
        } else { // mean outward normal velocity over the face at t^n
          Box<Dim> b = points(d);
          b.lo[d] = side == 0 ? 0 : n;
          b.hi[d] = b.lo[d] + 1;
          const double* ud = u_[static_cast<std::size_t>(d)].data();
          const double sum =
              sum_over_box(layout_, b, [&](std::ptrdiff_t idx, const Index&) { return ud[idx]; });
          uc_speed = std::max(0.0, (side == 0 ? -sum : sum) / static_cast<double>(b.size()));
        }
      }
      for (int c = 0; c < Dim; ++c) {
        Box<Dim> b = points(c);
        const double* uc = u_[static_cast<std::size_t>(c)].data();
        if (c == d) { // normal component: the boundary face itself
          b.lo[d] = side == 0 ? 0 : n;
        } else { // tangential: indexed by the ghost layer
          b.lo[d] = side == 0 ? -1 : n;
        }
        b.hi[d] = b.lo[d] + 1;
        const std::ptrdiff_t in = side == 0 ? s : -s;
        for_box(layout_, b, [&](std::ptrdiff_t idx, const Index& I) {
          double& g = bval(face, c, I);
          switch (bc.type) {
          case BcType::wall:
            g = (c == d) ? 0.0 : bc.velocity[c];
            break;
          case BcType::slip:
            g = 0.0;
            break;
          case BcType::inflow: {
            if (bc.profile) {
              Vec<Dim> x = position(c, I);
              x[d] = x_face;
              g = bc.profile(x, t_new)[c];
            } else {
              g = bc.velocity[c];
            }
            break;
          }
          case BcType::outflow: {
            if (initial) { // start from the initial field: the face value or the mirror average
              g = (c == d) ? uc[idx] : 0.5 * (uc[idx] + uc[idx + in]);
            } else if (c == d) { // (F.16): upwind difference over h
              const double coef = std::min(1.0, uc_speed * dt_ * inv_h_[d]);
              g = uc[idx] - coef * (uc[idx] - uc[idx + in]);
            } else { // (F.16): boundary value to first interior value is h/2
              const double coef = std::min(1.0, 2.0 * uc_speed * dt_ * inv_h_[d]);
              g = g - coef * (g - uc[idx + in]);
            }
            break;
          }
          case BcType::periodic:
            break;
          }
        });
      }
    }
  }
  correct_outflow_flux();
}

template <int Dim>
void NavierStokes<Dim>::correct_outflow_flux() {
  // method (F.17): add one uniform normal velocity to all outflow faces so that the net flux
  // through the boundary is zero and the Neumann Poisson problem is solvable.
  double q_in = 0.0, q_abs = 0.0, a_out = 0.0, q_out = 0.0;
  for (int d = 0; d < Dim; ++d) {
    if (grid_.periodic(d)) continue;
    double da = 1.0;
    for (int e = 0; e < Dim; ++e)
      if (e != d) da *= h_[e];
    for (int side = 0; side < 2; ++side) {
      const int face = face_index(d, side);
      Box<Dim> b = points(d);
      b.lo[d] = side == 0 ? 0 : grid_.cells[d];
      b.hi[d] = b.lo[d] + 1;
      const double sum = sum_over_box(
          layout_, b, [&](std::ptrdiff_t, const Index& I) { return bval(face, d, I); });
      const double inward = (side == 0 ? sum : -sum) * da;
      if (grid_.bc[static_cast<std::size_t>(face)].type == BcType::outflow) {
        q_out -= inward;
        a_out += static_cast<double>(b.size()) * da;
      } else {
        q_in += inward;
        q_abs += sum_over_box(
                     layout_, b,
                     [&](std::ptrdiff_t, const Index& I) { return std::abs(bval(face, d, I)); }) *
                 da;
      }
    }
  }
  if (a_out == 0.0) {
    VELUM_CHECK(std::abs(q_in) <= 1e-12 * q_abs + 1e-300,
                "fluid: the inflow faces carry a net volume flux of {:.6g} m^{}/s into a domain "
                "with no outflow face; an incompressible fluid cannot accept it. Make a face "
                "'outflow' or balance the inflow profiles",
                q_in, Dim);
    return;
  }
  const double delta = (q_in - q_out) / a_out;
  for (int d = 0; d < Dim; ++d) {
    if (grid_.periodic(d)) continue;
    for (int side = 0; side < 2; ++side) {
      const int face = face_index(d, side);
      if (grid_.bc[static_cast<std::size_t>(face)].type != BcType::outflow) continue;
      Box<Dim> b = points(d);
      b.lo[d] = side == 0 ? 0 : grid_.cells[d];
      b.hi[d] = b.lo[d] + 1;
      const double sgn = side == 0 ? -1.0 : 1.0;
      for_box(layout_, b, [&](std::ptrdiff_t, const Index& I) { bval(face, d, I) += sgn * delta; });
    }
  }
}

// ------------------------------------------------------------------------------- operators

template <int Dim>
double NavierStokes<Dim>::laplacian(const Field<Dim>& f, std::ptrdiff_t idx) const {
  // method (F.6)
  const double* a = f.data();
  double l = 0.0;
  for (int d = 0; d < Dim; ++d) {
    const std::ptrdiff_t s = layout_.stride[d];
    l += (a[idx - s] - 2.0 * a[idx] + a[idx + s]) * inv_h2_[d];
  }
  return l;
}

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
      "xyz"[c], val, step_, time_, where(c, bad), stats_.cfl, stats_.diffusion,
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
  update_boundary_values(t, true);
  fill_velocity_ghosts(u_);
  fill_scalar_ghosts(p_);
  if (project_initial) {
    poisson_from_divergence(1.0);
    const double* buf = poisson_->buffer();
    for_box(layout_, points(-1), [&](std::ptrdiff_t idx, const Index& I) {
      phi_.data()[idx] = buf[cell_buffer_index(I)];
    });
    fill_scalar_ghosts(phi_);
    for (int c = 0; c < Dim; ++c) {
      double* uc = u_[static_cast<std::size_t>(c)].data();
      const std::ptrdiff_t s = layout_.stride[c];
      for_box(layout_, unknowns(c), [&](std::ptrdiff_t idx, const Index&) {
        uc[idx] -= (phi_.data()[idx] - phi_.data()[idx - s]) * inv_h_[c];
      });
    }
    fill_velocity_ghosts(u_);
  }
  compute_umax();
  stats_ = StepStats{};
  stats_.time = t;
  update_div_stats();
}

template <int Dim>
std::ptrdiff_t NavierStokes<Dim>::cell_buffer_index(const Index& I) const {
  std::ptrdiff_t row = 0; // the solver buffer's rows along x are row_stride() apart
  for (int d = Dim - 1; d >= 1; --d) row = row * grid_.cells[d] + I[d];
  const std::ptrdiff_t bi = row * poisson_->row_stride() + I[0];
  return bi;
}

template <int Dim>
void NavierStokes<Dim>::poisson_from_divergence(double scale) {
  // (F.10): the Poisson buffer := L^{-1}(scale D u), row by row (the buffer rows are the cell
  // rows along x). The caller reads the buffer.
  SpectralSolver<Dim>& ps = *poisson_;
  double* buf = ps.buffer();
  std::array<const double*, Dim> up{};
  for (int d = 0; d < Dim; ++d) up[d] = u_[static_cast<std::size_t>(d)].data();
  const auto st = layout_.stride;
  Vec<Dim> w;
  for (int d = 0; d < Dim; ++d) w[d] = scale * inv_h_[d];
  for_box_rows(layout_, points(-1), [&](std::ptrdiff_t idx0, const Index& I, int len) {
    double* __restrict b = buf + cell_buffer_index(I);
    for (int q = 0; q < len; ++q) {
      const std::ptrdiff_t idx = idx0 + q;
      double div = 0.0;
      for (int d = 0; d < Dim; ++d) div += (up[d][idx + st[d]] - up[d][idx]) * w[d];
      b[q] = div;
    }
  });
  ps.solve(0.0, 1.0);
}

template <int Dim>
double NavierStokes<Dim>::poisson_self_test() {
  // Random zero-mean right-hand side b, x = L^{-1} b, residual ||L x - b|| / ||b||.
  SpectralSolver<Dim>& ps = *poisson_;
  double* buf = ps.buffer();
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  const std::size_t n = ps.size();
  const auto n0 = static_cast<std::size_t>(grid_.cells[0]);
  auto at = [&](std::size_t q) -> double& { // unknown q (x fastest) in the padded buffer
    return buf[q % n0 + q / n0 * static_cast<std::size_t>(ps.row_stride())];
  };
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) mean += (at(i) = dist(rng));
  mean /= static_cast<double>(n);
  if (ps.has_null_space())
    for (std::size_t i = 0; i < n; ++i) at(i) -= mean;
  // p_ serves as scratch for b: the self-test runs before the initial condition is set; p is
  // saved and restored so calling it later is harmless.
  std::vector<double> saved_p(p_.data(), p_.data() + layout_.total);
  std::vector<double> saved_phi(phi_.data(), phi_.data() + layout_.total);
  auto lin = [&](const Index& I) { return cell_buffer_index(I); };
  for_box(layout_, points(-1),
          [&](std::ptrdiff_t idx, const Index& I) { p_.data()[idx] = buf[lin(I)]; });
  ps.solve(0.0, 1.0);
  for_box(layout_, points(-1),
          [&](std::ptrdiff_t idx, const Index& I) { phi_.data()[idx] = buf[lin(I)]; });
  fill_scalar_ghosts(phi_);
  const double* b = p_.data();
  const double r2 = sum_over_box(layout_, points(-1), [&](std::ptrdiff_t idx, const Index&) {
    const double r = laplacian(phi_, idx) - b[idx];
    return r * r;
  });
  const double b2 = sum_over_box(layout_, points(-1),
                                 [&](std::ptrdiff_t idx, const Index&) { return b[idx] * b[idx]; });
  std::copy(saved_p.begin(), saved_p.end(), p_.data());
  std::copy(saved_phi.begin(), saved_phi.end(), phi_.data());
  return std::sqrt(r2 / b2);
}

// ------------------------------------------------------------------------------- the stages

template <int Dim>
void NavierStokes<Dim>::predict() {
  // Time step and stability numbers from u^n (umax_ was computed at the end of the last step).
  double rate = 0.0;
  int worst = 0;
  for (int d = 0; d < Dim; ++d) {
    rate += umax_[d] * inv_h_[d];
    if (umax_[d] * inv_h_[d] > umax_[worst] * inv_h_[worst]) worst = d;
  }
  if (params_.cfl_target > 0.0) {
    double dt = rate > 0.0 ? params_.cfl_target / rate : params_.dt_max;
    dt = std::min(dt, params_.dt_max);
    if (dt_prev_ > 0.0) dt = std::min(dt, params_.dt_growth * dt_prev_);
    VELUM_CHECK(std::isfinite(dt) && dt > 0.0,
                "fluid: adaptive dt is undefined at step {} (the fluid is at rest and dt_max is "
                "infinite); set fluid dt_max",
                step_);
    dt_ = dt;
  } else {
    dt_ = params_.dt;
  }
  double diff = 0.0;
  for (int d = 0; d < Dim; ++d) diff += inv_h2_[d];
  stats_.cfl = dt_ * rate;
  stats_.diffusion = params_.nu * dt_ * diff;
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
                            where(worst, at)));
  }

  // method (F.7)-(F.8): explicit right-hand side and predictor. AB2 with variable-step weights;
  // forward Euler on the first step.
  double b0 = 1.0, b1 = 0.0;
  if (have_prev_nl_ && dt_prev_ > 0.0) {
    const double r = dt_ / dt_prev_;
    b0 = 1.0 + 0.5 * r;
    b1 = -0.5 * r;
  }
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
    auto rowfn = [&](std::ptrdiff_t idx0, const Index& I, int len) {
      const std::ptrdiff_t bi = solver_index(*visc_[cc], ub, I);
      auto row = [&]<int C>() {
        auto call = [&]<bool UT, bool DELTA>() {
          predict_row<Dim, C, UT, DELTA>(up, pp, nl, rhs, ut, layout_.stride, inv_h_, inv_h2_, b0,
                                         b1, nu, dt, f0, idx0, bi, len);
        };
        if (ut && delta)
          call.template operator()<true, true>();
        else if (ut)
          call.template operator()<true, false>();
        else if (delta)
          call.template operator()<false, true>();
        else
          call.template operator()<false, false>();
      };
      if (c == 0) row.template operator()<0>();
      if (c == 1) row.template operator()<1>();
      if constexpr (Dim == 3)
        if (c == 2) row.template operator()<Dim - 1>();
    };
    for_box_rows_tiled(layout_, ub, kPredictorTile, rowfn);
    // Zero where the last step's forces were (force_box_, within the storage: force_in and
    // force() keep it there); the whole field where a writer took it whole (force()).
    double* fc = force_[cc].data();
    for_box_rows(layout_, force_box_[cc], [&](std::ptrdiff_t idx0, const Index&, int len) {
      std::fill(fc + idx0, fc + idx0 + len, 0.0);
    });
    force_box_[cc] = Box<Dim>{};
  }
  force_applied_ = false;
  if (delta) bvals_old_ = bvals_; // same sizes every step: copies, no allocation
  update_boundary_values(time_ + dt_, false);
  if (keep_ut) fill_velocity_ghosts(utilde_);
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
    auto bidx = [&](const Index& I) { return solver_index(vs, ub, I); };
    if (force_active_ && force_box_[cc].size() > 0 && !force_applied_) {
      const double* fc = force_[cc].data();
      const Box<Dim> fbox = intersect(ub, force_box_[cc]); // f = 0 outside
      for_box_rows(layout_, fbox, [&](std::ptrdiff_t idx0, const Index& I, int len) {
        double* __restrict b = buf + bidx(I);
        const double* __restrict f = fc + idx0;
        for (int q = 0; q < len; ++q) b[q] += dt * f[q];
      });
    }
    if (beta > 0.0) {
      for (int d = 0; d < Dim; ++d) {
        if (grid_.periodic(d)) continue;
        const int n = grid_.cells[d];
        for (int side = 0; side < 2; ++side) {
          const int face = face_index(d, side);
          double w = 0.0; // weight of the boundary value in the first unknown's stencil
          Box<Dim> b = ub;
          if (c == d) {
            w = inv_h2_[d];
            b.lo[d] = side == 0 ? 1 : n - 1;
          } else if (dirichlet_tangential(face)) {
            w = 2.0 * inv_h2_[d];
            b.lo[d] = side == 0 ? 0 : n - 1;
          } else {
            continue; // slip: homogeneous Neumann, nothing to add
          }
          b.hi[d] = b.lo[d] + 1;
          // (F.29b) with the delta form: beta (B^{n+1} - B^n); predict() added beta L u^n with
          // B^n in the ghosts.
          const std::vector<double>* before =
              delta ? &bvals_old_[static_cast<std::size_t>(face)][cc] : nullptr;
          for_box(layout_, b, [&](std::ptrdiff_t, const Index& I) {
            const double old_value = before ? (*before)[plane_index(face, I)] : 0.0;
            buf[bidx(I)] += beta * w * (bval(face, c, I) - old_value);
          });
        }
      }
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
  fill_velocity_ghosts(u_);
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
  fill_velocity_ghosts(u_);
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
  double* pp = p_.data();
  const double cnu = 0.5 * params_.nu * dt_;
  const int n0 = grid_.cells[0];
  const bool px = grid_.periodic(0);
  Vec<Dim> k;
  for (int c = 0; c < Dim; ++c) k[c] = dt_ * inv_h_[c];
  std::array<double*, Dim> up{};
  for (int c = 0; c < Dim; ++c) up[c] = u_[static_cast<std::size_t>(c)].data();
  const Vec<Dim> ih2 = inv_h2_;
  for_box_rows(layout_, points(-1), [&](std::ptrdiff_t idx0, const Index& I, int len) {
    const double* __restrict row = buf + cell_buffer_index(I);
    std::array<const double*, Dim> lo{}, hi{}; // neighbouring rows along d >= 1
    std::array<bool, Dim> correct{};           // u_d has unknowns on this row
    for (int d = 1; d < Dim; ++d) {
      const int n = grid_.cells[d];
      Index J = I;
      if (grid_.periodic(d)) {
        correct[d] = true;
        J[d] = (I[d] + n - 1) % n;
        lo[d] = buf + cell_buffer_index(J);
        J[d] = (I[d] + 1) % n;
        hi[d] = buf + cell_buffer_index(J);
      } else {
        correct[d] = I[d] >= 1;
        J[d] = std::max(I[d] - 1, 0);
        lo[d] = buf + cell_buffer_index(J);
        J[d] = std::min(I[d] + 1, n - 1);
        hi[d] = buf + cell_buffer_index(J);
      }
    }
    const double xlo = px ? row[n0 - 1] : row[0]; // phi at i = -1 and i = n0
    const double xhi = px ? row[0] : row[n0 - 1];
    double* __restrict p = pp + idx0;
    auto lap_rest = [&](int q, double f) {
      double l = 0.0;
      for (int d = 1; d < Dim; ++d) l += (lo[d][q] - 2.0 * f + hi[d][q]) * ih2[d];
      return l;
    };
    {
      const double f = row[0];
      const double fp = len > 1 ? row[1] : xhi;
      p[0] += f - cnu * ((xlo - 2.0 * f + fp) * ih2[0] + lap_rest(0, f));
    }
    for (int q = 1; q < len - 1; ++q) {
      const double f = row[q];
      p[q] += f - cnu * ((row[q - 1] - 2.0 * f + row[q + 1]) * ih2[0] + lap_rest(q, f));
    }
    if (len > 1) {
      const double f = row[len - 1];
      p[len - 1] += f - cnu * ((row[len - 2] - 2.0 * f + xhi) * ih2[0] + lap_rest(len - 1, f));
    }
    double* __restrict ux = up[0] + idx0;
    if (px) ux[0] -= k[0] * (row[0] - xlo);
    for (int q = 1; q < len; ++q) ux[q] -= k[0] * (row[q] - row[q - 1]);
    for (int d = 1; d < Dim; ++d) {
      if (!correct[d]) continue;
      double* __restrict ud = up[d] + idx0;
      const double* __restrict l = lo[d];
      for (int q = 0; q < len; ++q) ud[q] -= k[d] * (row[q] - l[q]);
    }
  });
  fill_velocity_ghosts(u_);
  fill_scalar_ghosts(p_);
}

template <int Dim>
void NavierStokes<Dim>::finish_step() {
  time_ += dt_;
  ++step_;
  dt_prev_ = dt_;
  have_prev_nl_ = true;
  scan_velocity(); // max|u_c| and max|D u| in one pass; throws on non-finite velocity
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
  const auto st = layout_.stride;
  const Box<Dim> cells = points(-1);
  double m[Dim + 1] = {};
  const int nrows = static_cast<int>(cells.size() / grid_.cells[0]);
  const int len = grid_.cells[0];
  const int n1 = grid_.cells[1];
  const Vec<Dim> ih = inv_h_;
  // Running maxima in the W lanes of a vector (GCC/clang vector extensions): a max reduction
  // into one accumulator does not vectorise without -ffast-math. The lanes are combined after
  // the row; a maximum does not depend on the order, so the result is the same. Two lanes
  // (SSE2) where AVX is not enabled: wider vectors by value would change the ABI (-Wpsabi).
#ifdef __AVX__
  constexpr int W = 4;
#else
  constexpr int W = 2;
#endif
  using v4 = double __attribute__((vector_size(W * sizeof(double))));
  using m4 = long long __attribute__((vector_size(W * sizeof(long long))));
  auto load = [](const double* p) {
    v4 x;
    std::memcpy(&x, p, sizeof x);
    return x;
  };
  auto pick = [](m4 mask, v4 a, v4 b) { // mask ? a : b, lane by lane
    return reinterpret_cast<v4>((mask & reinterpret_cast<m4>(a)) |
                                (~mask & reinterpret_cast<m4>(b)));
  };
  const m4 no_sign = m4{} + 0x7fffffffffffffffLL;
  auto vabs = [&](v4 x) { return reinterpret_cast<v4>(reinterpret_cast<m4>(x) & no_sign); };
  const v4 big = v4{} + std::numeric_limits<double>::max();
  const v4 inf = v4{} + std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(max : m[:Dim + 1]) if (cells.size() > 8192)
  for (int r = 0; r < nrows; ++r) {
    Index I{};
    I[1] = r % n1;
    if constexpr (Dim == 3) I[2] = r / n1;
    const std::ptrdiff_t idx0 = layout_.offset(I);
    v4 mu[Dim] = {}, md = {};
    std::array<const double*, Dim> row{};
    for (int d = 0; d < Dim; ++d) row[d] = up[d] + idx0;
    int q = 0;
    for (; q + W <= len; q += W) {
      v4 div = {};
      for (int d = 0; d < Dim; ++d) {
        const v4 v = load(row[d] + q);
        const v4 a = vabs(v);
        // NaN compares false: a non-finite value makes the maximum infinite.
        const v4 f = pick(a <= big, a, inf);
        mu[d] = pick(mu[d] < f, f, mu[d]);
        div += (load(row[d] + q + st[d]) - v) * ih[d];
      }
      const v4 ad = vabs(div);
      md = pick(md < ad, ad, md);
    }
    double mus[Dim] = {}, mds = 0.0;
    for (int l = 0; l < W; ++l) {
      for (int d = 0; d < Dim; ++d) mus[d] = std::max(mus[d], mu[d][l]);
      mds = std::max(mds, md[l]);
    }
    for (; q < len; ++q) {
      double div = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const double v = row[d][q];
        const double a = std::abs(v) <= std::numeric_limits<double>::max()
                             ? std::abs(v)
                             : std::numeric_limits<double>::infinity();
        mus[d] = std::max(mus[d], a);
        div += (row[d][q + st[d]] - v) * ih[d];
      }
      mds = std::max(mds, std::abs(div));
    }
    for (int d = 0; d < Dim; ++d) m[d] = std::max(m[d], mus[d]);
    m[Dim] = std::max(m[Dim], mds);
  }
  for (int c = 0; c < Dim; ++c) {
    umax_[c] = m[c];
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
  stats_.u_max = *std::max_element(umax_.begin(), umax_.end());
  stats_.max_div = max_div;
  double hmin = h_[0];
  for (int d = 1; d < Dim; ++d) hmin = std::min(hmin, h_[d]);
  stats_.div_number = stats_.u_max > 0.0 ? stats_.max_div * hmin / stats_.u_max : 0.0;
}

template <int Dim>
void NavierStokes<Dim>::refresh() {
  fill_velocity_ghosts(u_);
  fill_scalar_ghosts(p_);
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

// ------------------------------------------------------------------------------- sampling

template <int Dim>
Vec<Dim> NavierStokes<Dim>::sample_velocity(const Vec<Dim>& x) const {
  Vec<Dim> out;
  for (int c = -1; c < Dim; ++c) {
    if (c == -1) continue;
    const double* a = u_[static_cast<std::size_t>(c)].data();
    Index i0{};
    std::array<double, Dim> w{};
    for (int d = 0; d < Dim; ++d) {
      const double s = (x[d] - grid_.origin[d]) * inv_h_[d] - (d == c ? 0.0 : 0.5);
      int i = static_cast<int>(std::floor(s));
      i = std::clamp(i, -1, grid_.cells[d]);
      i0[d] = i;
      w[d] = std::clamp(s - i, 0.0, 1.0);
    }
    double v = 0.0;
    for (int corner = 0; corner < (1 << Dim); ++corner) {
      Index I = i0;
      double wt = 1.0;
      for (int d = 0; d < Dim; ++d) {
        const int bit = (corner >> d) & 1;
        I[d] += bit;
        wt *= bit ? w[d] : 1.0 - w[d];
      }
      v += wt * a[layout_.offset(I)];
    }
    out[c] = v;
  }
  return out;
}

template <int Dim>
double NavierStokes<Dim>::sample_pressure(const Vec<Dim>& x) const {
  Index i0{};
  std::array<double, Dim> w{};
  for (int d = 0; d < Dim; ++d) {
    const double s = (x[d] - grid_.origin[d]) * inv_h_[d] - 0.5;
    const int i = std::clamp(static_cast<int>(std::floor(s)), -1, grid_.cells[d] - 1);
    i0[d] = i;
    w[d] = std::clamp(s - i, 0.0, 1.0);
  }
  double v = 0.0;
  for (int corner = 0; corner < (1 << Dim); ++corner) {
    Index I = i0;
    double wt = 1.0;
    for (int d = 0; d < Dim; ++d) {
      const int bit = (corner >> d) & 1;
      I[d] += bit;
      wt *= bit ? w[d] : 1.0 - w[d];
    }
    v += wt * p_.data()[layout_.offset(I)];
  }
  return v;
}

template <int Dim>
double NavierStokes<Dim>::cell_velocity(int c, const Index& I) const {
  const double* a = u_[static_cast<std::size_t>(c)].data();
  const std::ptrdiff_t o = layout_.offset(I);
  return 0.5 * (a[o] + a[o + layout_.stride[c]]);
}

template <int Dim>
double NavierStokes<Dim>::cell_vorticity(int a, const Index& I) const {
  VELUM_CHECK(Dim == 3 || a == 2, "2D vorticity has only the z-component (a = 2), not {}", a);
  const int b = Dim == 2 ? 0 : (a + 1) % 3;
  const int c = Dim == 2 ? 1 : (a + 2) % 3;
  const double* ub = u_[static_cast<std::size_t>(b)].data();
  const double* uc = u_[static_cast<std::size_t>(c)].data();
  const std::ptrdiff_t sb = layout_.stride[b], sc = layout_.stride[c];
  const std::ptrdiff_t o = layout_.offset(I);
  double w = 0.0;
  // Average of the four edge values of d_b u_c - d_c u_b around the cell centre.
  for (int jb = 0; jb < 2; ++jb)
    for (int jc = 0; jc < 2; ++jc) {
      const std::ptrdiff_t e = o + jb * sb + jc * sc;
      w += (uc[e] - uc[e - sb]) * inv_h_[b] - (ub[e] - ub[e - sc]) * inv_h_[c];
    }
  return 0.25 * w;
}

// ------------------------------------------------------------------------- checkpoint support

template <int Dim>
typename NavierStokes<Dim>::StateArrays NavierStokes<Dim>::state() const {
  StateArrays s;
  auto field = [&](const std::string& name, const Field<Dim>& f) {
    s.emplace_back(name, std::vector<double>(f.data(), f.data() + layout_.total));
  };
  for (int c = 0; c < Dim; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    field(fmt::format("u{}", c), u_[cc]);
    field(fmt::format("nl_prev{}", c), nl_prev_[cc]); // method (F.7): AB2 needs N^{n-1}
  }
  field("p", p_);
  field("phi", phi_);
  for (std::size_t f = 0; f < bvals_.size(); ++f)
    for (std::size_t c = 0; c < bvals_[f].size(); ++c)
      s.emplace_back(fmt::format("bvals{}.{}", f, c), bvals_[f][c]);
  std::vector<double> sc{time_,
                         dt_,
                         dt_prev_,
                         static_cast<double>(step_),
                         have_prev_nl_ ? 1.0 : 0.0,
                         force_active_ ? 1.0 : 0.0,
                         static_cast<double>(stats_.step),
                         stats_.time,
                         stats_.dt,
                         stats_.cfl,
                         stats_.diffusion,
                         stats_.max_div,
                         stats_.div_number,
                         stats_.u_max};
  sc.insert(sc.end(), umax_.begin(), umax_.end());
  s.emplace_back("scalars", std::move(sc));
  return s;
}

template <int Dim>
void NavierStokes<Dim>::set_state(const StateArrays& s) {
  auto find = [&](const std::string& name, std::size_t n) -> const std::vector<double>& {
    for (const auto& [k, v] : s)
      if (k == name) {
        VELUM_CHECK(v.size() == n, "fluid state '{}' has {} values; this grid needs {}", name,
                    v.size(), n);
        return v;
      }
    throw Error(fmt::format("fluid state lacks '{}'", name));
  };
  auto field = [&](const std::string& name, Field<Dim>& f) {
    const auto& v = find(name, layout_.total);
    std::copy(v.begin(), v.end(), f.data());
  };
  for (int c = 0; c < Dim; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    field(fmt::format("u{}", c), u_[cc]);
    field(fmt::format("nl_prev{}", c), nl_prev_[cc]);
  }
  field("p", p_);
  field("phi", phi_);
  for (std::size_t f = 0; f < bvals_.size(); ++f)
    for (std::size_t c = 0; c < bvals_[f].size(); ++c)
      bvals_[f][c] = find(fmt::format("bvals{}.{}", f, c), bvals_[f][c].size());
  const auto& sc = find("scalars", 14 + static_cast<std::size_t>(Dim));
  time_ = sc[0];
  dt_ = sc[1];
  dt_prev_ = sc[2];
  step_ = static_cast<long>(sc[3]);
  have_prev_nl_ = sc[4] != 0.0;
  force_active_ = sc[5] != 0.0;
  for (auto& fb : force_box_) fb = layout_.storage_box(); // zero it all at the next predict()
  stats_.step = static_cast<long>(sc[6]);
  stats_.time = sc[7];
  stats_.dt = sc[8];
  stats_.cfl = sc[9];
  stats_.diffusion = sc[10];
  stats_.max_div = sc[11];
  stats_.div_number = sc[12];
  stats_.u_max = sc[13];
  for (int d = 0; d < Dim; ++d)
    umax_[static_cast<std::size_t>(d)] = sc[14 + static_cast<std::size_t>(d)];
}

template class NavierStokes<2>;
template class NavierStokes<3>;

} // namespace velum::fluid
