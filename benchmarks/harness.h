#pragma once
// The evaluation harness: runs a protocol's episodes over worker threads, checkpoints
// episodes.csv atomically as it goes, resumes without redoing finished episodes, and runs one
// shard of the plan for job arrays. Output bytes depend only on the protocol and the runner,
// never on thread count, sharding or interruptions: records are keyed and written sorted.

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "benchmarks/episode.h"
#include "benchmarks/protocol.h"
#include "core/progress.h"

namespace unipoint {

// Runs single episodes. One instance per worker thread; run() must depend only on its spec.
// A policy that misbehaves is the runner's to report (outcome kPolicyFault); an exception
// escaping run() is recorded as a kSimFault with its message, and the run goes on.
class EpisodeRunner {
 public:
  virtual ~EpisodeRunner() = default;
  virtual EpisodeRecord run(const EpisodeSpec& spec) = 0;
};

using RunnerFactory = std::function<std::unique_ptr<EpisodeRunner>(int worker_index)>;

struct HarnessOptions {
  std::filesystem::path out_dir;
  int threads = 1;
  bool resume = false;
  int shard_index = 0;  // run every shard_count-th episode starting at shard_index
  int shard_count = 1;
  std::size_t checkpoint_every = 25;  // completed episodes between rewrites of the episodes file
  ProgressMode progress = ProgressMode::kAuto;
  const std::atomic<bool>* stop = nullptr;  // when set, workers finish their episode and stop
  // the environment YAML the runners were built from (bench --env-config), empty for the
  // default environment: named in manifest.json, and a resume must use a file of the same content
  std::filesystem::path env_config;
};

// A fingerprint of an environment YAML's bytes ("" for none): a run resumes only with the same.
std::string env_config_fingerprint(const std::filesystem::path& env_config);

struct HarnessResult {
  std::size_t planned = 0;       // episodes in this shard's plan
  std::size_t already_done = 0;  // found in the episodes file on --resume
  std::size_t ran = 0;           // run now
  bool interrupted = false;
  double wall_s = 0.0;
  std::filesystem::path episodes_file;
};

// The episodes file of a shard: episodes.csv, or episodes.shard-<i>-of-<N>.csv.
std::filesystem::path episodes_file_name(int shard_index, int shard_count);

// Runs (or resumes) the protocol. When the whole plan is complete and unsharded, also writes the
// tables, report.md and manifest.json. Throws before running anything if the output folder holds
// results of another protocol, or results without --resume.
HarnessResult run_benchmark(const Protocol& protocol, const RunnerFactory& make_runner,
                            const HarnessOptions& options);

// Writes episodes.csv, the tables, report.md and manifest.json of a complete run from all of its
// records: the end of an unsharded run_benchmark, and of an MPI run on rank 0 with every rank's
// records. Tables are derived from the records as episodes.csv holds them, so they are the same
// bytes however the records arrived. `ranks` (MPI processes) is recorded in the manifest.
void write_run_outputs(const Protocol& protocol, const HarnessOptions& options,
                       std::vector<EpisodeRecord> records, double wall_s, int ranks = 1);

// Merges the shard files found in `run_dirs` into `out_dir` (episodes.csv, tables, report);
// duplicate episodes with different results are an error naming the key.
std::size_t merge_runs(const std::vector<std::filesystem::path>& run_dirs,
                       const std::filesystem::path& out_dir);

// A stable fingerprint of the protocol (its canonical plan), stored in the manifest so a resume
// against a changed protocol is refused.
std::string protocol_fingerprint(const Protocol& protocol);

}  // namespace unipoint
