#pragma once
/// \file One read of the velocity over the cells for the end-of-step diagnostics: max|u_c| and
/// max|D u| (F.4a) together, hand-vectorised (a max reduction does not vectorise without
/// -ffast-math).
#include "velum/core/vec.hpp"
#include "velum/fluid/field.hpp"
#include "velum/fluid/grid.hpp"

#include <array>

namespace velum::fluid {

/// Maxima over the cells of grid g of the velocity u (component d at u[d], storage of layout):
/// entries 0..Dim-1 are max|u_d| over the faces I_d = 0..n_d-1 (a non-finite value gives
/// infinity), entry Dim is max|D u| with D the cell divergence (F.4a) (inv_h = 1 / spacing). The
/// last face plane I_d = n_d of a non-periodic axis is not read.
template <int Dim>
std::array<double, Dim + 1> scan_cells(const GridSpec<Dim>& g, const Layout<Dim>& layout,
                                       const std::array<const double*, Dim>& u,
                                       const Vec<Dim>& inv_h);

} // namespace velum::fluid
