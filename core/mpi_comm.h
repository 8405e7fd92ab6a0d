#pragma once
// A narrow wrapper around MPI for the few collectives the project needs: distributed PPO averages
// gradients with allreduce_sum, `unipoint bench` under mpirun/srun shards episodes over ranks and
// gathers their results on rank 0. No MPI header leaks out of here, and the same calls work in a
// build without MPI (or a process not started by a launcher): one rank, collectives are no-ops.
//
// All calls are made from one thread (the main one); MPI is initialised with
// MPI_THREAD_FUNNELED, so worker threads must never call into this file.

#include <cstddef>
#include <string>
#include <vector>

namespace unipoint::mpi {

// True when this build links OpenMPI (found by CMake at configure time).
bool built_with_mpi();

// True when the environment says a launcher started this process (mpirun, mpiexec, srun):
// OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_RANK, or a Slurm job step (SLURM_STEP_ID + SLURM_PROCID).
bool launched_by_mpi();

// Initialises MPI (MPI_Init_thread, funneled) only when built with MPI and launched_by_mpi();
// otherwise does nothing, so a plain `unipoint ...` never pays MPI's start-up. Idempotent.
void init_if_launched(int* argc, char*** argv);

// Finalises MPI if init_if_launched() initialised it; idempotent, and safe when it did not.
void finalize();

// True between a successful init_if_launched() and finalize().
bool active();

// This process's rank in the world communicator and the number of ranks: 0 and 1 when MPI is
// not active.
int rank();
int size();

// Replaces data[0..n) on every rank by its element-wise sum over all ranks (MPI_Allreduce,
// in place). A no-op with one rank.
void allreduce_sum(float* data, std::size_t n);
void allreduce_sum(double* data, std::size_t n);

// Waits until every rank got here. A no-op with one rank.
void barrier();

// Collects one string (any length, any bytes) from every rank on rank 0: rank 0 gets them in
// rank order (its own first), the other ranks get an empty vector.
std::vector<std::string> gather_strings_to_root(const std::string& s);

// Ends every rank of the job with `exit_code` (MPI_Abort) so that a failure on one rank does not
// leave the others waiting in a collective forever; without MPI it is std::exit(exit_code).
[[noreturn]] void abort_all(int exit_code);

}  // namespace unipoint::mpi
