#include "policies/torch_runtime.h"

#include <ATen/Parallel.h>
#include <ATen/Version.h>
#include <torch/version.h>

#include <dlfcn.h>
#include <malloc.h>

#include <cstring>
#include <limits>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace unipoint {

TorchRuntimeInfo torch_runtime_info() {
  TorchRuntimeInfo info;
  info.version = TORCH_VERSION;
  info.intra_op_threads = at::get_num_threads();
  // show_config() is a multi-line build summary; keep its BLAS line only
  std::istringstream config(at::show_config());
  for (std::string line; std::getline(config, line);) {
    const auto pos = line.find("BLAS_INFO=");
    if (pos != std::string::npos) {
      info.blas = line.substr(pos + 10);
      const auto comma = info.blas.find(',');
      if (comma != std::string::npos) info.blas.resize(comma);
      break;
    }
  }
  if (info.blas.empty()) info.blas = "unknown";
  // Debian's libtorch is built against the generic libblas.so.3; which implementation that
  // resolves to (OpenBLAS or the ~40x slower reference BLAS) is only visible in the process map
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);) {
    const auto slash = line.find('/');
    if (slash == std::string::npos) continue;
    const std::string path = line.substr(slash);
    if (path.find("libblas") != std::string::npos || path.find("libopenblas") != std::string::npos) {
      info.blas += " -> " + std::filesystem::canonical(path).string();
      break;
    }
  }
  return info;
}

void set_torch_threads(int threads) { set_torch_threads(threads, threads); }

void set_torch_threads(int intra_op_threads, int blas_threads) {
  at::set_num_threads(intra_op_threads);
  set_blas_threads(blas_threads);
}

void set_blas_threads(int threads) {
  // Debian's libtorch calls BLAS through the generic libblas.so.3 and so never tells OpenBLAS how
  // many threads to use: it keeps its own pool of one thread per core, and at batch 1 on a busy
  // machine the hand-offs to that pool cost more wall time than the products (measured: 10.6 ms
  // wall for 0.38 ms CPU per blind forward). Set it here when OpenBLAS is what got loaded.
  // looked up once: the trainer calls this twice per iteration
  using SetThreads = void (*)(int);
  static const SetThreads set = [] {
    SetThreads f = nullptr;
    if (void* fn = dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) std::memcpy(&f, &fn, sizeof f);
    return f;
  }();
  if (set) set(threads);
}

void keep_freed_memory_for_reuse() {
  // no block is served by mmap (a threshold would still map the UniPoint update's largest
  // intermediates), and the heap's free top is never trimmed
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  // and every thread allocates from the main heap: a thread's own arena is a set of mapped
  // 64 MiB heaps that glibc shrinks and unmaps as blocks are freed, whatever the two settings
  // above say, so the update's worker threads (update_workers) faulted their tensors' pages in
  // afresh at every use (12% of a UniPoint run's samples in page faults; update 5.2 s -> 3.2 s
  // per 768 samples with one arena, the simulation's step unchanged). Threads that already
  // allocated keep their arena: call this before starting any.
  mallopt(M_ARENA_MAX, 1);
}

void configure_torch_for_latency(int threads) {
  set_torch_threads(threads);
  keep_freed_memory_for_reuse();
}

}  // namespace unipoint
