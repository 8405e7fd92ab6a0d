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

}  // namespace unipoint
