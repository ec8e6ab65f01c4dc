// Slab fields and the distributed projection (fluid/distributed/slab_layout.hpp, halo.hpp,
// slab_projection.hpp) against the serial ones (docs/method/fluid.md §10): the halo exchange
// fills exactly the planes it should on periodic and wall-bounded last axes, uneven slabs and
// ranks without planes; scatter and gather are inverse; the projection of a random u* on the
// slabs equals NavierStokes::project() on the whole grid; the reductions equal the serial ones.
// Run under mpirun on 1-4 ranks (tests/mpi/CMakeLists.txt); the verdicts are reduced over the
// ranks, so all ranks agree.
#include "velum/fluid/distributed/halo.hpp"
#include "velum/fluid/distributed/slab_layout.hpp"
#include "velum/fluid/distributed/slab_poisson.hpp"
#include "velum/fluid/distributed/slab_projection.hpp"
#include "velum/fluid/mac_index.hpp"
#include "velum/fluid/navier_stokes.hpp"

#include "mpi_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace velum;
using namespace velum::fluid;
using velum::fluid::mpi_test::add_difference;
using velum::fluid::mpi_test::global_max;
using velum::fluid::mpi_test::options;
using namespace velum::fluid::distributed;

namespace {

/// The slab of this rank when the counts per rank are `counts` (cycled if shorter than the
/// ranks; the last rank takes what is left).
std::pair<int, int> slab_of(const std::vector<int>& counts, int n) {
  const int rank = MpiSession::rank(), ranks = MpiSession::size();
  int start = 0;
  for (int r = 0; r < rank; ++r) start += counts[static_cast<std::size_t>(r) % counts.size()];
  start = std::min(start, n);
  const int count =
      rank == ranks - 1
          ? n - start
          : std::min(counts[static_cast<std::size_t>(rank) % counts.size()], n - start);
  return {start, count};
}

/// A value no exchange writes.
constexpr double kUntouched = -1e300;

/// A distinct value per component and grid point.
template <int Dim>
double tag(int c, const std::array<int, Dim>& I) {
  double v = 1000.0 * (c + 2);
  double scale = 1.0;
  for (int d = 0; d < Dim; ++d, scale *= 0.01) v += scale * (I[d] + 5);
  return v;
}

/// Fills the owned planes of a slab field with tag(), the other planes with kUntouched,
/// exchanges `width` planes and returns the number of stored values that differ from what they
/// should be: tag() of the plane's periodic image, of the plane itself inside the grid (the wall
/// face plane of c = the last axis included), kUntouched beyond a wall.
template <int Dim>
long halo_errors(const GridSpec<Dim>& g, const std::vector<int>& counts, int ghost, int width,
                 int c, std::size_t* bytes = nullptr) {
  constexpr int D = Dim - 1;
  const int n = g.cells[D];
  const auto [start, count] = slab_of(counts, n);
  SlabLayout<Dim> sl(MPI_COMM_WORLD, g, start, count, ghost);
  const Layout<Dim>& L = sl.layout();
  Field<Dim> f(L);
  const bool wall_face = c == D && !g.periodic(D);
  const Box<Dim> own = sl.owned(c);
  for_box(L, L.storage_box(), [&](std::ptrdiff_t idx, const std::array<int, Dim>& I) {
    f.data()[idx] = own.lo[D] <= I[D] && I[D] < own.hi[D] ? tag<Dim>(c, sl.global(I)) : kUntouched;
  });
  const std::size_t sent = exchange_halo(sl, f.data(), HaloSide::both, width);
  if (bytes) *bytes = sent;
  EXPECT_EQ(sent, halo_bytes(sl, HaloSide::both, width));
  long bad = 0;
  if (count == 0) return 0;
  for_box(L, L.storage_box(), [&](std::ptrdiff_t idx, const std::array<int, Dim>& I) {
    std::array<int, Dim> J = sl.global(I);
    const int l = I[D];
    const bool filled = (l >= own.lo[D] && l < own.hi[D]) || (l < 0 && l >= -width) ||
                        (l >= count && l < count + width);
    double want = kUntouched;
    if (filled) {
      if (g.periodic(D)) {
        J[D] = (J[D] % n + n) % n;
        want = tag<Dim>(c, J);
      } else if (J[D] >= 0 && (J[D] < n || (wall_face && J[D] == n))) {
        want = tag<Dim>(c, J);
      }
    }
    if (f.data()[idx] != want) {
#pragma omp atomic
      ++bad;
    }
  });
  return bad;
}

template <int Dim>
GridSpec<Dim> grid_with_last_axis(const std::array<int, Dim>& n, bool walls) {
  Vec<Dim> len;
  for (int d = 0; d < Dim; ++d) len[d] = 0.8 + 0.3 * d; // anisotropic spacing on purpose
  GridSpec<Dim> g = GridSpec<Dim>::box(n, len);
  if (walls) {
    g.face(Dim - 1, 0).type = BcType::wall;
    g.face(Dim - 1, 1).type = BcType::wall;
  }
  return g;
}

} // namespace

TEST(Halo, PlanesOnPeriodicAndWallAxesUnevenSlabsAndEmptyRanks) {
  // 9 planes: FFTW's blocks (on 4 ranks 3, 3, 3, 0), and uneven slabs with a rank of one plane
  // and one of none between others (1, 8 on 2 ranks; 5, 0, 4 on 3; 2, 1, 0, 6 on 4).
  const int ranks = MpiSession::size();
  const int block = (9 + ranks - 1) / ranks;
  const std::vector<std::vector<int>> splits{{block},
                                             ranks == 2   ? std::vector<int>{1, 8}
                                             : ranks == 3 ? std::vector<int>{5, 0, 4}
                                             : ranks == 4 ? std::vector<int>{2, 1, 0, 6}
                                                          : std::vector<int>{9}};
  long bad = 0;
  for (bool walls : {false, true})
    for (const auto& split : splits)
      for (int c : {-1, 0, 1}) {
        // Width 2 on ghost 2 passes planes on through the one-plane slab.
        bad += halo_errors<2>(grid_with_last_axis<2>({5, 9}, walls), split, 1, 1, c);
        bad += halo_errors<2>(grid_with_last_axis<2>({5, 9}, walls), split, 2, 2, c);
        bad += halo_errors<3>(grid_with_last_axis<3>({4, 3, 9}, walls), split, 1, 1, c);
        bad += halo_errors<3>(grid_with_last_axis<3>({4, 3, 9}, walls), split, 2, 2, c + 1);
      }
  long all = 0;
  MPI_Allreduce(&bad, &all, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(all, 0);
}

TEST(Halo, BytesSentArePlanesToOtherRanks) {
  // Periodic, even slabs of 3 planes: one whole stored plane each way to other ranks (none on
  // one rank, which exchanges with itself); (4 + 3) (3 + 3) values per plane in 3D.
  const int ranks = MpiSession::size();
  std::size_t bytes = 0;
  EXPECT_EQ(halo_errors<3>(grid_with_last_axis<3>({4, 2, 3 * ranks}, false), {3}, 1, 1, -1, &bytes),
            0);
  EXPECT_EQ(bytes, ranks == 1 ? 0u : 2u * 7 * 5 * 8);
}

TEST(Halo, ScatterThenGatherGivesTheWholeField) {
  const int ranks = MpiSession::size();
  for (bool walls : {false, true}) {
    const GridSpec<3> g = grid_with_last_axis<3>({5, 4, 7}, walls);
    const Layout<3> whole_layout(g.cells, 1);
    const auto [start, count] = slab_of({(7 + ranks - 1) / ranks}, 7);
    SlabLayout<3> sl(MPI_COMM_WORLD, g, start, count, 2);
    for (int c = -1; c < 3; ++c) {
      Field<3> whole(whole_layout), back(whole_layout), slab(sl.layout());
      std::mt19937 rng(5 + static_cast<unsigned>(c));
      std::uniform_real_distribution<double> dist(-1, 1);
      for (std::size_t q = 0; q < whole_layout.total; ++q) whole.data()[q] = dist(rng);
      scatter(sl, &whole, slab);
      gather(sl, slab, &back, c);
      // The slab holds the whole field's values over its storage (both layouts' ghosts).
      long bad = 0;
      const Box<3> common = intersect(sl.layout().storage_box(), [&] {
        Box<3> b = whole_layout.storage_box();
        b.lo[2] -= start;
        b.hi[2] -= start;
        return b;
      }());
      if (count > 0)
        for_box(sl.layout(), common, [&](std::ptrdiff_t idx, const std::array<int, 3>& I) {
          if (slab.data()[idx] != whole[sl.global(I)]) ++bad;
        });
      long all = 0;
      MPI_Allreduce(&bad, &all, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
      EXPECT_EQ(all, 0) << "scatter, component " << c;
      if (MpiSession::rank() == 0) {
        long diff = 0;
        for_box(whole_layout, mac::points(g, c),
                [&](std::ptrdiff_t idx, const std::array<int, 3>&) {
                  if (back.data()[idx] != whole.data()[idx]) ++diff;
                });
        EXPECT_EQ(diff, 0) << "gather, component " << c;
      }
    }
  }
}

namespace {

/// The serial and the distributed projection of one random u* and p; returns the largest
/// difference over the grid relative to the largest serial value (u and p separately) and
/// checks the divergence and the reductions.
template <int Dim>
void compare_projection(const GridSpec<Dim>& g, bool fft_thomas, const char* name) {
  FluidParams params;
  params.nu = 0.02;
  params.dt = 0.003;
  params.self_test = false;
  params.fft = options(fft_thomas);
  NavierStokes<Dim> ns(g, params);
  ns.set_initial([](const Vec<Dim>&) { return Vec<Dim>{}; }, {}, 0.0, false);
  ns.predict(); // sets dt; leaves u and p as they are
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> dist(-1, 1);
  for (int c = 0; c < Dim; ++c)
    for_box(ns.layout(), ns.unknowns(c), [&](std::ptrdiff_t idx, const std::array<int, Dim>&) {
      ns.u(c).data()[idx] = dist(rng);
    });
  for_box(ns.layout(), ns.points(-1),
          [&](std::ptrdiff_t idx, const std::array<int, Dim>&) { ns.p().data()[idx] = dist(rng); });
  ns.refresh(); // u*'s ghosts and wall faces, max |u|
  ns.predict(); // the CFL number of this u*
  const double serial_div_before = ns.max_divergence();
  const double serial_cfl = ns.stats().cfl;
  const double serial_umax = ns.stats().u_max;

  SlabProjection<Dim> proj(MPI_COMM_WORLD, g, params.fft);
  const SlabLayout<Dim>& sl = proj.layout();
  const bool root = MpiSession::rank() == 0;
  std::array<Field<Dim>, Dim> u;
  for (int c = 0; c < Dim; ++c) {
    u[static_cast<std::size_t>(c)] = Field<Dim>(sl.layout());
    scatter(sl, root ? &ns.u(c) : nullptr, u[static_cast<std::size_t>(c)]);
  }
  Field<Dim> p(sl.layout());
  scatter(sl, root ? &ns.p() : nullptr, p);

  // The reductions on u* (the ghost plane above from the neighbour, not from the scatter).
  for (auto& f : u) exchange_halo(sl, f.data(), HaloSide::above);
  EXPECT_EQ(max_divergence(sl, u), serial_div_before) << name;
  EXPECT_EQ(cfl_number(sl, u, ns.dt()), serial_cfl) << name;
  const std::array<double, Dim> um = max_velocity(sl, u);
  EXPECT_EQ(*std::max_element(um.begin(), um.end()), serial_umax) << name;

  ns.project();
  proj.project(u, p, ns.dt(), params.nu);

  double err_u = 0.0, err_p = 0.0, scale_u = 0.0, scale_p = 0.0;
  for (int c = 0; c < Dim; ++c) add_difference<Dim>(sl, u[c], ns.u(c), c, err_u, scale_u);
  add_difference<Dim>(sl, p, ns.p(), -1, err_p, scale_p);
  const double rel_u = global_max(root ? err_u / scale_u : 0.0);
  const double rel_p = global_max(root ? err_p / scale_p : 0.0);
  EXPECT_LE(rel_u, 1e-12) << name;
  EXPECT_LE(rel_p, 1e-12) << name;
  // max |D u| h / max |u| at round-off, as the serial projection leaves it.
  const double div = max_divergence(sl, u);
  const std::array<double, Dim> umax = max_velocity(sl, u);
  double hmin = g.spacing[0];
  for (int d = 1; d < Dim; ++d) hmin = std::min(hmin, g.spacing[d]);
  const double div_number = div * hmin / *std::max_element(umax.begin(), umax.end());
  EXPECT_LE(div_number, 1e-13) << name;
  if (root)
    std::printf("[ projection ] %-28s %d ranks: |u - u_serial| %.2e, |p - p_serial| %.2e "
                "(relative); max|D u| h/U %.2e (serial %.2e); %zu B sent by rank 0 (halo %zu)\n",
                name, MpiSession::size(), rel_u, rel_p, div_number,
                ns.max_divergence() * hmin / ns.stats().u_max, proj.bytes_sent_per_projection(),
                proj.halo_bytes_per_projection());
}

} // namespace

TEST(SlabProjection, EqualsTheSerialProjection2D) {
  // 10 rows: uneven slabs on 3 and 4 ranks (4, 4, 2 and 3, 3, 3, 1).
  compare_projection<2>(grid_with_last_axis<2>({12, 10}, false), true, "2D periodic");
  compare_projection<2>(grid_with_last_axis<2>({12, 10}, true), true, "2D walls in y");
  GridSpec<2> cavity = grid_with_last_axis<2>({12, 10}, true);
  cavity.face(0, 0).type = BcType::wall;
  cavity.face(0, 1).type = BcType::wall;
  cavity.face(1, 1).velocity = {1.0, 0.0}; // a lid
  compare_projection<2>(cavity, true, "2D cavity");
}

TEST(SlabProjection, EqualsTheSerialProjection3D) {
  // 9 planes: 3, 3, 3, 0 on 4 ranks (a rank without planes).
  compare_projection<3>(grid_with_last_axis<3>({8, 8, 9}, false), false, "3D periodic, r2r");
  GridSpec<3> xwalls = grid_with_last_axis<3>({8, 8, 9}, false);
  xwalls.face(0, 0).type = BcType::wall;
  xwalls.face(0, 1).type = BcType::wall;
  compare_projection<3>(xwalls, true, "3D walls in x, r2c+Thomas");
  compare_projection<3>(grid_with_last_axis<3>({8, 8, 9}, true), true, "3D walls in z");
  GridSpec<3> channel = grid_with_last_axis<3>({8, 8, 9}, true);
  channel.face(1, 0).type = BcType::wall;
  channel.face(1, 1).type = BcType::wall;
  compare_projection<3>(channel, false, "3D walls in y and z");
}
