#include "core/mpi_comm.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#if UNIPOINT_WITH_MPI
// the C API only: OpenMPI's deprecated C++ bindings do not compile warning-free
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace unipoint::mpi {
namespace {

bool env_set(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0';
}

#if UNIPOINT_WITH_MPI
bool g_we_initialised = false;

bool mpi_running() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  return initialised && !finalised;
}

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) {
    char text[MPI_MAX_ERROR_STRING];
    int len = 0;
    MPI_Error_string(rc, text, &len);
    throw std::runtime_error(std::string("MPI: ") + what + " failed: " + std::string(text, len));
  }
}

// MPI counts are int: large buffers go in chunks of at most INT_MAX elements
template <typename T>
void allreduce_chunks(T* data, std::size_t n, MPI_Datatype type) {
  if (!mpi_running() || size() == 1) return;
  while (n > 0) {
    const int count = static_cast<int>(std::min<std::size_t>(n, INT_MAX));
    check(MPI_Allreduce(MPI_IN_PLACE, data, count, type, MPI_SUM, MPI_COMM_WORLD),
          "MPI_Allreduce");
    data += count;
    n -= static_cast<std::size_t>(count);
  }
}
#endif

}  // namespace

bool built_with_mpi() { return UNIPOINT_WITH_MPI != 0; }

bool launched_by_mpi() {
  // OpenMPI's mpirun, PMI-1/2 launchers (MPICH hydra, srun --mpi=pmi2), PMIx (srun --mpi=pmix),
  // and a Slurm job step (srun sets SLURM_STEP_ID; a batch script alone does not start ranks)
  return env_set("OMPI_COMM_WORLD_SIZE") || env_set("PMI_SIZE") || env_set("PMIX_RANK") ||
         (env_set("SLURM_STEP_ID") && env_set("SLURM_PROCID"));
}

void init_if_launched(int* argc, char*** argv) {
#if UNIPOINT_WITH_MPI
  if (!launched_by_mpi()) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) return;
  int provided = 0;
  check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  g_we_initialised = true;
  // errors come back as codes and become exceptions (check) instead of aborting silently
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
#else
  (void)argc;
  (void)argv;
#endif
}

void finalize() {
#if UNIPOINT_WITH_MPI
  if (g_we_initialised && mpi_running()) MPI_Finalize();
  g_we_initialised = false;
#endif
}

bool active() {
#if UNIPOINT_WITH_MPI
  return mpi_running();
#else
  return false;
#endif
}

int rank() {
#if UNIPOINT_WITH_MPI
  if (!mpi_running()) return 0;
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
#else
  return 0;
#endif
}

int size() {
#if UNIPOINT_WITH_MPI
  if (!mpi_running()) return 1;
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
#else
  return 1;
#endif
}

void allreduce_sum(float* data, std::size_t n) {
#if UNIPOINT_WITH_MPI
  allreduce_chunks(data, n, MPI_FLOAT);
#else
  (void)data;
  (void)n;
#endif
}

void allreduce_sum(double* data, std::size_t n) {
#if UNIPOINT_WITH_MPI
  allreduce_chunks(data, n, MPI_DOUBLE);
#else
  (void)data;
  (void)n;
#endif
}

void barrier() {
#if UNIPOINT_WITH_MPI
  if (mpi_running() && size() > 1) check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
#endif
}

std::vector<std::string> gather_strings_to_root(const std::string& s) {
#if UNIPOINT_WITH_MPI
  if (mpi_running() && size() > 1) {
    if (s.size() > static_cast<std::size_t>(INT_MAX)) {
      throw std::runtime_error("MPI: gather_strings_to_root: a string of " +
                               std::to_string(s.size()) + " bytes exceeds MPI's 2 GiB count");
    }
    const int n = size();
    const int me = rank();
    // lengths first, so rank 0 can place every rank's bytes
    int len = static_cast<int>(s.size());
    std::vector<int> lens(me == 0 ? n : 0);
    check(MPI_Gather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
    std::vector<int> offsets(lens.size(), 0);
    std::int64_t total = 0;
    for (std::size_t i = 0; i < lens.size(); ++i) {
      if (total + lens[i] > INT_MAX) {
        throw std::runtime_error("MPI: gather_strings_to_root: more than 2 GiB in total");
      }
      offsets[i] = static_cast<int>(total);
      total += lens[i];
    }
    std::string all(static_cast<std::size_t>(total), '\0');
    check(MPI_Gatherv(s.data(), len, MPI_CHAR, all.data(), lens.data(), offsets.data(), MPI_CHAR,
                      0, MPI_COMM_WORLD),
          "MPI_Gatherv");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < lens.size(); ++i) out.push_back(all.substr(offsets[i], lens[i]));
    return out;
  }
#endif
  return {s};
}

void abort_all(int exit_code) {
#if UNIPOINT_WITH_MPI
  if (mpi_running() && size() > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
#endif
  std::exit(exit_code);
}

}  // namespace unipoint::mpi
