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

/// Settings and result of one damped tip-loaded cantilever run (thesis table 4.1).
struct TipLoadRun {
  int n_nodes = 32;
  double P = 3.92;                        ///< tip load [N], downward
  BendEnergy energy = BendEnergy::cosine; ///< W^F or W^L
  double dt = 0.0;                        ///< 0: 0.7 * 2.8/omega_max (RK4)
  double t_end = 50.0;                    ///< [s], as the thesis
  double residual_tol = 1e-7;             ///< stop once max|F_static| < tol * P
  /// The thesis's discretisation: two pinned nodes, k_b of eq. 4.1 (S.8a); else the clamp
  /// (S.28) with k_b = EI/ds (S.8b).
  bool thesis_clamp = false;
  // results
  double tip_x = 0.0, tip_y = 0.0, t_reached = 0.0;
  long steps = 0;
  bool converged = false;
};
/// Runs the damped dynamic cantilever of thesis ch. 4.1.1 (RK4, clamp (S.28) with k_b = EI/ds,
/// or the thesis's two pinned nodes with k_b eq. 4.1; equal masses 23.55 kg / n,
/// gamma = 2 sqrt(k_b m_i) eq. 4.2) until steady.
void run_tip_load(TipLoadRun& run);

/// cantilever-tip-load: tip x, y (compared with the extensible elastica; the inextensible
/// elastica's difference in the note) for P in {0.39, 1.96, 3.92, 7.84, 11.76} N, n in {4..128},
/// both energies, and alpha = P L^2/EI in {1, 2, 5} for n >= 64, clamp (S.28) with k_b = EI/ds;
/// the thesis's discretisation at P = 3.92 N; the observed order of the tip-y error at alpha = 1
/// (n = 32, 64, 128). quick: n in {8, 32}, P in {0.39, 11.76} N, alpha 5 at n = 64, W^F only,
/// the thesis's at n = 32, the order from n = 16, 32. A run that does not reach its static
/// equilibrium gives unusable tips.
std::vector<Measurement> validate_cantilever_tip_load(bool quick);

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
