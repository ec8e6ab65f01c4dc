#pragma once
/// \file Standalone validations of the structure model. Each returns the numbers it measured
/// (velum::Measurement); `quick` runs a coarse variant for CI. `velum validate` judges them
/// against validation/<case>/reference.csv; SOURCE.md beside it gives every reference's origin.
#include "velum/core/validation_row.hpp"
#include "velum/structure/force_term.hpp"

#include <limits>
#include <string>
#include <vector>

namespace velum::structure {

/// One static square-plate run of plate-bending-3d: plate L = W = 1 m, E = 1e6 Pa, nu = 0.3,
/// h = 0.05 m (D = E h^3/(12(1 - nu^2))), n x n squares of 2 triangles (one diagonal) or 4
/// (centre node), clamped on one side (S.28; or two pinned rows), a uniform line load
/// q = alpha D/L^2 on the opposite side; `spring/linear` (Van Gelder, E h) and `bend/dihedral`
/// with k_b = c D |e|^2/(A1 + A2) (S.15); static equilibrium by Newton (S.27).
struct PlateRun {
  int n = 16;
  bool four = false;            ///< 4-triangle mesh (else 2-triangle)
  int axis = 0;                 ///< 0: clamped at x = 0, loaded at x = L; 1: clamped at y = 0
  double alpha = 0.01;          ///< load parameter q L^2/D
  double plate_factor = 0.0;    ///< c of (S.15); 0: the cantilever-plate value of the mesh
  bool thesis_clamp = false;    ///< two pinned rows (pin_two_rows) instead of the clamp (S.28)
  bool clamp_correction = true; ///< with thesis_clamp: c times the clamp term (S.15d)
  BendEnergy energy = BendEnergy::cosine;
  int increments = 1; ///< load steps (Newton from the previous step's equilibrium)
  // results (tip = mean over the loaded side's nodes)
  double tip_s = 0.0, tip_z = 0.0;            ///< tip coordinate along the bending axis and z [m]
  double tip_z_min = 0.0, tip_z_max = 0.0;    ///< extremes over the loaded side (twist)
  double residual = 0.0;                      ///< final max|F| / (q L / nodes of the side)
  int newton = 0;                             ///< Newton iterations over all increments
  int factorizations = 0;                     ///< stiffness assemblies over all increments
  double D = 0.0, Eh = 0.0, q = 0.0, L = 1.0; ///< D [N m], E h [N/m], line load [N/m], side [m]
};
/// Runs one plate; throws if the static solve fails.
void run_plate(PlateRun& run);
/// The cantilever-plate calibration c of (S.15c) for the 2- or 4-triangle mesh.
double cantilever_plate_factor(bool four);
/// The clamp term of (S.15d) for n squares along the span: (n-1)(2n-1)/(2n^2) (2-triangle),
/// times (1 - 1/(2n)) on the 4-triangle mesh.
double plate_clamp_term(int n, bool four);

/// plate-bending-3d: square plate clamped on one side, uniform line load on the opposite side;
/// 2-triangle mesh clamped along x and along y, 4-triangle mesh; k_b of (S.15c). Small load
/// (alpha = 0.01): the tip deflection (compared with the beam q L^3/(3 D)); large load
/// (alpha = 2): tip z and x (compared with the extensible elastica); n in {16, 32, 64}, clamp
/// (S.28); also the n -> infinity extrapolation with the observed order, and the thesis's two
/// pinned rows with the clamp term (S.15d). quick: n = 8, 16 (small load), n = 8 (large load).
std::vector<Measurement> validate_plate_bending_3d(bool quick);

} // namespace velum::structure
