#pragma once
/// \file The row kernels of the Navier-Stokes stages (navier_stokes.cpp): the predictor (F.5)-(F.8)
/// and the fused projection (F.11)-(F.12) on one x-row and over a box of rows, the boundary terms
/// of the viscous solve (F.18), the point Laplacian (F.6), and where a point sits in a viscous
/// solver's buffer. The box-wide kernels take the box and where a row goes in the solver's
/// buffer, so the slabs of fluid/distributed/ run the same loops as the whole grid. In a header, so
/// the loops that call them per row or per point (navier_stokes.cpp, poisson_check.cpp) see their
/// bodies and vectorise them. Internal linkage (the unnamed namespace): each kernel instance is
/// called from one place, and GCC inlines a function called once only when no other unit can call
/// it.
#include "velum/core/vec.hpp"
#include "velum/fluid/boundary.hpp"
#include "velum/fluid/field.hpp"
#include "velum/fluid/grid.hpp"
#include "velum/fluid/helmholtz_solver.hpp"

#include <array>
#include <cstddef>

namespace velum::fluid::detail {
namespace {

/// Values per x-y plane tile of the predictor's sweep (for_box_rows_tiled): 15 rows of 256
/// cells (4096 / the 259-value row stride), so the tiles of the planes k-1..k+1 that the
/// stencils (F.6) read stay in a core's L2 (docs/method/fluid.md §9, "Tiled predictor sweep": -8 to
/// -13 % predictor time on 256 x 128 x 128; 2048 and 8192 gain less, and the projection's
/// pass got 7 % slower tiled, so it is not).
inline constexpr std::ptrdiff_t kPredictorTile = 4096;

/// Position of point I of box ub (the unknowns of a component) in its solver's buffer.
template <int Dim, class Index>
std::ptrdiff_t solver_index(const HelmholtzSolver<Dim>& s, const Box<Dim>& ub, const Index& I) {
  std::ptrdiff_t row = 0;
  for (int d = Dim - 1; d >= 1; --d) row = row * (ub.hi[d] - ub.lo[d]) + (I[d] - ub.lo[d]);
  return row * s.row_stride() + (I[0] - ub.lo[0]);
}

/// The discrete Laplacian (F.6) of the field a (linear strides s) at idx.
template <int Dim>
double laplacian(const double* a, const std::array<std::ptrdiff_t, Dim>& s, const Vec<Dim>& ih2,
                 std::ptrdiff_t idx) {
  double l = 0.0;
  for (int d = 0; d < Dim; ++d) l += (a[idx - s[d]] - 2.0 * a[idx] + a[idx + s[d]]) * ih2[d];
  return l;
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

/// The predictor pass (F.7)-(F.8) of component c over the unknowns ub (indices of layout L): each
/// x-row through predict_row, its right-hand side written to rhs + row(I) for the row at I (the
/// CN solver's buffer), N^n to nl, u~ to ut when ut is not null; delta: the factorised solve's
/// right-hand side (F.29b). Tiled along y (kPredictorTile); the rows are independent.
template <int Dim, class RowOf>
void predict_cells(const Layout<Dim>& L, const Box<Dim>& ub, int c,
                   const std::array<const double*, Dim>& up, const double* pp, double* nl,
                   double* rhs, double* ut, bool delta, const Vec<Dim>& ih, const Vec<Dim>& ih2,
                   double b0, double b1, double nu, double dt, double f0, RowOf&& row) {
  auto rowfn = [&](std::ptrdiff_t idx0, const std::array<int, Dim>& I, int len) {
    const std::ptrdiff_t bi = row(I);
    auto kernel = [&]<int C>() {
      auto call = [&]<bool UT, bool DELTA>() {
        predict_row<Dim, C, UT, DELTA>(up, pp, nl, rhs, ut, L.stride, ih, ih2, b0, b1, nu, dt, f0,
                                       idx0, bi, len);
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
    if (c == 0) kernel.template operator()<0>();
    if (c == 1) kernel.template operator()<1>();
    if constexpr (Dim == 3)
      if (c == 2) kernel.template operator()<Dim - 1>();
  };
  for_box_rows_tiled(L, ub, kPredictorTile, rowfn);
}

/// The boundary terms of the viscous solve (F.9), (F.18): beta w (B^{n+1} - B^n) added at the
/// first and last unknowns of component c next to each non-periodic face (w = 1/h^2 for the
/// normal component, 2/h^2 for a Dirichlet tangential one, none for slip; B^n only with the
/// delta form (F.29b), else 0). ub: the unknowns held, in the indices of layout L, which holds
/// the planes k = I_last + first of the grid's last axis (0 for the whole grid); a face whose
/// unknowns lie outside ub adds nothing. at(I): the buffer value of the unknown at I.
template <int Dim, class At>
void add_viscous_boundary(const GridSpec<Dim>& g, const BoundaryData<Dim>& bd, const Layout<Dim>& L,
                          const Box<Dim>& ub, int first, int c, double beta, const Vec<Dim>& ih2,
                          bool delta, At&& at) {
  constexpr int D = Dim - 1;
  for (int d = 0; d < Dim; ++d) {
    if (g.periodic(d)) continue;
    const int n = g.cells[d];
    const int shift = d == D ? first : 0;
    for (int side = 0; side < 2; ++side) {
      const int face = face_index(d, side);
      double w = 0.0; // weight of the boundary value in the first unknown's stencil
      int plane = 0;  // the unknowns next to the face, in the grid's indices
      if (c == d) {
        w = ih2[d];
        plane = side == 0 ? 1 : n - 1;
      } else if (bd.dirichlet_tangential(face)) {
        w = 2.0 * ih2[d];
        plane = side == 0 ? 0 : n - 1;
      } else {
        continue; // slip: homogeneous Neumann, nothing to add
      }
      Box<Dim> b = ub;
      b.lo[d] = plane - shift;
      b.hi[d] = b.lo[d] + 1;
      if (b.lo[d] < ub.lo[d] || b.hi[d] > ub.hi[d]) continue; // on another slab
      const std::vector<double>* before = delta ? &bd.old_plane(face, c) : nullptr;
      for_box(L, b, [&](std::ptrdiff_t, const std::array<int, Dim>& I) {
        std::array<int, Dim> J = I; // the grid's index
        J[D] += first;
        const double old_value = before ? (*before)[bd.plane_index(face, J)] : 0.0;
        at(I) += beta * w * (bd.value(face, c, J) - old_value);
      });
    }
  }
}

/// The projection (F.11)-(F.12) on one cell row of len cells (linear index idx0): p += phi -
/// cnu L phi (the pressure update in the form p += phi - (nu dt / 2) L phi) and u_d -= k_d (phi -
/// phi_{-d}) for every component with unknowns on the row (correct[d]; u_x always). phi_row: phi
/// on the row, i = 0..n0-1 (px: x periodic); lo, hi: the neighbouring rows along d >= 1.
template <int Dim>
void project_row(const double* phi_row, const std::array<const double*, Dim>& lo,
                 const std::array<const double*, Dim>& hi, const std::array<bool, Dim>& correct,
                 double* pp, const std::array<double*, Dim>& up, std::ptrdiff_t idx0, int len,
                 int n0, bool px, const Vec<Dim>& ih2, const Vec<Dim>& k, double cnu) {
  const double* __restrict row = phi_row;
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
}

/// (F.10)'s right-hand side on the cells of box `cells`: scale D u (F.4a) with w_d = scale / h_d,
/// written to row(I)[q] for the cells I + q e_x of each x-row (row(I): where cell I goes in the
/// Poisson solver's buffer, rows contiguous along x). A box of the planes of one slab serves the
/// distributed projection the same way as the whole grid serves NavierStokes.
template <int Dim, class RowOf>
void divergence_rows(const Layout<Dim>& L, const Box<Dim>& cells,
                     const std::array<const double*, Dim>& up, const Vec<Dim>& w, RowOf&& row) {
  const auto st = L.stride;
  for_box_rows(L, cells, [&](std::ptrdiff_t idx0, const std::array<int, Dim>& I, int len) {
    double* __restrict b = row(I);
    for (int q = 0; q < len; ++q) {
      const std::ptrdiff_t idx = idx0 + q;
      double div = 0.0;
      for (int d = 0; d < Dim; ++d) div += (up[d][idx + st[d]] - up[d][idx]) * w[d];
      b[q] = div;
    }
  });
}

/// The fused projection pass (F.11)-(F.12) of project_row over the cell rows of box `cells`
/// (indices of the layout L, which holds the planes k = I_last + first_plane of grid g's last
/// axis: 0 for the whole grid). phi_row(J) gives phi's x-row at cell J, where J_d (d >= 1) may be
/// one past the box along a periodic axis (-1 or the box's end; the caller wraps it or reads a
/// ghost plane). Along a wall phi is mirrored, phi_{-1} = phi_0 (F.13), and u_d is corrected
/// only on its unknowns, the faces I_d >= 1.
template <int Dim, class PhiRow>
void project_cells(const GridSpec<Dim>& g, const Layout<Dim>& L, const Box<Dim>& cells,
                   int first_plane, PhiRow&& phi_row, double* pp,
                   const std::array<double*, Dim>& up, const Vec<Dim>& ih2, const Vec<Dim>& k,
                   double cnu) {
  const int n0 = g.cells[0];
  const bool px = g.periodic(0);
  for_box_rows(L, cells, [&](std::ptrdiff_t idx0, const std::array<int, Dim>& I, int len) {
    std::array<const double*, Dim> lo{}, hi{}; // neighbouring rows along d >= 1
    std::array<bool, Dim> correct{};           // u_d has unknowns on this row
    for (int d = 1; d < Dim; ++d) {
      const int n = g.cells[d];
      const int gi = I[d] + (d == Dim - 1 ? first_plane : 0); // the plane's index in the grid
      std::array<int, Dim> J = I;
      if (g.periodic(d)) {
        correct[d] = true;
        J[d] = I[d] - 1;
        lo[d] = phi_row(J);
        J[d] = I[d] + 1;
        hi[d] = phi_row(J);
      } else {
        correct[d] = gi >= 1;
        J[d] = gi >= 1 ? I[d] - 1 : I[d];
        lo[d] = phi_row(J);
        J[d] = gi + 1 <= n - 1 ? I[d] + 1 : I[d];
        hi[d] = phi_row(J);
      }
    }
    project_row<Dim>(phi_row(I), lo, hi, correct, pp, up, idx0, len, n0, px, ih2, k, cnu);
  });
}

} // namespace
} // namespace velum::fluid::detail
