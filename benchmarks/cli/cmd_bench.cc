// `unipoint bench` runs an evaluation protocol; `unipoint merge` joins the shards of a job array.

#include <csignal>
#include <filesystem>
#include <iostream>

#include "benchmarks/cli/command_registry.h"
#include "benchmarks/cli/stop_signal.h"
#include "benchmarks/env_runner.h"
#include "benchmarks/episode_video.h"
#include "benchmarks/harness.h"
#include "benchmarks/harness_mpi.h"
#include "benchmarks/protocol.h"
#include "core/mpi_comm.h"

namespace unipoint::cli {
namespace {

struct BenchArgs {
  std::string protocol = "quick";
  std::vector<std::string> policies;
  std::int64_t seed = -1;
  int threads = 1;
  std::string out;
  bool resume = false;
  std::string shard = "0/1";
  std::string video = "none";
  int video_max = 5;
  std::string env_config;
};

void run_bench(const BenchArgs& a) {
  Protocol protocol = load_protocol(a.protocol);
  if (a.seed >= 0) protocol.run_seed = static_cast<std::uint64_t>(a.seed);
  // --policy NAME=SPEC (repeatable) replaces the protocol's methods with those given; a bare NAME
  // is a built-in network of that name
  if (!a.policies.empty()) {
    std::vector<MethodSpec> methods;
    for (const std::string& p : a.policies) {
      const auto eq = p.find('=');
      MethodSpec m{eq == std::string::npos ? p : p.substr(0, eq),
                   eq == std::string::npos ? p : p.substr(eq + 1)};
      if (m.name.empty() || m.spec.empty()) {
        throw std::runtime_error("--policy '" + p + "': expected NAME=SPEC or a built-in name");
      }
      methods.push_back(m);
    }
    protocol.methods = methods;
  }
  if (protocol.methods.empty()) throw std::runtime_error(protocol.source.string() + ": no methods");
  const auto [shard_index, shard_count] = parse_shard(a.shard);
  EnvConfig env;
  if (!a.env_config.empty()) env = read_env_config(ConfigNode::load_file(a.env_config));

  HarnessOptions o;
  o.env_config = a.env_config;
  o.out_dir = a.out.empty() ? std::filesystem::path("results") / protocol.name
                            : std::filesystem::path(a.out);
  o.threads = a.threads;
  o.resume = a.resume;
  o.shard_index = shard_index;
  o.shard_count = shard_count;
  o.stop = &stop_flag();

  // under mpirun/srun the ranks are the shards (benchmarks/harness_mpi.h); rank 0 speaks
  const bool speaks = mpi::rank() == 0;
  if (speaks) {
    std::cerr << "bench: protocol '" << protocol.name << "', " << protocol.methods.size()
              << " method(s) x " << protocol.episodes_per_method() << " episodes, ";
    if (mpi::size() > 1) {
      std::cerr << mpi::size() << " MPI ranks";
    } else {
      std::cerr << "shard " << shard_index << "/" << shard_count;
    }
    std::cerr << ", " << o.threads << " thread(s) each -> " << o.out_dir.string() << "\n";
  }
  const auto shared = make_env_runner_shared(protocol, env);  // fails before any episode runs
  if (a.video != "none") check_video_support();
  install_stop_signal();
  const HarnessResult r = run_benchmark_over_ranks(
      protocol, [&](int w) { return std::make_unique<EnvEpisodeRunner>(shared, w); }, o);
  if (speaks) std::cerr << "bench: " << r.ran << " episodes run, " << r.already_done
            << " resumed, " << r.planned << " planned; " << r.wall_s << " s ("
            << (r.wall_s > 0 ? 3600.0 * static_cast<double>(r.ran) / r.wall_s : 0.0)
            << " episodes/h)\n";
  if (r.interrupted) {
    if (speaks) std::cerr << "bench: interrupted; continue with the same command and --resume\n";
    throw std::runtime_error("interrupted");
  }
  if (!speaks) return;  // rank 0 wrote the joint outputs
  // videos only after the run, by replaying the chosen episodes: --video none costs nothing
  if (a.video != "none") {
    write_benchmark_videos(protocol, shared, r.episodes_file, o.out_dir, a.video, a.video_max,
                           EpisodeVideoOptions{});
  }
  std::cout << o.out_dir.string() << "\n";
}

CommandRegistrar bench_registrar(10, "bench", [](CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* sub = app.add_subcommand("bench", "Run an evaluation protocol and write its tables");
  sub->add_option("--protocol", args->protocol,
                  "Protocol name (benchmarks/protocols/NAME.yaml) or YAML file")
      ->capture_default_str();
  sub->add_option("--policy", args->policies,
                  "Method as NAME=SPEC (built-in name, ckpt:FILE, *.pt, *.so, process:CMD); "
                  "repeatable; replaces the protocol's methods. '{seed}' in SPEC is the training "
                  "seed index");
  sub->add_option("--seed", args->seed, "Run seed (default: the protocol's)");
  sub->add_option("--threads", args->threads, "Worker threads")->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--out", args->out, "Output folder (default results/<protocol>)");
  sub->add_flag("--resume", args->resume, "Continue an interrupted run in --out");
  sub->add_option("--shard", args->shard, "Run shard i of N (0-based), e.g. 0/4")
      ->capture_default_str();
  sub->add_option("--video", args->video, "failures|all|none")
      ->check(CLI::IsMember({"failures", "all", "none"}))->capture_default_str();
  sub->add_option("--video-max", args->video_max,
                  "Most videos written (plan order), into OUT/videos/")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  sub->add_option("--env-config", args->env_config, "Environment YAML (default: the paper's)");
  sub->callback([args] { run_bench(*args); });
});

CommandRegistrar merge_registrar(11, "merge", [](CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("merge", "Merge the shard folders of a sharded bench run");
  sub->add_option("dirs", *dirs, "Run folders holding episodes.shard-*.csv")->required();
  sub->add_option("--out", *out, "Output folder")->required();
  sub->callback([dirs, out] {
    std::vector<std::filesystem::path> paths(dirs->begin(), dirs->end());
    const std::size_t n = merge_runs(paths, *out);
    std::cerr << "merge: " << n << " episodes -> " << *out << "\n";
  });
});

}  // namespace
}  // namespace unipoint::cli
