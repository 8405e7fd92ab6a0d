#include "benchmarks/harness_mpi.h"

#include <chrono>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "benchmarks/episodes_csv.h"
#include "core/atomic_file.h"
#include "core/mpi_comm.h"

namespace unipoint {

HarnessResult run_benchmark_over_ranks(const Protocol& protocol, const RunnerFactory& make_runner,
                                       const HarnessOptions& options) {
  const int ranks = mpi::size();
  if (ranks == 1) return run_benchmark(protocol, make_runner, options);
  if (options.shard_count != 1) {
    throw std::runtime_error("--shard " + std::to_string(options.shard_index) + "/" +
                             std::to_string(options.shard_count) + ": running under MPI with " +
                             std::to_string(ranks) +
                             " ranks already shards the plan; drop --shard or run without mpirun");
  }
  // as in one process: finished results are only continued on purpose
  const std::filesystem::path joint = options.out_dir / episodes_file_name(0, 1);
  if (!options.resume && std::filesystem::exists(joint)) {
    throw std::runtime_error(joint.string() + ": results already exist; pass --resume to continue "
                             "that run or choose another --out");
  }
  const auto start = std::chrono::steady_clock::now();
  const int me = mpi::rank();
  HarnessOptions o = options;
  o.shard_index = me;
  o.shard_count = ranks;
  if (me != 0) o.progress = ProgressMode::kSilent;  // one progress line, not N interleaved ones
  HarnessResult mine = run_benchmark(protocol, make_runner, o);

  // totals over ranks; a rank that was interrupted keeps everyone from writing joint outputs
  double counts[4] = {static_cast<double>(mine.planned), static_cast<double>(mine.already_done),
                      static_cast<double>(mine.ran), mine.interrupted ? 1.0 : 0.0};
  mpi::allreduce_sum(counts, 4);
  // each rank's shard file as it wrote it: it holds finished episodes only, resumed ones included
  const std::vector<std::string> texts = mpi::gather_strings_to_root(read_file(mine.episodes_file));

  HarnessResult total = mine;
  total.planned = static_cast<std::size_t>(counts[0]);
  total.already_done = static_cast<std::size_t>(counts[1]);
  total.ran = static_cast<std::size_t>(counts[2]);
  total.interrupted = counts[3] > 0.0;
  total.episodes_file = joint;
  if (me == 0 && !total.interrupted) {
    std::vector<EpisodeRecord> all;
    for (std::size_t r = 0; r < texts.size(); ++r) {
      std::istringstream in(texts[r]);
      std::vector<EpisodeRecord> part = parse_episodes_csv(
          in, "rank " + std::to_string(r) + ": " +
                  (options.out_dir / episodes_file_name(static_cast<int>(r), ranks)).string());
      all.insert(all.end(), std::make_move_iterator(part.begin()),
                 std::make_move_iterator(part.end()));
    }
    if (all.size() != total.planned) {
      throw std::runtime_error("MPI bench: gathered " + std::to_string(all.size()) +
                               " episodes from " + std::to_string(ranks) + " ranks, planned " +
                               std::to_string(total.planned));
    }
    total.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_run_outputs(protocol, options, std::move(all), total.wall_s, ranks);
  }
  // nobody leaves before rank 0 has written: a script after mpirun sees complete outputs
  mpi::barrier();
  total.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return total;
}

}  // namespace unipoint
