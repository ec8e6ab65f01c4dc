#include "velum/fluid/distributed/slab_layout.hpp"

#include "velum/core/error.hpp"
#include "velum/fluid/mac_index.hpp"

namespace velum::fluid::distributed {

namespace {

template <int Dim>
std::array<int, Dim> slab_cells(const GridSpec<Dim>& grid, int count) {
  std::array<int, Dim> n = grid.cells;
  n[Dim - 1] = count;
  return n;
}

} // namespace

template <int Dim>
SlabLayout<Dim>::SlabLayout(MPI_Comm comm, const GridSpec<Dim>& grid, int start, int count,
                            int ghost)
    : comm_(comm), grid_(grid), layout_(slab_cells(grid, count), ghost), start_(start),
      count_(count) {
  VELUM_CHECK(ghost >= 1, "slab layout: {} ghost layers; need at least 1", ghost);
  slab_grid_ = grid;
  slab_grid_.cells[kLast] = count;
  slab_grid_.origin[kLast] += start * grid.spacing[kLast];
  int ranks = 1;
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &ranks);
  starts_.assign(static_cast<std::size_t>(ranks), 0);
  counts_.assign(static_cast<std::size_t>(ranks), 0);
  MPI_Allgather(&start, 1, MPI_INT, starts_.data(), 1, MPI_INT, comm);
  MPI_Allgather(&count, 1, MPI_INT, counts_.data(), 1, MPI_INT, comm);
  const int n = grid.cells[kLast];
  int next = 0; // the first plane not yet held by a lower rank
  for (int r = 0; r < ranks; ++r) {
    const auto rr = static_cast<std::size_t>(r);
    VELUM_CHECK(counts_[rr] >= 0 && (counts_[rr] == 0 || starts_[rr] == next),
                "slab layout: rank {} holds planes [{}, {}) of the last axis, but the ranks "
                "below it end at plane {}; slabs must tile the axis in rank order",
                r, starts_[rr], starts_[rr] + counts_[rr], next);
    next += counts_[rr];
  }
  VELUM_CHECK(next == n, "slab layout: the ranks hold {} planes of the last axis; the grid has {}",
              next, n);
  if (count_ == 0) return;
  // The nearest ranks with planes; around the wrap only when the last axis is periodic.
  const bool wrap = grid.periodic(kLast);
  for (int step = 1; step <= ranks; ++step) {
    const int r = rank_ - step;
    if (r < 0 && !wrap) break;
    const int q = (r + ranks) % ranks;
    if (counts_[static_cast<std::size_t>(q)] > 0) {
      lower_ = q;
      break;
    }
  }
  for (int step = 1; step <= ranks; ++step) {
    const int r = rank_ + step;
    if (r >= ranks && !wrap) break;
    const int q = r % ranks;
    if (counts_[static_cast<std::size_t>(q)] > 0) {
      upper_ = q;
      break;
    }
  }
}

template <int Dim>
Box<Dim> SlabLayout<Dim>::owned(int c) const {
  Box<Dim> b = mac::points(grid_, c);
  b.lo[kLast] = 0;
  b.hi[kLast] = count_;
  if (c == kLast && !grid_.periodic(kLast) && holds_last()) b.hi[kLast] = count_ + 1;
  return b;
}

template <int Dim>
Box<Dim> SlabLayout<Dim>::owned_unknowns(int c) const {
  Box<Dim> b = mac::unknowns(grid_, c);
  b.lo[kLast] = 0;
  b.hi[kLast] = count_;
  if (c == kLast && !grid_.periodic(kLast) && holds_first()) b.lo[kLast] = 1; // the wall face
  return b;
}

template class SlabLayout<2>;
template class SlabLayout<3>;

} // namespace velum::fluid::distributed
