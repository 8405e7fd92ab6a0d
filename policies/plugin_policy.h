#pragma once
// Policies that live outside this build: C-ABI shared libraries (dlopen) and external processes
// speaking the stdin/stdout wire protocol of docs/observation.md. Torch-free.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "policies/policy.h"

namespace unipoint {

// Loads a shared library exporting unipoint_policy_plugin() (policies/include/unipoint/
// policy_plugin.h). `config` goes to its create(). Throws std::runtime_error naming the file if it
// cannot be loaded or its ABI or observation spec version differs from this build's.
std::unique_ptr<Policy> open_plugin_policy(const std::filesystem::path& library,
                                           const std::string& config = "", int max_batch = 4096);

struct ProcessPolicyOptions {
  double start_timeout_s = 20.0;  // for the hello message (interpreter start-up included)
  double act_timeout_s = 10.0;    // per request; a plug-in that takes longer is a hang
};

// Starts `argv` (argv[0] looked up on PATH) with its stdin/stdout connected to us. A plug-in that
// crashes, hangs, sends NaN or a wrong shape yields a PolicyResult fault, never an exception from
// act(); after a crash or hang the process is restarted by the next reset().
std::unique_ptr<Policy> open_process_policy(std::vector<std::string> argv,
                                            ProcessPolicyOptions options = {});

}  // namespace unipoint
