#pragma once
// Configuration of a PPO training run (`unipoint train`). Every default is the paper's value
// (../shared/reference/paper_ppo.csv, copied to benchmarks/reference/paper_ppo.csv) except the
// environment count, which is the paper's 4096 scaled to a CPU machine and documented below.
// Torch-free: the CLI reads it, only policies/ppo_trainer.cc acts on it.

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/config_yaml.h"
#include "engine/env_config.h"
#include "policies/network_kind.h"
#include "terrains/curriculum.h"

namespace unipoint {

enum class LearningRateSchedule {
  kFixed,     // Adam at learning_rate throughout (the paper's table)
  kAdaptive,  // rsl_rl's rule: divide by 1.5 when KL > 2 x desired_kl, multiply when < desired/2
};

struct PpoConfig {
  double learning_rate = 3e-4;
  LearningRateSchedule schedule = LearningRateSchedule::kFixed;
  double desired_kl = 0.01;  // adaptive schedule only
  double min_learning_rate = 1e-5;
  double max_learning_rate = 1e-2;
  double gamma = 0.99;
  double gae_lambda = 0.95;
  double clip_range = 0.2;
  double grad_norm_cap = 1.0;
  double entropy_coef = 0.005;
  double value_loss_coef = 1.0;
  bool clip_value_loss = true;  // PPO2's clipped value target, as rsl_rl
  int steps_per_env = 24;
  int minibatches = 4;
  int epochs = 5;
  bool normalize_advantages = true;  // per minibatch
  // running mean / std of the actor's proprio input and the critic's privileged vector, updated
  // from every rollout and stored in the network (identity for an untrained one)
  bool normalize_observations = true;
  double normalized_clip = 5.0;  // normalized inputs are clamped to +-this
  // Not in the paper (0 there: no such term). When > 0 the actor loss adds this times the mean
  // squared difference between the policy's mean action and the mirror image of its mean action
  // on the mirrored observation (Yu, Turk and Liu 2018's mirror loss; the maps are
  // engine/observation_mirror.h), pulling the gait toward left-right symmetry. It costs a second
  // actor forward and backward per minibatch.
  double symmetry_loss_weight = 0.0;
  // Not in the paper either. The mirror loss is taken on this fraction of each minibatch
  // (ceil(fraction * m) of its m samples at evenly spread positions, a random subset; of each
  // rank's share under MPI): an unbiased estimate of the whole minibatch's loss for a fraction of
  // the second forward and backward, which doubles UniPoint's update at 1. 1 = every sample, the
  // update as it was before the key existed, bit for bit.
  double symmetry_sample_fraction = 1.0;
};

struct TrainConfig {
  NetworkKind policy = NetworkKind::kBlind;
  NetworkConfig network;
  std::uint64_t seed = 1;
  // The paper trains 4096 environments on a GPU; a 2-core machine affords far fewer per update.
  int num_envs = 64;
  int threads = 2;          // simulation threads
  // OpenBLAS threads of the policy forward and the PPO update (torch's own ops stay on one
  // thread). 1 keeps the weights independent of every thread count. 2 made the blind update 1.5x
  // faster on this idle 2-core VM (the simulation threads sleep while it runs), but the weights
  // then differ in their low bits from a 1-thread run (measured after 3 iterations); a run with
  // the same learn_threads repeats itself. Torch intra-op threads were slower here (1.03 s
  // against 1.07 s at 1 and 0.72 s with 2 BLAS threads).
  int learn_threads = 1;
  // Threads the PPO update splits each minibatch over, data-parallel as MPI ranks split it (each
  // worker takes a contiguous part of the minibatch's samples, computes its part's mean loss and
  // its gradients with OpenBLAS on one thread; the gradients are combined weighted by each
  // part's share, in worker order): the gradient of the whole minibatch's mean loss up to the
  // order of floating-point sums. 2 made the UniPoint update ~1.6x faster on this 2-core VM,
  // where 2 BLAS threads gained nothing (results/perf/train.md). Needs learn_threads 1. A run
  // repeats itself with the same update_workers; other values differ in the low bits.
  int update_workers = 1;
  // At most this many samples in one forward and backward of the update (0: a worker's whole
  // part of the minibatch): a part is cut into contiguous pieces whose gradients the worker sums
  // weighted by their shares, so the result is the part's gradient up to the order of sums, as
  // with update_workers. Smaller pieces keep the point encoder's activations (400 tokens x 32
  // per sample) in cache; a run repeats itself with the same setting.
  int update_chunk_samples = 0;
  // The actor's mean head starts with its weights times this and a zero bias, so that the first
  // actions are the default standing pose plus exploration noise. With torch's plain init the
  // untrained mean is a random posture (|a| ~0.4 per joint) and every first episode is a fall.
  float mean_head_init_scale = 0.01f;
  int iterations = 1500;    // a run stops after this many PPO iterations in total
  int checkpoint_every = 50;  // iterations; also at SIGINT/SIGTERM and at the end
  int keep_snapshot_every = 500;  // iterations whose checkpoint is kept as a numbered file
  PpoConfig ppo;
  EnvConfig env;
  CurriculumConfig curriculum;
};

// Reads {policy, seed, num_envs, threads, learn_threads, update_workers, update_chunk_samples,
// iterations, checkpoint_every, keep_snapshot_every,
// network: {log_std_mode, init_log_std, mean_head_init_scale, gait_clock}, ppo: {...}, env: {...read_env_config},
// curriculum: {max_initial_level, level0_values}}. Unknown keys are errors naming the file and key.
TrainConfig read_train_config(const ConfigNode& node);
// The defaults of the unified recipe for `policy` (environment sensors follow the policy's inputs).
TrainConfig default_train_config(NetworkKind policy);
// Sets what follows from the policy kind: sensors are simulated only for policies that read
// tokens or depth images. Called after every read.
void finalize_train_config(TrainConfig* config);

std::string_view learning_rate_schedule_name(LearningRateSchedule s);

}  // namespace unipoint
