#pragma once
// PPO training of the built-in networks (`unipoint train`), torch-free header.
//
// A run lives in one folder:
//   config.yaml        the configuration it was started with (as given; "{}" for the defaults)
//   run.json           policy kind and command-line overrides, so --resume rebuilds the same run
//   log.csv            one row per PPO iteration (training_log.h lists the columns)
//   trainer_state.pt   weights, Adam state, normalization statistics, curriculum levels and
//                      episode counters: everything --resume needs to continue exactly
//   policy.ckpt        the latest weights as a network checkpoint (`unipoint bench --policy
//                      NAME=ckpt:DIR/policy.ckpt`); snapshots/policy_iter_N.ckpt every
//                      keep_snapshot_every iterations
//   training_card.md   steps, wall time, machine, seed, curriculum levels, learning curve
//   learning_curve.svg episode return and mean terrain level over environment steps
//
// Exact resume: every random draw of an iteration comes from streams keyed by (seed, iteration)
// or by (seed, env, episode), and the Bullet world is rebuilt at each episode's start, so an
// episode in progress is its index plus the actions it has taken: a checkpoint saves those
// (VecEnv::ResumeState) and a resume replays them, so no simulator state has to be saved and no
// episode is cut. "Stop at a checkpoint, resume" is byte-identical to not stopping. (Until
// session 11 every checkpoint restarted all environments instead, which cut every training
// episode at checkpoint_every x steps_per_env steps; such states still resume, with fresh episodes.)

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "policies/train_config.h"

namespace unipoint {

struct TrainOptions {
  std::filesystem::path out_dir;
  bool resume = false;
  // Warm start (a new run, not a resume): the network weights and observation normalizers come
  // from the last checkpoint of the run in this folder (same policy kind); the action log-std is
  // set to config.network.init_log_std, and the optimizer, learning rate, environments,
  // curriculum and counters start fresh. Empty: initialize from config.seed.
  std::filesystem::path init_from;
  bool progress = true;                             // progress bar / periodic lines
  const std::atomic<bool>* stop_requested = nullptr;  // set by SIGINT/SIGTERM: checkpoint, stop
};

struct TrainSummary {
  int iterations_done = 0;  // in total, including those of earlier (resumed) sessions
  std::int64_t env_steps = 0;
  double wall_time_s = 0;   // in total
  bool interrupted = false;
  std::filesystem::path checkpoint;  // policy.ckpt
};

// Thrown when a loss or a weight becomes NaN/inf; the last good checkpoint stays on disk.
class TrainingDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Trains until config.iterations iterations are done in total (continuing the run in out_dir
// with options.resume), checkpointing every config.checkpoint_every iterations and when
// *stop_requested becomes true. The environments are the humanoid's (policies/humanoid_rollout_env.h).
TrainSummary run_training(const TrainConfig& config, const TrainOptions& options);

class RolloutEnv;     // policies/rollout_env.h
struct VecEnvConfig;  // engine/vec_env.h
// Builds this rank's environments: `rank_config` holds the rank's environment count, simulation
// threads, the run seed, the global index of the rank's first environment (first_env: rank r of
// R holds the run's environments r*n .. r*n+n-1; an implementation keys its draws by
// first_env + i for a 2-rank run to equal a 1-rank run with twice the environments) and the
// observation fields the network reads.
using RolloutEnvFactory =
    std::function<std::unique_ptr<RolloutEnv>(const TrainConfig& config, const VecEnvConfig& rank_config)>;
// The same training on the environments `make_envs` builds (tests train a small control task).
TrainSummary run_training(const TrainConfig& config, const TrainOptions& options,
                          const RolloutEnvFactory& make_envs);

// For tests of the update's recovery: the next `count` minibatch gradient computations fail
// inside libtorch (a c10::Error, the type of its internal asserts), as one did in session 15.
void fail_next_update_gradients_for_testing(int count);

}  // namespace unipoint
