// train_update_stress: the PPO update of a real training run, repeated without the simulation,
// for soaks of the multithreaded update (libtorch autograd on `update_workers` threads, OpenBLAS)
// under MALLOC_CHECK_=3 or a sanitizer (scripts/tsan_update_check.sh builds it with
// ThreadSanitizer). Two UniPoint runs stopped inside the update with 2 workers (sessions 15 and
// 17); the cause was a data race of ours, found with it (docs/training.md, "Update workers").
//
// The environments are the humanoid's, built from the config as `unipoint train` builds them,
// but only the first --record-steps steps are simulated: from then on every step returns the
// recorded steps again in turn (rewards, dones, observations), so each iteration's rollout is
// the policy's forwards only and its update is the real one, on real observations (tokens,
// height maps, ...) of the real size. The weights, Adam, normalization and curriculum code run
// as in training; the curriculum does not move (the recorded levels stay). It is a stress tool,
// not a benchmark of training: its steps per second mean nothing.
//
// usage: perf/train_update_stress --policy unipoint --config policies/configs/perceptive_upright.yaml
//          --iterations 100 --out DIR [--init-from RUN] [--num-envs N] [--record-steps 24]
//          [--update-workers W]
// Run it under MALLOC_CHECK_=3 (glibc checks the heap at every free and aborts at the first bad
// block) with `ulimit -c unlimited`, and read a core with gdb (`thread apply all bt`).

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/config_yaml.h"
#include "policies/humanoid_rollout_env.h"
#include "policies/network_kind.h"
#include "policies/ppo_trainer.h"
#include "policies/rollout_env.h"
#include "policies/train_config.h"

namespace unipoint {
namespace {

// The wrapped environments for the first `record_steps` steps, then those steps again in turn.
class ReplayedRolloutEnv final : public RolloutEnv {
 public:
  ReplayedRolloutEnv(std::unique_ptr<RolloutEnv> inner, int record_steps)
      : inner_(std::move(inner)), record_steps_(record_steps) {}

  int num_envs() const override { return inner_->num_envs(); }
  double control_dt_s() const override { return inner_->control_dt_s(); }
  void reset_all() override { inner_->reset_all(); }
  const VecStepResult& step(const std::vector<float>& actions) override {
    ++steps_;
    if (recording()) {
      results_.push_back(inner_->step(actions));
      return results_.back();
    }
    return results_[replay_index()];
  }
  void write_observations(Observation* obs) override {
    if (recording() || steps_ == 0) {
      inner_->write_observations(obs);
      if (steps_ > 0) observations_.push_back(*obs);
      return;
    }
    *obs = observations_[replay_index()];
  }
  VecEnv::ResumeState resume_state() const override { return inner_->resume_state(); }
  int restore(const VecEnv::ResumeState& state) override { return inner_->restore(state); }
  bool forward_command(int i) const override { return inner_->forward_command(i); }
  const EpisodeStats& last_episode(int i) const override { return inner_->last_episode(i); }
  const TerrainCurriculum& curriculum() const override { return inner_->curriculum(); }
  ObservationMirror mirror(int num_tokens) const override { return inner_->mirror(num_tokens); }

 private:
  bool recording() const { return steps_ <= static_cast<std::int64_t>(record_steps_); }
  std::size_t replay_index() const { return static_cast<std::size_t>((steps_ - 1) % record_steps_); }

  std::unique_ptr<RolloutEnv> inner_;
  int record_steps_;
  std::int64_t steps_ = 0;  // step() calls so far
  std::vector<VecStepResult> results_;
  std::vector<Observation> observations_;  // the observation after each recorded step
};

int run(int argc, char** argv) {
  CLI::App app{"The PPO update of a training run, repeated without the simulation"};
  std::string policy = "unipoint";
  std::filesystem::path config_yaml, out_dir, init_from;
  int iterations = 100, num_envs = -1, record_steps = 24, update_workers = -1;
  app.add_option("--policy", policy, "unipoint, blind, height, cnn, concat");
  app.add_option("--config", config_yaml, "training config (YAML)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "run folder (must not hold a run)")->required();
  app.add_option("--init-from", init_from, "warm start from this run's weights (as `unipoint train`)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--iterations", iterations, "PPO iterations")->check(CLI::PositiveNumber);
  app.add_option("--num-envs", num_envs, "environments (default: the config's)")->check(CLI::PositiveNumber);
  app.add_option("--record-steps", record_steps, "steps simulated, then replayed")->check(CLI::PositiveNumber);
  app.add_option("--update-workers", update_workers, "update workers (default: the config's)")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  TrainConfig c = read_train_config(ConfigNode::parse(read_file(config_yaml), config_yaml.string()));
  c.policy = policy_kind_from_name(policy);
  c.iterations = iterations;
  c.checkpoint_every = iterations;  // one checkpoint, at the end: the update is what is stressed
  if (num_envs > 0) c.num_envs = num_envs;
  if (update_workers > 0) c.update_workers = update_workers;
  if (c.update_workers > 1 && c.learn_threads != 1)
    throw std::runtime_error("--update-workers " + std::to_string(c.update_workers) + ": " + config_yaml.string() +
                             " sets learn_threads " + std::to_string(c.learn_threads) + ", and workers need 1");
  finalize_train_config(&c);
  if (std::filesystem::exists(out_dir / "trainer_state.pt"))
    throw std::runtime_error(out_dir.string() + " holds a run already");

  TrainOptions options;
  options.out_dir = out_dir;
  options.init_from = init_from;
  const RolloutEnvFactory make_envs = [record_steps](const TrainConfig& config, const VecEnvConfig& rank_config) {
    return std::make_unique<ReplayedRolloutEnv>(std::make_unique<HumanoidRolloutEnv>(rank_config, config.seed),
                                                record_steps);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const TrainSummary s = run_training(c, options, make_envs);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "train_update_stress: " << s.iterations_done << " iterations of " << c.num_envs << " envs x "
            << c.ppo.steps_per_env << " steps, " << c.update_workers << " update workers, " << wall_s
            << " s, no failure\n";
  return 0;
}

}  // namespace
}  // namespace unipoint

int main(int argc, char** argv) {
  try {
    return unipoint::run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "train_update_stress: " << e.what() << "\n";
    return 1;
  }
}
