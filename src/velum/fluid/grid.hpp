#pragma once
/// \file Grid description: cells, origin, spacing and one boundary condition per domain face.
///
/// Index order (stated once, docs/method/fluid.md §1): cell (i, j[, k]) covers
/// [x0 + i hx, x0 + (i+1) hx] x ...; i runs fastest in memory, then j, then k.
/// MAC staggering: pressure at cell centres, velocity component c on the faces normal to axis c,
/// u_c(I) located at x_c = x0_c + I_c h_c and x_e = x0_e + (I_e + 1/2) h_e for e != c.
#include "velum/core/vec.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <string>

namespace velum::fluid {

/// Boundary condition type of one domain face.
enum class BcType {
  periodic, ///< pairs with the opposite face, which must be periodic too
  wall,     ///< no-slip wall; optional tangential wall velocity (a lid); no normal motion
  slip,     ///< free-slip: zero normal velocity, zero tangential shear
  inflow,   ///< Dirichlet velocity: uniform `velocity` or `profile(x, t)`
  outflow,  ///< convective outflow du/dt + U_c du/dn = 0 with a global flux correction
};

/// "periodic", "wall", ...
const char* to_string(BcType t);

/// Boundary condition of one face.
template <int Dim>
struct FaceBc {
  BcType type = BcType::periodic;
  /// wall: wall velocity [m/s] (its normal component must be 0); inflow: uniform inflow
  /// velocity [m/s] (used when `profile` is empty). Ignored for other types. Default 0.
  Vec<Dim> velocity{};
  /// inflow only, optional: velocity [m/s] at boundary point x [m] and time t [s].
  std::function<Vec<Dim>(const Vec<Dim>& x, double t)> profile;
};

/// Face numbering: face = 2*axis + side, side 0 = lower ("x-"), side 1 = upper ("x+").
constexpr int face_index(int axis, int side) {
  return 2 * axis + side;
}
/// "x-", "x+", "y-", "y+", "z-", "z+".
std::string face_name(int face);

/// A uniform Cartesian grid with per-face boundary conditions.
/// Fields and their schema (type, default, unit, range) for the case file:
///   cells   int[Dim]    (required)  number of cells per axis, >= 2 each
///   origin  double[Dim] default 0   [m]  lower corner
///   spacing double[Dim] (required)  [m]  cell size per axis, > 0 (may differ per axis)
///   bc      FaceBc[2*Dim] default periodic; order x-, x+, y-, y+, z-, z+
template <int Dim>
struct GridSpec {
  std::array<int, Dim> cells{};
  Vec<Dim> origin{};
  Vec<Dim> spacing{};
  std::array<FaceBc<Dim>, 2 * Dim> bc{};

  /// Convenience: a box [origin, origin + length] with n cells per axis, all faces periodic.
  static GridSpec box(std::array<int, Dim> n, Vec<Dim> length, Vec<Dim> origin = {});

  FaceBc<Dim>& face(int axis, int side) {
    return bc[static_cast<std::size_t>(face_index(axis, side))];
  }
  const FaceBc<Dim>& face(int axis, int side) const {
    return bc[static_cast<std::size_t>(face_index(axis, side))];
  }
  /// Both faces of `axis` periodic.
  bool periodic(int axis) const { return face(axis, 0).type == BcType::periodic; }
  Vec<Dim> length() const;
  long n_cells() const;

  /// Throws velum::Error naming the faces for impossible combinations: periodic on one side only,
  /// moving wall with a normal component, too few cells, non-positive spacing, inflow without a
  /// velocity when no outflow can balance it is checked at run time.
  void validate() const;
};

/// The first axis along which x lies outside a non-periodic side of g's domain (or is not
/// finite), or -1 when x is inside (beyond a periodic side: its periodic image is).
template <int Dim>
int outside_axis(const GridSpec<Dim>& g, const Vec<Dim>& x) {
  const Vec<Dim> len = g.length();
  for (int d = 0; d < Dim; ++d)
    if (!std::isfinite(x[d]) ||
        (!g.periodic(d) && (x[d] < g.origin[d] || x[d] > g.origin[d] + len[d])))
      return d;
  return -1;
}

} // namespace velum::fluid
