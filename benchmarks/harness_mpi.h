#pragma once
// `mpirun -np N unipoint bench ...` (or `srun`): the ranks are the shards. Rank r runs shard r/N
// of the plan with its own threads and its own resumable episodes.shard-r-of-N.csv; rank 0
// gathers every rank's episodes over MPI (no shared file system needed) and writes episodes.csv,
// the tables, report.md and manifest.json: the same bytes as one process would write.

#include "benchmarks/harness.h"

namespace unipoint {

// With one rank (no MPI, or not launched by mpirun/srun) this is run_benchmark(). With N ranks,
// options.shard_count must be 1 (ranks and --shard are two ways to shard; combining them is
// refused). Every rank returns the totals over all ranks; only rank 0 writes the joint outputs,
// and only when no rank was interrupted.
HarnessResult run_benchmark_over_ranks(const Protocol& protocol, const RunnerFactory& make_runner,
                                       const HarnessOptions& options);

}  // namespace unipoint
