#pragma once
/// \file Index geometry of the staggered (MAC) points of a grid (grid.hpp staggering,
/// docs/method/fluid.md §1): where point I of component c lies (c = -1: cell centres), which
/// points are stored and which are unknowns, and where a point sits in a solver's work buffer.
/// Inline, so the stepper's loops that call them per point or per row see their bodies.
#include "velum/fluid/field.hpp"
#include "velum/fluid/grid.hpp"

#include <array>
#include <cstddef>
#include <fmt/format.h>
#include <string>
#include <type_traits>

namespace velum::fluid::mac {

/// A point's index (not deduced: Dim comes from the grid).
template <int Dim>
using Index = std::type_identity_t<std::array<int, Dim>>;

/// Position of point I of component c (c = -1: cell centre).
template <int Dim>
Vec<Dim> position(const GridSpec<Dim>& g, int c, const Index<Dim>& I) {
  Vec<Dim> x;
  for (int d = 0; d < Dim; ++d) x[d] = g.origin[d] + (I[d] + (d == c ? 0.0 : 0.5)) * g.spacing[d];
  return x;
}

/// Stored points of component c (c = -1: cells), boundary faces included.
template <int Dim>
Box<Dim> points(const GridSpec<Dim>& g, int c) {
  Box<Dim> b;
  for (int d = 0; d < Dim; ++d) {
    b.lo[d] = 0;
    b.hi[d] = g.cells[d] + ((d == c && !g.periodic(d)) ? 1 : 0);
  }
  return b;
}

/// Points of component c that are unknowns (boundary faces of non-periodic axes excluded).
template <int Dim>
Box<Dim> unknowns(const GridSpec<Dim>& g, int c) {
  Box<Dim> b = points(g, -1);
  if (c >= 0 && !g.periodic(c)) b.lo[c] = 1; // faces 1..n-1; faces 0 and n are boundary data
  return b;
}

/// "(i, j) = (3, 4), (x, y) = (0.3, 0.45) m": point I of component c for error messages.
template <int Dim>
std::string where(const GridSpec<Dim>& g, int c, const Index<Dim>& I) {
  const Vec<Dim> x = position(g, c, I);
  if constexpr (Dim == 2)
    return fmt::format("(i, j) = ({}, {}), (x, y) = ({:.6g}, {:.6g}) m", I[0], I[1], x[0], x[1]);
  else
    return fmt::format("(i, j, k) = ({}, {}, {}), (x, y, z) = ({:.6g}, {:.6g}, {:.6g}) m", I[0],
                       I[1], I[2], x[0], x[1], x[2]);
}

/// Position of cell I in a buffer over all cells whose x-rows are row_stride apart (the Poisson
/// solver's).
template <int Dim>
std::ptrdiff_t cell_buffer_index(std::ptrdiff_t row_stride, const std::array<int, Dim>& cells,
                                 const Index<Dim>& I) {
  std::ptrdiff_t row = 0;
  for (int d = Dim - 1; d >= 1; --d) row = row * cells[d] + I[d];
  return row * row_stride + I[0];
}

} // namespace velum::fluid::mac
