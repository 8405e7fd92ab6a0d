#pragma once
// What libtorch this build runs on, without including torch headers (they cost ~20 s per file,
// so only policies/*.cc include them).

#include <string>

namespace unipoint {

struct TorchRuntimeInfo {
  std::string version;       // libtorch version, e.g. "1.13.1"
  int intra_op_threads = 0;  // torch::get_num_threads()
  std::string blas;          // BLAS libtorch was configured with, and the library it loaded
};

TorchRuntimeInfo torch_runtime_info();

// Sets libtorch's intra-op thread count (1 for the batch-1 latency figures), and OpenBLAS's.
void set_torch_threads(int threads);
// Separately: torch's own intra-op threads (element-wise ops, reductions) and the threads OpenBLAS
// splits each matrix product over. The PPO update of the paper's MLPs is almost all GEMMs, and
// measured on this 2-core VM (blind, 1,536 samples x 5 epochs) it took 0.72 s with (1, 2),
// 1.07 s with (1, 1) and 1.03 s with (2, 1).
void set_torch_threads(int intra_op_threads, int blas_threads);
// OpenBLAS's thread count alone (nothing when another BLAS was loaded). Cheap: it changes how many
// of OpenBLAS's already started workers the next product uses. The trainer drops to 1 for the
// rollout: after a product on 2 threads OpenBLAS's idle worker spins in sched_yield (for ~2^28
// cycles unless OPENBLAS_THREAD_TIMEOUT is set before the library loads) and takes a core from
// the simulation threads (docs/training.md, "Learning threads").
void set_blas_threads(int threads);

// Tells glibc malloc to keep freed blocks for reuse instead of returning large ones to the
// kernel: by default every tensor above 128 KiB (the threshold grows to at most 32 MiB) is a
// fresh mapping, and each one costs page faults and zero-filling of its pages. Libtorch on the
// CPU has no caching allocator, so a batch-1 forward and a PPO update allocate their
// intermediates afresh at every call. Measured (a UniPoint update of 768 samples x 5 epochs,
// quiet 2-core VM): 21.5 s with the default, 7.4 s with this; the blind update is unchanged.
// The process keeps its peak heap: freed memory stays mapped. Threads started afterwards share
// the main heap (one malloc arena), for the same reason: call it before starting threads.
void keep_freed_memory_for_reuse();

// For latency measurements and deployment-like runs: `threads` intra-op threads, and
// keep_freed_memory_for_reuse (at batch 1 the page faults of fresh mappings rival the arithmetic).
void configure_torch_for_latency(int threads);

}  // namespace unipoint
