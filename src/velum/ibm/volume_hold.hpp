#pragma once
/// \file The volume hold of a closed membrane moved with the fluid (docs/method/ibm.md (I.31)):
/// the interpolated velocity of Peskin's coupling is not exactly solenoidal on the membrane, so
/// the enclosed volume leaks at first order in h (I.26). The hold removes from the nodes'
/// velocities U the smallest correction along the volume's gradient g = ∂V/∂X at the move's
/// midpoint, U_i ← U_i − λ g_i, with λ the root of V(X^n + Δt (U − λ g)) = V_target.
/// Σ_i g_i = 0 and Σ_i X_i × g_i = 0 on a closed membrane (the volume does not change under a
/// translation or a rotation), so the correction changes neither the nodes' mean velocity nor
/// their angular momentum about the midpoint configuration's origin.
#include "velum/core/vec.hpp"
#include "velum/mesh/topology.hpp"

#include <span>
#include <vector>

namespace velum::ibm {

/// Scratch of hold_volume() (sized on first use).
template <int Dim>
struct VolumeHoldWork {
  std::vector<Vec<Dim>> grad, x, grad_end;
};

/// Corrects `u`, the nodes' velocities over a step dt from `x_start`, so that the enclosed
/// volume (2D: area) of the closed membrane `topo` after the move x_start + dt u is `target` to
/// round-off (I.31). Returns λ.
template <int Dim>
double hold_volume(const mesh::Topology<Dim>& topo, std::span<const Vec<Dim>> x_start,
                   double target, double dt, std::span<Vec<Dim>> u, VolumeHoldWork<Dim>& work);

} // namespace velum::ibm
