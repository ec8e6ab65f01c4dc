#pragma once
/// \file Storage for grid fields: one Layout shared by every field of a grid (so one linear index
/// addresses u, v, w and p at the same (i,j,k)), an owning Field and non-owning views.
///
/// Every field stores indices -g .. n_d + g along axis d (n_d = cells, g = ghost layers), i.e.
/// n_d + 1 + 2g values: one more than cells so a face-normal velocity component fits its n_d + 1
/// faces; cell-centred fields leave the extra layer as ghost. i runs fastest (docs/method/fluid.md
/// §1).
#include "velum/core/big_buffer.hpp"
#include "velum/core/error.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace velum::fluid {

/// Half-open index box [lo, hi) per axis.
template <int Dim>
struct Box {
  std::array<int, Dim> lo{};
  std::array<int, Dim> hi{};
  long size() const {
    long s = 1;
    for (int d = 0; d < Dim; ++d) s *= std::max(0, hi[d] - lo[d]);
    return s;
  }
  bool contains(const std::array<int, Dim>& I) const {
    for (int d = 0; d < Dim; ++d)
      if (I[d] < lo[d] || I[d] >= hi[d]) return false;
    return true;
  }
};

/// The intersection of boxes a and b (empty if they do not overlap).
template <int Dim>
Box<Dim> intersect(const Box<Dim>& a, const Box<Dim>& b) {
  Box<Dim> r;
  for (int d = 0; d < Dim; ++d) {
    r.lo[d] = std::max(a.lo[d], b.lo[d]);
    r.hi[d] = std::max(r.lo[d], std::min(a.hi[d], b.hi[d]));
  }
  return r;
}

/// The smallest box holding a and b (an empty box adds nothing).
template <int Dim>
Box<Dim> hull(const Box<Dim>& a, const Box<Dim>& b) {
  if (a.size() <= 0) return b;
  if (b.size() <= 0) return a;
  Box<Dim> r;
  for (int d = 0; d < Dim; ++d) {
    r.lo[d] = std::min(a.lo[d], b.lo[d]);
    r.hi[d] = std::max(a.hi[d], b.hi[d]);
  }
  return r;
}

/// Memory layout shared by all fields of one grid.
template <int Dim>
struct Layout {
  Layout() = default;
  Layout(const std::array<int, Dim>& cells, int ghost) : n(cells), g(ghost) {
    std::ptrdiff_t s = 1;
    for (int d = 0; d < Dim; ++d) {
      ext[d] = n[d] + 1 + 2 * g;
      stride[d] = s;
      s *= ext[d];
    }
    total = static_cast<std::size_t>(s);
  }
  std::array<int, Dim> n{};                 ///< cells per axis
  int g = 1;                                ///< ghost layers
  std::array<int, Dim> ext{};               ///< stored values per axis (n + 1 + 2g)
  std::array<std::ptrdiff_t, Dim> stride{}; ///< linear stride per axis (stride[0] = 1)
  std::size_t total = 0;                    ///< stored values per field

  /// Linear index of (I) into a field's storage.
  std::ptrdiff_t offset(const std::array<int, Dim>& I) const {
    std::ptrdiff_t o = 0;
    for (int d = 0; d < Dim; ++d) o += (I[d] + g) * stride[d];
    return o;
  }
  /// The full stored box, ghosts included.
  Box<Dim> storage_box() const {
    Box<Dim> b;
    for (int d = 0; d < Dim; ++d) {
      b.lo[d] = -g;
      b.hi[d] = n[d] + 1 + g;
    }
    return b;
  }
  bool in_storage(const std::array<int, Dim>& I) const { return storage_box().contains(I); }
};

/// Non-owning (i,j[,k]) access to a field; T = double or const double. Bounds-checked only when
/// VELUM_DEBUG is defined (Debug builds).
template <class T, int Dim>
class BasicView {
public:
  BasicView(T* base, const Layout<Dim>* layout) : base_(base), layout_(layout) {}
  T& operator()(int i, int j) const requires(Dim == 2) { return (*this)[{i, j}]; }
  T& operator()(int i, int j, int k) const requires(Dim == 3) { return (*this)[{i, j, k}]; }
  T& operator[](const std::array<int, Dim>& I) const {
    VELUM_ASSERT(layout_->in_storage(I));
    return base_[layout_->offset(I)];
  }
  /// Raw storage (index 0 is (-g, -g[, -g])) and its layout, for linear-index kernels.
  T* data() const { return base_; }
  const Layout<Dim>& layout() const { return *layout_; }

private:
  T* base_;
  const Layout<Dim>* layout_;
};

template <int Dim>
using View = BasicView<double, Dim>;
template <int Dim>
using ConstView = BasicView<const double, Dim>;

/// A field owning contiguous storage (allocated once, zero-initialised, on huge pages where the
/// kernel offers them: core/big_buffer.hpp) for a Layout. The layout must outlive the field (the
/// NavierStokes object owns both).
template <int Dim>
class Field {
public:
  Field() = default;
  explicit Field(const Layout<Dim>& layout) : layout_(&layout), data_(layout.total, 0.0) {}

  View<Dim> view() { return {data_.data(), layout_}; }
  ConstView<Dim> view() const { return {data_.data(), layout_}; }
  double& operator[](const std::array<int, Dim>& I) { return view()[I]; }
  double operator[](const std::array<int, Dim>& I) const { return view()[I]; }
  double& operator()(int i, int j) requires(Dim == 2) { return view()(i, j); }
  double operator()(int i, int j) const requires(Dim == 2) { return view()(i, j); }
  double& operator()(int i, int j, int k) requires(Dim == 3) { return view()(i, j, k); }
  double operator()(int i, int j, int k) const requires(Dim == 3) { return view()(i, j, k); }
  double* data() { return data_.data(); }
  const double* data() const { return data_.data(); }
  const Layout<Dim>& layout() const { return *layout_; }
  void fill(double v) { std::fill(data_.begin(), data_.end(), v); }

private:
  const Layout<Dim>* layout_ = nullptr;
  std::vector<double, BigBufferAllocator<double>> data_;
};

/// Calls f(linear_index, I) for every I in box b; the outer loops run in parallel (OpenMP) when
/// the box is large enough to pay for a thread team.
template <int Dim, class F>
void for_box(const Layout<Dim>& L, const Box<Dim>& b, F&& f) {
  if (b.size() <= 0) return;
  if constexpr (Dim == 2) {
#pragma omp parallel for schedule(static) if (b.size() > 8192)
    for (int j = b.lo[1]; j < b.hi[1]; ++j) {
      std::ptrdiff_t idx = L.offset({b.lo[0], j});
      for (int i = b.lo[0]; i < b.hi[0]; ++i, ++idx) f(idx, std::array<int, 2>{i, j});
    }
  } else {
#pragma omp parallel for collapse(2) schedule(static) if (b.size() > 8192)
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j) {
        std::ptrdiff_t idx = L.offset({b.lo[0], j, k});
        for (int i = b.lo[0]; i < b.hi[0]; ++i, ++idx) f(idx, std::array<int, 3>{i, j, k});
      }
  }
}

/// Calls f(linear_index_of_row_start, I_row_start, row_length) for every x-row of box b, rows in
/// parallel: for kernels that want a plain inner loop the compiler can vectorise.
template <int Dim, class F>
void for_box_rows(const Layout<Dim>& L, const Box<Dim>& b, F&& f) {
  if (b.size() <= 0) return;
  const int len = b.hi[0] - b.lo[0];
  if constexpr (Dim == 2) {
#pragma omp parallel for schedule(static) if (b.size() > 8192)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      f(L.offset({b.lo[0], j}), std::array<int, 2>{b.lo[0], j}, len);
  } else {
#pragma omp parallel for collapse(2) schedule(static) if (b.size() > 8192)
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        f(L.offset({b.lo[0], j, k}), std::array<int, 3>{b.lo[0], j, k}, len);
  }
}

/// for_box_rows for stencils that read z-neighbours (3D; 2D is for_box_rows): the rows go
/// in y-tiles of about `tile_doubles` values per x-y plane, tile by tile, and within a tile
/// plane by plane, so the planes k-1, k, k+1 of a tile stay in the core's cache while the sweep
/// moves along z (docs/method/fluid.md §9, "Tiled predictor sweep"). Each row is still visited
/// once, so a kernel whose rows are independent gives the same results in any order. The (tile, k)
/// pairs are shared out statically in tile-major order, so each thread takes a contiguous run:
/// mostly whole tiles when there are many tiles, runs of planes within a tile when there are
/// few.
template <int Dim, class F>
void for_box_rows_tiled(const Layout<Dim>& L, const Box<Dim>& b, std::ptrdiff_t tile_doubles,
                        F&& f) {
  if constexpr (Dim == 2) {
    for_box_rows(L, b, f);
  } else {
    if (b.size() <= 0) return;
    const int len = b.hi[0] - b.lo[0];
    const int ny = b.hi[1] - b.lo[1];
    const int rows = static_cast<int>(std::clamp<std::ptrdiff_t>(
        tile_doubles / std::max<std::ptrdiff_t>(L.stride[1], 1), 1, std::max(ny, 1)));
    const int tiles = (ny + rows - 1) / rows;
#pragma omp parallel for collapse(2) schedule(static) if (b.size() > 8192)
    for (int t = 0; t < tiles; ++t)
      for (int k = b.lo[2]; k < b.hi[2]; ++k) {
        const int j1 = std::min(b.hi[1], b.lo[1] + (t + 1) * rows);
        for (int j = b.lo[1] + t * rows; j < j1; ++j)
          f(L.offset({b.lo[0], j, k}), std::array<int, 3>{b.lo[0], j, k}, len);
      }
  }
}

/// max over the box of f(linear_index, I) (f must return a value >= 0 for the 0 start to be
/// right).
template <int Dim, class F>
double max_over_box(const Layout<Dim>& L, const Box<Dim>& b, F&& f) {
  double m = 0.0;
  if (b.size() <= 0) return m;
  if constexpr (Dim == 2) {
#pragma omp parallel for schedule(static) reduction(max : m) if (b.size() > 8192)
    for (int j = b.lo[1]; j < b.hi[1]; ++j) {
      std::ptrdiff_t idx = L.offset({b.lo[0], j});
      for (int i = b.lo[0]; i < b.hi[0]; ++i, ++idx)
        m = std::max(m, f(idx, std::array<int, 2>{i, j}));
    }
  } else {
#pragma omp parallel for collapse(2) schedule(static) reduction(max : m) if (b.size() > 8192)
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j) {
        std::ptrdiff_t idx = L.offset({b.lo[0], j, k});
        for (int i = b.lo[0]; i < b.hi[0]; ++i, ++idx)
          m = std::max(m, f(idx, std::array<int, 3>{i, j, k}));
      }
  }
  return m;
}

/// sum over the box of f(linear_index, I).
template <int Dim, class F>
double sum_over_box(const Layout<Dim>& L, const Box<Dim>& b, F&& f) {
  double s = 0.0;
  if (b.size() <= 0) return s;
  if constexpr (Dim == 2) {
#pragma omp parallel for schedule(static) reduction(+ : s) if (b.size() > 8192)
    for (int j = b.lo[1]; j < b.hi[1]; ++j) {
      std::ptrdiff_t idx = L.offset({b.lo[0], j});
      for (int i = b.lo[0]; i < b.hi[0]; ++i, ++idx) s += f(idx, std::array<int, 2>{i, j});
    }
  } else {
#pragma omp parallel for collapse(2) schedule(static) reduction(+ : s) if (b.size() > 8192)
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j) {
        std::ptrdiff_t idx = L.offset({b.lo[0], j, k});
        for (int i = b.lo[0]; i < b.hi[0]; ++i, ++idx) s += f(idx, std::array<int, 3>{i, j, k});
      }
  }
  return s;
}

} // namespace velum::fluid
