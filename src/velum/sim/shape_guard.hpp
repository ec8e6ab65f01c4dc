#pragma once
/// \file ShapeGuard<Dim>: the blow-up guard run after every step. It stops a run within one step
/// of the membranes' state going wrong: a non-finite position, an edge stretched beyond
/// run.max_stretch × its rest length, or (3D) a triangle folded over its neighbour or collapsed,
/// each against the rest shape (the meshes as generated).
#include "velum/sim/membrane_setup.hpp"

#include <span>
#include <vector>

namespace velum::sim {

template <int Dim>
class ShapeGuard {
public:
  ShapeGuard() = default;
  /// The rest shape of each of `membranes` (their reference positions); `max_stretch` is
  /// run.max_stretch (0: only the finiteness check).
  ShapeGuard(std::span<const MembraneSetup<Dim>> membranes, double max_stretch);

  /// Throws velum::Error when the state of `membranes` (those of the constructor) blew up: a
  /// non-finite position, an edge stretched beyond max_stretch × its rest length, or (3D) a
  /// triangle folded over its neighbour (> 90° relative to the rest shape) or collapsed (area <
  /// rest / max_stretch²). The message names `step`, time `t`, membrane, element, quantity,
  /// value and what to change.
  void check(std::span<const MembraneSetup<Dim>> membranes, long step, double t) const;

private:
  void check_finite(std::span<const MembraneSetup<Dim>> membranes, long step, double t) const;
  void check_shape(std::span<const MembraneSetup<Dim>> membranes, long step, double t) const;

  double max_stretch_ = 0.0; ///< run.max_stretch (0: no shape check)
  /// Rest shape per membrane: edge lengths; 3D triangle areas and the angle between the normals
  /// of each hinge's two triangles.
  struct RestShape {
    std::vector<double> length, area, hinge_angle;
  };
  std::vector<RestShape> rest_;
};

} // namespace velum::sim
