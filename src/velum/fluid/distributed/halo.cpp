#include "velum/fluid/distributed/halo.hpp"

#include "velum/core/error.hpp"

#include <algorithm>
#include <climits>
#include <vector>

namespace velum::fluid::distributed {

namespace {

constexpr int kTagBelow = 101; // a plane going up, into the upper rank's ghosts below its slab
constexpr int kTagAbove = 102; // a plane going down, into the lower rank's ghosts above its slab
constexpr int kTagScatter = 103;
constexpr int kTagGather = 104;

/// Position of x-row I of box b in the box's values packed with x fastest.
template <int Dim>
std::ptrdiff_t packed_row(const Box<Dim>& b, const std::array<int, Dim>& I) {
  std::ptrdiff_t r = 0;
  for (int d = Dim - 1; d >= 1; --d) r = r * (b.hi[d] - b.lo[d]) + (I[d] - b.lo[d]);
  return r * (b.hi[0] - b.lo[0]);
}

template <int Dim>
void pack(const Layout<Dim>& L, const double* f, const Box<Dim>& b, double* out) {
  for_box_rows(L, b, [&](std::ptrdiff_t idx0, const std::array<int, Dim>& I, int len) {
    std::copy(f + idx0, f + idx0 + len, out + packed_row<Dim>(b, I));
  });
}

template <int Dim>
void unpack(const Layout<Dim>& L, double* f, const Box<Dim>& b, const double* in) {
  for_box_rows(L, b, [&](std::ptrdiff_t idx0, const std::array<int, Dim>& I, int len) {
    const double* src = in + packed_row<Dim>(b, I);
    std::copy(src, src + len, f + idx0);
  });
}

template <int Dim>
Box<Dim> shifted(Box<Dim> b, int shift) {
  b.lo[Dim - 1] += shift;
  b.hi[Dim - 1] += shift;
  return b;
}

int message_size(long values) {
  VELUM_CHECK(values <= INT_MAX, "slab fields: a message of {} doubles exceeds MPI's int count",
              values);
  return static_cast<int>(values);
}

/// The box, in the whole grid's indices, that a slab of rank r and the whole field both store
/// along the other axes (ghost layers of both), planes [k0, k1) of the last axis.
template <int Dim>
Box<Dim> common_box(const SlabLayout<Dim>& sl, int whole_ghost, int k0, int k1) {
  const int gm = std::min(sl.ghost(), whole_ghost);
  Box<Dim> b;
  for (int d = 0; d < Dim - 1; ++d) {
    b.lo[d] = -gm;
    b.hi[d] = sl.grid().cells[d] + 1 + gm;
  }
  b.lo[Dim - 1] = k0;
  b.hi[Dim - 1] = std::max(k0, k1);
  return b;
}

/// The whole field's ghost layers, from rank 0 to every rank (collective); rank 0 checks it
/// was given a field of the whole grid.
template <int Dim>
int whole_ghosts(const SlabLayout<Dim>& sl, const Field<Dim>* whole) {
  int g = 0;
  if (sl.rank() == 0) {
    VELUM_CHECK(whole != nullptr && whole->layout().n == sl.grid().cells,
                "slab fields: rank 0 needs a field of the whole grid");
    g = whole->layout().g;
  }
  MPI_Bcast(&g, 1, MPI_INT, 0, sl.comm());
  return g;
}

} // namespace

template <int Dim>
std::size_t exchange_halo(const SlabLayout<Dim>& sl, double* f, HaloSide side, int width) {
  const Layout<Dim>& L = sl.layout();
  VELUM_CHECK(width >= 0 && width <= L.g, "halo exchange: width {} for a layout of {} ghost layers",
              width, L.g);
  const int m = sl.count();
  if (m == 0) return 0;
  const std::ptrdiff_t plane = L.stride[Dim - 1]; // one whole stored plane of the last axis
  const int n = message_size(plane);
  auto at = [&](int l) { return f + static_cast<std::ptrdiff_t>(l + L.g) * plane; };
  // Round t fills the ghost planes at distance t: below from the lower rank's plane count - t,
  // above from the upper rank's plane t - 1. On a slab thinner than t that plane is one of its
  // own ghosts, filled in an earlier round, so the planes are passed on from further ranks.
  for (int t = 1; t <= width; ++t) {
    if (side != HaloSide::above)
      MPI_Sendrecv(at(m - t), n, MPI_DOUBLE, sl.upper(), kTagBelow, at(-t), n, MPI_DOUBLE,
                   sl.lower(), kTagBelow, sl.comm(), MPI_STATUS_IGNORE);
    if (side != HaloSide::below)
      MPI_Sendrecv(at(t - 1), n, MPI_DOUBLE, sl.lower(), kTagAbove, at(m - 1 + t), n, MPI_DOUBLE,
                   sl.upper(), kTagAbove, sl.comm(), MPI_STATUS_IGNORE);
  }
  return halo_bytes(sl, side, width);
}

template <int Dim>
std::size_t halo_bytes(const SlabLayout<Dim>& sl, HaloSide side, int width) {
  if (sl.count() == 0) return 0;
  auto other = [&](int r) { return r != MPI_PROC_NULL && r != sl.rank(); };
  std::size_t planes = 0;
  if (side != HaloSide::above && other(sl.upper())) planes += static_cast<std::size_t>(width);
  if (side != HaloSide::below && other(sl.lower())) planes += static_cast<std::size_t>(width);
  return planes * static_cast<std::size_t>(sl.layout().stride[Dim - 1]) * sizeof(double);
}

template <int Dim>
void scatter(const SlabLayout<Dim>& sl, const Field<Dim>* whole, Field<Dim>& f) {
  const int gw = whole_ghosts(sl, whole);
  auto box_of = [&](int r) { // rank r's planes that the whole field stores
    const auto rr = static_cast<std::size_t>(r);
    const int s = sl.starts()[rr], m = sl.counts()[rr];
    if (m == 0) return Box<Dim>{};
    const int k0 = std::max(s - sl.ghost(), -gw);
    const int k1 = std::min(s + m + sl.ghost(), sl.grid().cells[Dim - 1] + gw) + 1;
    return common_box(sl, gw, k0, k1);
  };
  std::vector<double> buf;
  if (sl.rank() == 0) {
    for (int r = 0; r < sl.ranks(); ++r) {
      const Box<Dim> b = box_of(r);
      if (b.size() == 0) continue;
      buf.resize(static_cast<std::size_t>(b.size()));
      pack(whole->layout(), whole->data(), b, buf.data());
      if (r == 0)
        unpack(sl.layout(), f.data(), shifted(b, -sl.start()), buf.data());
      else
        MPI_Send(buf.data(), message_size(b.size()), MPI_DOUBLE, r, kTagScatter, sl.comm());
    }
    return;
  }
  const Box<Dim> b = box_of(sl.rank());
  if (b.size() == 0) return;
  buf.resize(static_cast<std::size_t>(b.size()));
  MPI_Recv(buf.data(), message_size(b.size()), MPI_DOUBLE, 0, kTagScatter, sl.comm(),
           MPI_STATUS_IGNORE);
  unpack(sl.layout(), f.data(), shifted(b, -sl.start()), buf.data());
}

template <int Dim>
void gather(const SlabLayout<Dim>& sl, const Field<Dim>& f, Field<Dim>* whole, int c) {
  const int gw = whole_ghosts(sl, whole);
  const int n = sl.grid().cells[Dim - 1];
  const bool wall_face = c == Dim - 1 && !sl.grid().periodic(Dim - 1);
  auto box_of = [&](int r) { // rank r's owned planes (SlabLayout::owned)
    const auto rr = static_cast<std::size_t>(r);
    const int s = sl.starts()[rr], m = sl.counts()[rr];
    if (m == 0) return Box<Dim>{};
    return common_box(sl, gw, s, s + m + (wall_face && s + m == n ? 1 : 0));
  };
  std::vector<double> buf;
  if (sl.rank() != 0) {
    const Box<Dim> b = box_of(sl.rank());
    if (b.size() == 0) return;
    buf.resize(static_cast<std::size_t>(b.size()));
    pack(sl.layout(), f.data(), shifted(b, -sl.start()), buf.data());
    MPI_Send(buf.data(), message_size(b.size()), MPI_DOUBLE, 0, kTagGather, sl.comm());
    return;
  }
  for (int r = 0; r < sl.ranks(); ++r) {
    const Box<Dim> b = box_of(r);
    if (b.size() == 0) continue;
    buf.resize(static_cast<std::size_t>(b.size()));
    if (r == 0)
      pack(sl.layout(), f.data(), shifted(b, -sl.start()), buf.data());
    else
      MPI_Recv(buf.data(), message_size(b.size()), MPI_DOUBLE, r, kTagGather, sl.comm(),
               MPI_STATUS_IGNORE);
    unpack(whole->layout(), whole->data(), b, buf.data());
  }
}

template std::size_t exchange_halo<2>(const SlabLayout<2>&, double*, HaloSide, int);
template std::size_t exchange_halo<3>(const SlabLayout<3>&, double*, HaloSide, int);
template std::size_t halo_bytes<2>(const SlabLayout<2>&, HaloSide, int);
template std::size_t halo_bytes<3>(const SlabLayout<3>&, HaloSide, int);
template void scatter<2>(const SlabLayout<2>&, const Field<2>*, Field<2>&);
template void scatter<3>(const SlabLayout<3>&, const Field<3>*, Field<3>&);
template void gather<2>(const SlabLayout<2>&, const Field<2>&, Field<2>*, int);
template void gather<3>(const SlabLayout<3>&, const Field<3>&, Field<3>*, int);

} // namespace velum::fluid::distributed
