#pragma once
// What the MPI tests share: plans made quickly and the same on every rank, the maximum of a
// value over the ranks (each verdict is reduced, so all ranks agree), and the difference of a
// slab field from the serial one.
#include "velum/fluid/distributed/halo.hpp"
#include "velum/fluid/distributed/slab_layout.hpp"
#include "velum/fluid/mac_index.hpp"
#include "velum/fluid/spectral_solver.hpp"

#include <algorithm>
#include <cmath>
#include <mpi.h>

namespace velum::fluid::mpi_test {

/// FFTW_ESTIMATE plans (deterministic), no wisdom file, one thread.
inline FftOptions options(bool fft_thomas) {
  FftOptions opt;
  opt.rigor = FftRigor::estimate;
  opt.wisdom_file = "none";
  opt.threads = 1;
  opt.fft_thomas = fft_thomas;
  return opt;
}

inline double global_max(double v) {
  double g = 0.0;
  MPI_Allreduce(&v, &g, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return g;
}

/// The slab field gathered on rank 0 against the serial field of component c (c = -1: cells) on
/// its points: on rank 0, err := max(err, max |slab - serial|), scale := max(scale, max
/// |serial|); the other ranks only send (collective).
template <int Dim>
void add_difference(const distributed::SlabLayout<Dim>& sl, const Field<Dim>& slab,
                    const Field<Dim>& serial, int c, double& err, double& scale) {
  const bool root = sl.rank() == 0;
  Field<Dim> back(serial.layout());
  distributed::gather(sl, slab, root ? &back : nullptr, c);
  if (!root) return;
  for_box(serial.layout(), mac::points(sl.grid(), c),
          [&](std::ptrdiff_t idx, const std::array<int, Dim>&) {
            err = std::max(err, std::abs(back.data()[idx] - serial.data()[idx]));
            scale = std::max(scale, std::abs(serial.data()[idx]));
          });
}

} // namespace velum::fluid::mpi_test
