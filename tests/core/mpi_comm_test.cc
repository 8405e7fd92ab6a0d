#include "core/mpi_comm.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

namespace unipoint {
namespace {

// Not started by a launcher, so MPI must stay uninitialised and every call is the one-rank
// fallback (the multi-rank behaviour is tested by mpi_comm_ranks under mpirun, tests/CMakeLists).
TEST(MpiComm, OneRankWhenNotLaunched) {
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  ::unsetenv("PMI_SIZE");
  ::unsetenv("PMIX_RANK");
  ::unsetenv("SLURM_STEP_ID");
  int argc = 0;
  char** argv = nullptr;
  ASSERT_FALSE(mpi::launched_by_mpi());
  mpi::init_if_launched(&argc, &argv);
  EXPECT_FALSE(mpi::active());
  EXPECT_EQ(mpi::rank(), 0);
  EXPECT_EQ(mpi::size(), 1);

  std::vector<float> f = {1.5f, -2.0f};
  std::vector<double> d = {3.25};
  mpi::allreduce_sum(f.data(), f.size());
  mpi::allreduce_sum(d.data(), d.size());
  EXPECT_EQ(f, (std::vector<float>{1.5f, -2.0f}));
  EXPECT_EQ(d, (std::vector<double>{3.25}));
  mpi::barrier();
  EXPECT_EQ(mpi::gather_strings_to_root(std::string("a\0b", 3)),
            (std::vector<std::string>{std::string("a\0b", 3)}));
  mpi::finalize();
}

TEST(MpiComm, LauncherDetectedFromEnvironment) {
  ::setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
  EXPECT_TRUE(mpi::launched_by_mpi());
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  // a Slurm batch script is not a job step: SLURM_PROCID alone must not count
  ::setenv("SLURM_PROCID", "0", 1);
  EXPECT_FALSE(mpi::launched_by_mpi());
  ::setenv("SLURM_STEP_ID", "0", 1);
  EXPECT_TRUE(mpi::launched_by_mpi());
  ::unsetenv("SLURM_STEP_ID");
  ::unsetenv("SLURM_PROCID");
  EXPECT_FALSE(mpi::launched_by_mpi());
}

}  // namespace
}  // namespace unipoint
