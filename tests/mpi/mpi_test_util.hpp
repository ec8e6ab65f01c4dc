#pragma once
// What the MPI tests share: plans made quickly and the same on every rank, and the maximum of a
// value over the ranks (each verdict is reduced, so all ranks agree).
#include "velum/fluid/spectral_solver.hpp"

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

} // namespace velum::fluid::mpi_test
