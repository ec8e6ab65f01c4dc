#pragma once
/// \file Peskin's immersed-boundary coupling of massless membranes (docs/method/ibm.md
/// (I.24)–(I.26)): the membrane's nodes move with the interpolated fluid velocity and its forces
/// are spread into the fluid as a body force, instead of the direct forcing's no-slip
/// (Peskin 2002, as IB2d, IBAMR and HemoCell do). The transfers of one step:
/// - `velocity_at`: U(X) = Σ_j u_j δ_h(x_j − X) h^Dim from the fluid's velocity as it is (I.4);
/// - `spread`: f_j += Σ_i (F_i/ρ_f) δ_h(x_j − X_i) into the fluid's force (per unit mass, (I.5)).
#include "velum/core/vec.hpp"
#include "velum/fluid/navier_stokes.hpp"
#include "velum/ibm/kernels.hpp"
#include "velum/ibm/transfer.hpp"

#include <span>
#include <vector>

namespace velum::ibm {

template <int Dim>
class MasslessTransfer {
public:
  /// For points of at most `max_points` at a time, with `kernel`; `ns` must outlive this object
  /// and have equal spacing on every axis. The buffers are allocated here, once.
  MasslessTransfer(fluid::Fluid<Dim>& ns, Kernel kernel, std::size_t max_points);

  /// The kernel stencils of points, one per point and velocity component ([c n + i]): the three
  /// transfers at X^{n+½} of a step ((I.24)–(I.26)) share one set. A stencil's offsets serve
  /// the velocity and the force alike (one layout per component).
  using Stencils = std::vector<MarkerStencil<Dim>>;
  /// The stencils of the points `x` into `s` (resized to Dim x.size(), allocated on first use).
  void stencils_at(std::span<const Vec<Dim>> x, Stencils& s) const;
  /// The fluid's velocity u (ns.u(c), as it is now) interpolated into `u` at the points whose
  /// stencils are `s`.
  void velocity_at(const Stencils& s, std::span<Vec<Dim>> u);
  /// The same at the points `x`, through the transfer's own stencils.
  void velocity_at(std::span<const Vec<Dim>> x, std::span<Vec<Dim>> u);
  /// Adds the point forces `F` [N, or N/m in 2D] at the points whose stencils are `s` to the
  /// fluid's body force (ns.force(c), per unit mass): the fluid receives them as they are, with
  /// no no-slip target.
  void spread(const Stencils& s, std::span<const Vec<Dim>> F);

private:
  fluid::Fluid<Dim>* ns_;
  Kernel kernel_;
  std::vector<double> values_; // one component per call
  Stencils own_;               // velocity_at(x, u)'s stencils
};

} // namespace velum::ibm
