// `unipoint train --policy KIND [--config FILE] --out DIR`: PPO with the paper's recipe
// (policies/ppo_trainer.h). `--resume DIR` continues a run exactly from its last checkpoint; a
// first SIGINT/SIGTERM finishes the iteration, checkpoints and stops. `--init-from DIR --out NEW`
// starts a new run from DIR's trained weights (a warm start; TrainOptions::init_from), with the
// configuration of DIR unless --config says otherwise, and --action-std to restart exploration.

#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "benchmarks/cli/command_registry.h"
#include "benchmarks/cli/stop_signal.h"
#include "core/atomic_file.h"
#include "core/mpi_comm.h"
#include "policies/ppo_trainer.h"

namespace unipoint::cli {
namespace {

struct TrainArgs {
  std::string policy;
  std::string config;
  std::string out;
  std::string resume;
  std::string init_from;
  double action_std = -1;
  int iterations = -1;
  int checkpoint_every = -1;
  int num_envs = -1;
  int threads = -1;
  std::int64_t seed = -1;
};

NetworkKind policy_kind(const std::string& name) {
  try {
    return policy_kind_from_name(name);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("--policy '" + name + "': " + e.what());
  }
}

TrainConfig build_config(const std::filesystem::path& config_yaml, const nlohmann::json& run) {
  const std::string text = read_file(config_yaml);
  TrainConfig c = read_train_config(ConfigNode::parse(text, config_yaml.string()));
  c.policy = policy_kind(run.at("policy").get<std::string>());
  const nlohmann::json& o = run.at("overrides");
  if (o.contains("num_envs")) c.num_envs = o["num_envs"].get<int>();
  if (o.contains("seed")) c.seed = o["seed"].get<std::uint64_t>();
  if (o.contains("iterations")) c.iterations = o["iterations"].get<int>();
  if (o.contains("threads")) c.threads = o["threads"].get<int>();
  if (o.contains("checkpoint_every")) c.checkpoint_every = o["checkpoint_every"].get<int>();
  if (o.contains("init_log_std")) c.network.init_log_std = o["init_log_std"].get<float>();
  finalize_train_config(&c);
  return c;
}

void run_train(const TrainArgs& a) {
  const bool resume = !a.resume.empty();
  const std::filesystem::path dir = resume ? a.resume : a.out;
  if (dir.empty()) throw std::runtime_error("train: give --out DIR (or --resume DIR)");
  const std::filesystem::path config_copy = dir / "config.yaml", run_json = dir / "run.json";
  nlohmann::json run;
  if (resume) {
    if (!a.out.empty() && std::filesystem::path(a.out) != dir)
      throw std::runtime_error("train: --resume " + a.resume + " continues in that folder; drop --out");
    if (!std::filesystem::exists(run_json))
      throw std::runtime_error("--resume " + a.resume + ": no run.json; not a training run folder");
    try {
      run = nlohmann::json::parse(read_file(run_json));
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(run_json.string() + ": malformed (" + e.what() + ")");
    }
    if (!a.policy.empty() && policy_kind(a.policy) != policy_kind(run.at("policy").get<std::string>()))
      throw std::runtime_error("--policy " + a.policy + ": the run in " + dir.string() + " trains '" +
                               run.at("policy").get<std::string>() + "'");
    if (!a.config.empty() || a.num_envs > 0 || a.seed >= 0 || !a.init_from.empty() || a.action_std > 0)
      throw std::runtime_error("train --resume: the run keeps its configuration, environment count, "
                               "seed and initialization; only --iterations, --threads and "
                               "--checkpoint-every may change");
  } else {
    if (a.policy.empty()) throw std::runtime_error("train: give --policy (unipoint, blind, height, cnn, concat, ...)");
    policy_kind(a.policy);  // fails early on an unknown name
    if (std::filesystem::exists(dir / "trainer_state.pt"))
      throw std::runtime_error("train: " + dir.string() +
                               " already holds a run; continue it with --resume or choose another --out");
    // a warm start trains with its source run's configuration unless --config names another
    std::string config_source = a.config;
    if (!a.init_from.empty()) {
      if (!std::filesystem::exists(std::filesystem::path(a.init_from) / "trainer_state.pt"))
        throw std::runtime_error("--init-from " + a.init_from + ": no trainer_state.pt (not a run folder)");
      if (config_source.empty()) config_source = (std::filesystem::path(a.init_from) / "config.yaml").string();
    } else if (a.action_std > 0) {
      throw std::runtime_error("train: --action-std restarts a warm start's exploration; use it with "
                               "--init-from (a fresh run's is network.init_log_std)");
    }
    std::filesystem::create_directories(dir);
    write_file_atomic(config_copy, config_source.empty() ? std::string("{}\n") : read_file(config_source));
    run = {{"policy", a.policy}, {"overrides", nlohmann::json::object()},
           {"config_source", config_source.empty() ? "(defaults)" : config_source}};
    if (a.num_envs > 0) run["overrides"]["num_envs"] = a.num_envs;
    if (a.seed >= 0) run["overrides"]["seed"] = a.seed;
    if (a.action_std > 0) run["overrides"]["init_log_std"] = std::log(a.action_std);
    if (!a.init_from.empty()) run["init_from"] = a.init_from;
  }
  // --iterations, --threads and --checkpoint-every may change from session to session (neither
  // threads nor checkpoints change results: checkpoints end no episode, ppo_trainer.h)
  if (a.iterations > 0) run["overrides"]["iterations"] = a.iterations;
  if (a.threads > 0) run["overrides"]["threads"] = a.threads;
  if (a.checkpoint_every > 0) run["overrides"]["checkpoint_every"] = a.checkpoint_every;
  const TrainConfig config = build_config(config_copy, run);
  if (mpi::rank() == 0) write_file_atomic(run_json, run.dump(2) + "\n");

  TrainOptions o;
  o.out_dir = dir;
  o.resume = resume;
  if (!resume && !a.init_from.empty()) o.init_from = a.init_from;
  o.stop_requested = &stop_flag();
  install_stop_signal();
  if (mpi::rank() == 0)
    std::cerr << "train: " << network_kind_info(config.policy).name << ", " << config.num_envs
              << " environments x " << mpi::size() << " rank(s), " << config.threads
              << " simulation thread(s), iterations up to " << config.iterations << " -> "
              << dir.string() << (resume ? " (resuming)" : "")
              << (o.init_from.empty() ? "" : " (weights from " + o.init_from.string() + ", action std " +
                                                 std::to_string(std::exp(config.network.init_log_std)) + ")")
              << "\n";
  TrainSummary s;
  try {
    s = run_training(config, o);
  } catch (const TrainingDiverged& e) {
    throw std::runtime_error(std::string("training diverged: ") + e.what() +
                             "; the last good checkpoint is kept in " + dir.string());
  }
  if (mpi::rank() == 0) {
    std::cerr << "train: " << s.iterations_done << " iterations, " << s.env_steps << " env steps, "
              << s.wall_time_s << " s in total -> " << s.checkpoint.string() << "\n";
    if (s.interrupted) std::cerr << "train: interrupted; continue with --resume " << dir.string() << "\n";
  }
}

CommandRegistrar train_registrar(20, "train", [](CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* sub = app.add_subcommand("train", "Train a policy with PPO (the paper's unified recipe)");
  sub->add_option("--policy", args->policy, "unipoint, blind, height, cnn, concat (or any network name)");
  sub->add_option("--config", args->config, "Training YAML (policies/train_config.h; default: the paper's recipe)");
  sub->add_option("--out", args->out, "Run folder");
  sub->add_option("--resume", args->resume, "Continue the run in this folder from its last checkpoint");
  sub->add_option("--init-from", args->init_from,
                  "Warm start: a new run from this run folder's trained weights and normalizers "
                  "(same kind, or a blind run into a perceptive kind)")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--action-std", args->action_std,
                  "With --init-from: the action noise std to restart exploration at (default: the config's)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--iterations", args->iterations, "Total PPO iterations of the run")->check(CLI::PositiveNumber);
  sub->add_option("--checkpoint-every", args->checkpoint_every,
                  "Iterations between checkpoints (the config's checkpoint_every; may change on --resume)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--num-envs", args->num_envs, "Environments per rank")->check(CLI::PositiveNumber);
  sub->add_option("--threads", args->threads, "Simulation threads per rank")->check(CLI::PositiveNumber);
  sub->add_option("--seed", args->seed, "Run seed")->check(CLI::NonNegativeNumber);
  sub->callback([args] { run_train(*args); });
});

}  // namespace
}  // namespace unipoint::cli
