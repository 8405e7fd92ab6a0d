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

// For latency measurements and deployment-like runs: `threads` intra-op threads, and glibc malloc
// told to keep freed blocks instead of returning every tensor above 128 KiB to the kernel (each
// fresh mapping costs page faults that, at batch 1, rival the arithmetic).
void configure_torch_for_latency(int threads);

}  // namespace unipoint
