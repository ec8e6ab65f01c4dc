// The main() of the MPI test programs: MPI and FFTW-MPI for the run (MpiSession), Google Test's
// output from rank 0 only (every verdict is reduced over the ranks, so all ranks agree).
#include "velum/fluid/distributed/slab_poisson.hpp"

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  velum::fluid::distributed::MpiSession mpi(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (velum::fluid::distributed::MpiSession::rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
