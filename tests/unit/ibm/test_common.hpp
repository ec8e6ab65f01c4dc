#pragma once
// Shared helpers for the ibm tests.
#include "velum/core/validation_row.hpp"
#include "velum/fluid/navier_stokes.hpp"
#include "velum/ibm/validation.hpp"

#include <cstdlib>
#include <gtest/gtest.h>
#include <iostream>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace velum::ibm::testing {

/// The ibm tests run on one thread unless OMP_NUM_THREADS says otherwise: their grids are small,
/// and on a shared, oversubscribed machine thread-team barriers cost 10-100x the work.
inline const bool kSingleThreaded = [] {
#ifdef _OPENMP
  if (std::getenv("OMP_NUM_THREADS") == nullptr) omp_set_num_threads(1);
#endif
  return true;
}();

/// Fast planner, no wisdom file, predictor stored for the forcing.
inline fluid::FluidParams test_params(double nu, double dt) {
  fluid::FluidParams p;
  p.nu = nu;
  p.dt = dt;
  p.store_predictor = true;
  p.fft.rigor = fluid::FftRigor::estimate;
  p.fft.wisdom_file = "none";
  return p;
}

/// Every row must pass; prints the table (always, so the numbers are in the log).
inline void expect_all_pass(const std::vector<ValidationRow>& rows) {
  ASSERT_FALSE(rows.empty());
  bool all = true;
  for (const auto& r : rows) all = all && r.pass;
  EXPECT_TRUE(all) << format_rows(rows);
  std::cout << format_rows(rows);
}

} // namespace velum::ibm::testing
