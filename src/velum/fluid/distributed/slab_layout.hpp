#pragma once
/// \file The MAC fields of a grid distributed in slabs along the last axis (z in 3D, y in 2D)
/// over the ranks of an MPI communicator (docs/method/fluid.md §10, "Slab fields"): each rank
/// holds the planes [start, start + count) of the last axis, the planes SlabSpectralSolver gives
/// it, plus `ghost` layers on each side, in a Layout of its own whose last axis has `count`
/// cells. Local index l of the last axis is plane start + l of the grid; the other axes are
/// whole, indexed as in the serial Layout. Built only with VELUM_MPI.
///
/// Ownership: cell plane k and the face plane k of the last axis' velocity component (the lower
/// face of cell k) belong to the same rank; at a wall the extra face plane n (the upper wall)
/// belongs to the rank holding cell plane n - 1, at its local index count. A rank may hold no
/// plane (count = 0); it then takes part in nothing along the last axis.
#include "velum/fluid/field.hpp"
#include "velum/fluid/grid.hpp"

#include <array>
#include <cstddef>
#include <mpi.h>
#include <vector>

namespace velum::fluid::distributed {

template <int Dim>
class SlabLayout {
public:
  using Index = std::array<int, Dim>;
  static constexpr int kLast = Dim - 1; ///< the distributed axis

  /// This rank holds the planes [start, start + count) of grid's last axis; the ranks' slabs,
  /// gathered here (collective), must tile [0, n) in rank order (throws velum::Error naming the
  /// first gap or overlap). ghost >= 1: ghost layers of the local Layout (every axis).
  SlabLayout(MPI_Comm comm, const GridSpec<Dim>& grid, int start, int count, int ghost);
  /// Fields made on layout() keep its address: the object stays where it was made.
  SlabLayout(const SlabLayout&) = delete;
  SlabLayout& operator=(const SlabLayout&) = delete;

  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int ranks() const { return static_cast<int>(starts_.size()); }
  const GridSpec<Dim>& grid() const { return grid_; }
  /// The slab as a grid of its own: count cells along the last axis from plane start (origin
  /// moved there), the grid's spacing and face conditions; for the serial kernels that take a
  /// grid to know the cells they visit.
  const GridSpec<Dim>& slab_grid() const { return slab_grid_; }
  /// The local storage: cells {n_0, [n_1,] count}, the ghost layers.
  const Layout<Dim>& layout() const { return layout_; }
  int start() const { return start_; }
  int count() const { return count_; }
  int ghost() const { return layout_.g; }
  /// Start and count of every rank's slab.
  const std::vector<int>& starts() const { return starts_; }
  const std::vector<int>& counts() const { return counts_; }
  /// The nearest ranks below and above that hold planes, across the periodic wrap when the last
  /// axis is periodic; MPI_PROC_NULL beyond a wall and on a rank without planes.
  int lower() const { return lower_; }
  int upper() const { return upper_; }
  /// This rank holds cell plane 0 / cell plane n - 1 of the last axis.
  bool holds_first() const { return count_ > 0 && start_ == 0; }
  bool holds_last() const { return count_ > 0 && start_ + count_ == grid_.cells[kLast]; }

  /// The points of component c (c = -1: cells) this rank owns, in local indices: mac::points
  /// along the other axes, the slab's planes [0, count) along the last axis, and the wall face
  /// plane count for c = the last axis on the rank holding the last plane.
  Box<Dim> owned(int c) const;
  /// Points of component c that are unknowns among owned(c) (mac::unknowns in local indices).
  Box<Dim> owned_unknowns(int c) const;
  /// Local index of grid point I (and back): the last axis shifted by start().
  Index local(Index I) const {
    I[kLast] -= start_;
    return I;
  }
  Index global(Index I) const {
    I[kLast] += start_;
    return I;
  }

private:
  MPI_Comm comm_;
  GridSpec<Dim> grid_, slab_grid_;
  Layout<Dim> layout_;
  int rank_ = 0, start_ = 0, count_ = 0;
  int lower_ = MPI_PROC_NULL, upper_ = MPI_PROC_NULL;
  std::vector<int> starts_, counts_;
};

} // namespace velum::fluid::distributed
