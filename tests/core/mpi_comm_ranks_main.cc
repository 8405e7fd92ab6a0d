// Run under `mpirun -np N` by ctest (tests/CMakeLists.txt, only when MPI was found): every rank
// checks the collectives of core/mpi_comm.h against values it can compute alone. Exits non-zero
// on the first wrong value, which makes mpirun, and so the test, fail.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/mpi_comm.h"

namespace {

int g_failures = 0;

void expect(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "rank %d: FAILED: %s\n", unipoint::mpi::rank(), what.c_str());
    ++g_failures;
  }
}

}  // namespace

int main(int argc, char** argv) {
  namespace mpi = unipoint::mpi;
  const int expected_size = argc > 1 ? std::atoi(argv[1]) : 2;
  mpi::init_if_launched(&argc, &argv);
  expect(mpi::built_with_mpi(), "built with MPI");
  expect(mpi::active(), "MPI initialised under the launcher");
  expect(mpi::size() == expected_size,
         "size " + std::to_string(mpi::size()) + " == " + std::to_string(expected_size));
  const int r = mpi::rank(), n = mpi::size();

  // floats: rank r contributes (r + 1) * (i + 1) - exact in float, so the sum is exact too
  std::vector<float> f(1000);
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = static_cast<float>((r + 1) * (i + 1));
  mpi::allreduce_sum(f.data(), f.size());
  const int tri = n * (n + 1) / 2;  // sum of (r + 1) over ranks
  for (std::size_t i = 0; i < f.size(); ++i) {
    expect(f[i] == static_cast<float>(tri * (i + 1)), "float allreduce at " + std::to_string(i));
  }

  // doubles: a value only one rank has reaches all of them
  std::vector<double> d = {r == n - 1 ? 0.125 : 0.0, -1.0 * r};
  mpi::allreduce_sum(d.data(), d.size());
  expect(d[0] == 0.125, "double allreduce from the last rank");
  expect(d[1] == -1.0 * (n * (n - 1) / 2), "double allreduce of -rank");
  mpi::allreduce_sum(d.data(), 0);  // zero elements is legal and changes nothing
  expect(d[0] == 0.125, "allreduce of 0 elements");

  // strings of different lengths, with a NUL byte, arrive at rank 0 in rank order
  const std::string mine = std::string(static_cast<std::size_t>(r) + 1, static_cast<char>('a' + r)) +
                           std::string(1, '\0') + std::to_string(r);
  const std::vector<std::string> all = mpi::gather_strings_to_root(mine);
  if (r == 0) {
    expect(static_cast<int>(all.size()) == n, "rank 0 gathers one string per rank");
    for (int i = 0; i < n && i < static_cast<int>(all.size()); ++i) {
      const std::string want =
          std::string(static_cast<std::size_t>(i) + 1, static_cast<char>('a' + i)) +
          std::string(1, '\0') + std::to_string(i);
      expect(all[i] == want, "string of rank " + std::to_string(i));
    }
  } else {
    expect(all.empty(), "non-root ranks gather nothing");
  }
  mpi::barrier();
  mpi::finalize();
  expect(!mpi::active(), "finalised");
  if (g_failures == 0) std::printf("rank %d of %d: mpi_comm collectives ok\n", r, n);
  return g_failures == 0 ? 0 : 1;
}
