// PPO in libtorch (policies/ppo_trainer.h): rollouts on a RolloutEnv (the humanoid's VecEnv, or a
// test's control task), GAE, the losses of policies/ppo_loss.h, Adam, gradients averaged over MPI
// ranks, checkpoints that resume exactly.
//
// Simulation (VecEnv, `threads`) and learning (one torch thread, `learn_threads` OpenBLAS threads,
// default 1) alternate: rollout, then update. The rollout's forwards run on one OpenBLAS thread,
// so that no BLAS worker spins beside the simulation threads (torch_runtime.h,
// set_blas_threads). `update_workers` > 1 splits each minibatch over threads as ranks split it
// (minibatch_gradients below). With one BLAS thread and one update worker the weights are the
// same for any simulation thread count (tests/policies/ppo_trainer_test.cc compares them).
//
// R MPI ranks with n environments each are one run over R*n environments, split by rank: they
// are the environments, the draws and the update of a 1-rank run with R*n environments, up to
// the order of floating-point sums (tests/policies/mpi_train_equal.sh checks this to a tolerance).
//  - Rank r steps the global environments r*n .. r*n+n-1 (VecEnvConfig::first_env): the same run
//    seed on every rank, so environment i's seeds, terrain type (i mod 8), initial level and
//    curriculum draws are the 1-rank run's environment i's.
//  - Action noise: every rank draws the whole [R*n, 23] normal block of a step from the same
//    stream and keeps its rows, so each environment gets the noise it gets in the 1-rank run.
//  - Update: every rank draws the same permutation of all R*n*T samples (sample t*R*n + i, as in
//    the 1-rank run's [T, N] layout); minibatch j is the 1-rank run's minibatch j, and each rank
//    evaluates the loss on its own share of it (m_r of m samples, which varies by minibatch). The
//    loss is a per-sample mean, so the 1-rank loss is sum_r (m_r/m) * loss_r: gradients are
//    weighted by m_r/m and summed by allreduce (not averaged with weight 1/R, which equals it only
//    when every rank holds exactly half), then clipped by norm as one gradient. The KL that drives
//    the adaptive learning rate and the logged losses are combined with the same weights.
//  - Advantage normalization and the observation normalizers use statistics over all ranks.
// With one rank every one of these reduces to the plain path, bit for bit (same streams, same
// slices, weight 1).

#include <torch/torch.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>

#include "core/atomic_file.h"
#include "core/machine_info.h"
#include "core/mpi_comm.h"
#include "core/progress.h"
#include "core/random_stream.h"
#include "core/thread_pool.h"
#include "core/utc_time.h"
#include "core/version.h"
#include "engine/observation_mirror.h"
#include "engine/vec_env.h"
#include "policies/gae.h"
#include "policies/humanoid_rollout_env.h"
#include "policies/learning_curve.h"
#include "policies/network_policy.h"
#include "policies/networks.h"
#include "policies/ppo_loss.h"
#include "policies/ppo_loss_torch.h"
#include "policies/ppo_trainer.h"
#include "policies/rollout_env.h"
#include "policies/running_stats.h"
#include "policies/torch_runtime.h"
#include "policies/training_log.h"
#include "policies/training_sessions.h"

namespace unipoint {
namespace {

// fail_next_update_gradients_for_testing's count
std::atomic<int> injected_update_failures{0};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

constexpr const char* kStateFile = "trainer_state.pt";
constexpr const char* kPolicyFile = "policy.ckpt";
constexpr const char* kLogFile = "log.csv";
// The fields stored per rollout step: the actor's and the critic's inputs.
ObsFieldMask stored_fields(const NetworkConfig& network) {
  return actor_fields(network) | field_bit(ObsField::kProprioHistory) |
         field_bit(ObsField::kCommand) | field_bit(ObsField::kPrivileged);
}

torch::Tensor& field_of(nets::TorchObs& t, ObsField f) {
  switch (f) {
    case ObsField::kProprioHistory: return t.proprio_history;
    case ObsField::kCommand: return t.command;
    case ObsField::kTokens: return t.tokens;
    case ObsField::kTokenMask: return t.token_mask;
    case ObsField::kHeightMap: return t.height_map;
    case ObsField::kDepth: return t.depth;
    case ObsField::kPrivileged: return t.privileged;
    case ObsField::kGaitClock: return t.gait_clock;
  }
  throw std::logic_error("field_of: unknown field");
}

// Everything a rollout stores, [T, N, ...] per tensor.
struct Rollout {
  std::vector<std::pair<ObsField, torch::Tensor>> obs;
  torch::Tensor actions, log_prob, values, mean, log_std;
  std::vector<float> rewards, values_flat;
  std::vector<std::uint8_t> done;
  std::array<double, kNumRewardTerms> reward_terms{};  // sum over steps and envs
};

// The task's mirror maps (ObservationMirror) as index and sign tensors, applied to [B, ...] batches.
struct TorchMirror {
  std::array<torch::Tensor, kNumObsFields> source, sign;  // per field row; undefined when not stored
  torch::Tensor action_source, action_sign;

  TorchMirror(const ObservationMirror& m, ObsFieldMask fields) {
    for (int f = 0; f < kNumObsFields; ++f) {
      if (!(fields & (1u << f))) continue;
      const SignedPermutation& p = m.field(static_cast<ObsField>(f));
      source[static_cast<std::size_t>(f)] = torch::tensor(p.source, torch::kLong);
      sign[static_cast<std::size_t>(f)] = torch::tensor(p.sign, torch::kFloat32);
    }
    action_source = torch::tensor(m.action().source, torch::kLong);
    action_sign = torch::tensor(m.action().sign, torch::kFloat32);
  }
  static torch::Tensor apply(const torch::Tensor& x, const torch::Tensor& source, const torch::Tensor& sign) {
    return x.reshape({x.size(0), -1}).index_select(1, source).mul(sign).reshape(x.sizes());
  }
  torch::Tensor field(ObsField f, const torch::Tensor& x) const {
    return apply(x, source[static_cast<std::size_t>(f)], sign[static_cast<std::size_t>(f)]);
  }
  torch::Tensor action(const torch::Tensor& a) const { return apply(a, action_source, action_sign); }
};

std::vector<float> to_vector(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

torch::Tensor from_vector(const std::vector<float>& v) {
  return torch::tensor(v, torch::kFloat32);
}

// Sum over ranks, in place, of a vector of doubles (statistics, stop flags).
void sum_over_ranks(std::vector<double>* v) {
  if (mpi::size() > 1) mpi::allreduce_sum(v->data(), v->size());
}

// Seeds of torch's generator for the draws of one iteration (sampling, minibatch order). The
// same on every rank: each rank draws the whole run's block and keeps its share (see the top).
// (The formula once mixed in a rank number; 0 is kept so that the streams stay the same.)
std::uint64_t iteration_seed(std::uint64_t seed, int iteration, std::uint64_t purpose) {
  constexpr std::uint64_t kRank = 0;
  return mix64(mix64(mix64(seed) ^ kRank) ^ (static_cast<std::uint64_t>(iteration) << 8 | purpose));
}

// Global (all-rank) mean and M2 of one rollout batch, merged into `stats`.
void merge_batch_stats(RunningStats* stats, const torch::Tensor& rows2d) {
  RunningStats local(stats->dim());
  const torch::Tensor c = rows2d.contiguous();
  local.add_batch(std::span<const float>(c.data_ptr<float>(), static_cast<std::size_t>(c.numel())),
                  static_cast<std::size_t>(c.size(0)));
  const std::size_t d = stats->dim();
  // pack count, count*mean, M2 + count*mean^2: sums over ranks give the global batch summary
  std::vector<double> packed(1 + 2 * d);
  packed[0] = local.count();
  for (std::size_t j = 0; j < d; ++j) {
    packed[1 + j] = local.count() * local.mean()[j];
    packed[1 + d + j] = local.m2()[j] + local.count() * local.mean()[j] * local.mean()[j];
  }
  sum_over_ranks(&packed);
  const double n = packed[0];
  std::vector<double> mean(d), m2(d);
  for (std::size_t j = 0; j < d; ++j) {
    mean[j] = packed[1 + j] / n;
    m2[j] = std::max(0.0, packed[1 + d + j] - n * mean[j] * mean[j]);
  }
  stats->merge(n, mean, m2);
}

nlohmann::json stats_to_json(const RunningStats& s) {
  return {{"count", s.count()}, {"mean", s.mean()}, {"m2", s.m2()}};
}

void stats_from_json(const nlohmann::json& j, RunningStats* s) {
  s->restore(j.at("count").get<double>(), j.at("mean").get<std::vector<double>>(),
             j.at("m2").get<std::vector<double>>());
}

std::vector<std::string> log_columns() {
  std::vector<std::string> c = {"iteration", "env_steps", "wall_time_s", "sim_s", "policy_s",
                                "learn_s", "sim_steps_per_s", "train_steps_per_s",
                                "mean_step_reward"};
  for (int t = 0; t < kNumRewardTerms; ++t)
    c.push_back("reward_" + std::string(reward_term_name(static_cast<RewardTerm>(t))));
  for (const char* s : {"episodes", "mean_episode_return", "mean_episode_length_s", "success_rate",
                        "fall_rate"})
    c.push_back(s);
  for (TerrainType t : kAllTerrainTypes) c.push_back("level_" + std::string(terrain_type_name(t)));
  for (const char* s : {"mean_level", "surrogate_loss", "value_loss", "entropy", "approx_kl",
                        "clip_fraction", "learning_rate", "action_std", "symmetry_loss"})
    c.push_back(s);
  return c;
}

// Mean loss terms over some samples (a minibatch, a worker's part of one, or a whole update):
// the KL is what the adaptive rate reads, total decides whether the run diverged. Figures of
// parts combine as their share-weighted sum (add_scaled), in a fixed order.
struct LossFigures {
  double total = 0, surrogate = 0, value = 0, entropy = 0, kl = 0, clip_fraction = 0, symmetry = 0;

  void add_scaled(const LossFigures& o, double w) {
    total += w * o.total, surrogate += w * o.surrogate, value += w * o.value;
    entropy += w * o.entropy, kl += w * o.kl, clip_fraction += w * o.clip_fraction;
    symmetry += w * o.symmetry;
  }
};

class Trainer {
 public:
  Trainer(const TrainConfig& config, const TrainOptions& options, const RolloutEnvFactory& make_envs)
      : config_(config), options_(options), rank_(mpi::rank()), ranks_(mpi::size()) {
    set_torch_threads(1, config_.learn_threads);
    keep_freed_memory_for_reuse();
    update_pool_ = std::make_unique<ThreadPool>(config_.update_workers);
    VecEnvConfig vc;
    vc.num_envs = config_.num_envs;
    vc.threads = config_.threads;
    // one run seed for all ranks; rank r holds the run's environments r*n .. r*n+n-1
    vc.run_seed = config_.seed;
    vc.first_env = rank_ * config_.num_envs;
    first_env_ = vc.first_env;
    vc.env = config_.env;
    vc.curriculum = config_.curriculum;
    fields_ = stored_fields(config_.network);
    vc.fields = fields_;
    venv_ = make_envs(config_, vc);
    if (!venv_ || venv_->num_envs() != config_.num_envs)
      throw std::logic_error("Trainer: the environment factory must build num_envs environments");
    policy_ = std::make_unique<NetworkPolicy>(config_.network, config_.seed);
    net_ = &policy_->module();
    net_->scale_mean_head(config_.mean_head_init_scale);  // a resume then loads the trained weights
    optimizer_ = std::make_unique<torch::optim::Adam>(
        net_->parameters(), torch::optim::AdamOptions(config_.ppo.learning_rate).betas({0.9, 0.999}));
    learning_rate_ = config_.ppo.learning_rate;
    proprio_stats_ = RunningStats(static_cast<std::size_t>(net_->proprio_input_dim()));
    privileged_stats_ = RunningStats(kPrivilegedDim);
    num_tokens_ = network_kind_info(config_.policy).num_tokens > 0
                      ? network_kind_info(config_.policy).num_tokens : kNumTokens;
    if (config_.ppo.symmetry_loss_weight > 0) {
      try {
        mirror_ = std::make_unique<TorchMirror>(venv_->mirror(num_tokens_), fields_);
      } catch (const std::runtime_error& e) {
        throw std::runtime_error("ppo.symmetry_loss_weight " + std::to_string(config_.ppo.symmetry_loss_weight) +
                                 ": " + e.what());
      }
    }
  }

  TrainSummary run() {
    std::filesystem::create_directories(options_.out_dir);
    if (options_.resume) {
      const Clock::time_point replay_start = Clock::now();
      load_state();
      std::vector<double> diverged{static_cast<double>(replay_diverged_)};
      sum_over_ranks(&diverged);
      if (rank_ == 0 && options_.progress)
        std::cerr << "train: resumed at iteration " << iteration_
                  << (state_has_episodes_ ? ", the running episodes replayed in "
                                          : ", every environment starting a fresh episode (a "
                                            "unipoint-trainer-state-1 file saves no running episodes) in ")
                  << seconds_since(replay_start) << " s\n";
      if (rank_ == 0 && diverged[0] > 0)
        std::cerr << "train: warning: " << diverged[0] << " of " << config_.num_envs * ranks_
                  << " environments did not replay to the state they were checkpointed in (a build or "
                     "machine that computes differently from the one that wrote "
                  << (options_.out_dir / kStateFile).string()
                  << "?); they go on from where the replay left them, so this run is no longer an exact "
                     "continuation\n";
      begin_session(diverged[0] > 0 ? "resumed; " + std::to_string(static_cast<long long>(diverged[0])) +
                                          " environments did not replay exactly"
                    : state_has_episodes_ ? "resumed, episodes replayed exactly"
                                          : "resumed, episodes restarted (format-1 state)");
    } else {
      if (!options_.init_from.empty()) warm_start();
      venv_->reset_all();
      begin_session(options_.init_from.empty() ? "from the seed"
                                               : "warm start from `" + options_.init_from.string() + "`");
    }
    std::unique_ptr<TrainingLog> log;
    if (rank_ == 0)
      // a run killed between checkpoints logged iterations past its checkpoint's iteration_,
      // which this session runs again
      log = std::make_unique<TrainingLog>(options_.out_dir / kLogFile, log_columns(), iteration_);
    venv_->write_observations(&obs_);
    const Clock::time_point session_start = Clock::now();
    const double wall_before = wall_time_s_;
    ProgressReporter progress("train " + std::string(network_kind_info(config_.policy).name),
                              static_cast<std::uint64_t>(std::max(0, config_.iterations - iteration_)),
                              std::cerr, options_.progress && rank_ == 0 ? ProgressMode::kAuto
                                                                         : ProgressMode::kSilent);
    bool interrupted = false;
    while (iteration_ < config_.iterations) {
      LogRow row = iterate();
      wall_time_s_ = wall_before + seconds_since(session_start);
      row[2].second = wall_time_s_;
      if (log) log->append(row);
      ++iteration_;
      progress.set_status(status_line(row));
      progress.advance();
      std::vector<double> stop{options_.stop_requested && options_.stop_requested->load() ? 1.0 : 0.0};
      sum_over_ranks(&stop);
      interrupted = stop[0] > 0;
      const bool due = iteration_ % config_.checkpoint_every == 0 || iteration_ == config_.iterations;
      if (due || interrupted) checkpoint();
      if (interrupted) break;
    }
    progress.finish();
    TrainSummary s;
    s.iterations_done = iteration_;
    s.env_steps = env_steps_;
    s.wall_time_s = wall_time_s_;
    s.interrupted = interrupted;
    s.checkpoint = options_.out_dir / kPolicyFile;
    return s;
  }

 private:
  static std::string status_line(const LogRow& row) {
    auto get = [&](const std::string& k) {
      for (const auto& [name, v] : row)
        if (name == k) return v;
      return 0.0;
    };
    char buf[160];
    std::snprintf(buf, sizeof buf, "return %.2f, level %.2f, %.0f steps/s", get("mean_episode_return"),
                  get("mean_level"), get("train_steps_per_s"));
    return buf;
  }

  void apply_normalization() {
    if (!config_.ppo.normalize_observations) return;
    net_->set_normalization(from_vector(proprio_stats_.mean_float()),
                            from_vector(proprio_stats_.std_for_normalization()),
                            from_vector(privileged_stats_.mean_float()),
                            from_vector(privileged_stats_.std_for_normalization()),
                            static_cast<float>(config_.ppo.normalized_clip));
  }

  // One PPO iteration: rollout, advantages, update. Returns the log row.
  LogRow iterate() {
    const int T = config_.ppo.steps_per_env;
    const int N = venv_->num_envs();
    const Clock::time_point t0 = Clock::now();
    set_blas_threads(1);  // the simulation has the cores; the forwards are small products
    double policy_s = 0;
    Rollout ro;
    auto gen = at::make_generator<at::CPUGeneratorImpl>(iteration_seed(config_.seed, iteration_, 1));
    std::vector<float> actions_flat;
    std::vector<std::uint8_t> forward_command(static_cast<std::size_t>(N), 0);
    double episodes = 0, episode_return = 0, episode_length = 0, successes = 0, falls = 0;
    double forward_episodes = 0, reward_total = 0;
    std::vector<torch::Tensor> actions, log_probs, values, means, log_stds;
    std::vector<std::vector<torch::Tensor>> obs_steps(kNumObsFields);
    for (int t = 0; t < T; ++t) {
      const Clock::time_point p0 = Clock::now();
      nets::TorchObs o = nets::to_torch(obs_, fields_, num_tokens_);
      for (int f = 0; f < kNumObsFields; ++f)
        if (fields_ & (1u << f)) obs_steps[static_cast<std::size_t>(f)].push_back(field_of(o, static_cast<ObsField>(f)).clone());
      torch::Tensor a, lp, v, mean, log_std;
      {
        torch::NoGradGuard no_grad;
        const nets::ActorOutput out = net_->actor(o);
        v = net_->critic(o).squeeze(1);
        // the run's whole block (all ranks' environments), this rank's rows of it
        torch::Tensor eps = torch::randn({static_cast<std::int64_t>(N) * ranks_, kNumActions}, gen);
        if (ranks_ > 1) eps = eps.slice(0, first_env_, first_env_ + N);
        a = out.mean + out.log_std.exp() * eps;
        lp = gaussian_log_prob(eps, out.log_std);
        mean = out.mean;
        log_std = out.log_std;
      }
      if (!torch::isfinite(a).all().item<bool>())
        throw TrainingDiverged("iteration " + std::to_string(iteration_) +
                               ": the policy produced a non-finite action");
      actions.push_back(a);
      log_probs.push_back(lp);
      values.push_back(v);
      means.push_back(mean);
      log_stds.push_back(log_std);
      actions_flat = to_vector(a);
      policy_s += seconds_since(p0);
      // the command of the episode each env is in (a done env is reset inside step())
      for (int e = 0; e < N; ++e) forward_command[static_cast<std::size_t>(e)] = venv_->forward_command(e);
      const VecStepResult& r = venv_->step(actions_flat);
      const std::vector<float> v_now = to_vector(v);
      for (int e = 0; e < N; ++e) {
        float reward = r.reward[static_cast<std::size_t>(e)];
        reward_total += reward;  // what the learner sees (after only_positive_total, if on)
        // a time-out is a truncation, not a terminal state: credit the value of continuing
        if (r.timeout[static_cast<std::size_t>(e)])
          reward += static_cast<float>(config_.ppo.gamma) * v_now[static_cast<std::size_t>(e)];
        ro.rewards.push_back(reward);
        ro.done.push_back(r.done[static_cast<std::size_t>(e)]);
        for (int k = 0; k < kNumRewardTerms; ++k) ro.reward_terms[static_cast<std::size_t>(k)] += r.reward_terms[static_cast<std::size_t>(e)][static_cast<std::size_t>(k)];
        if (r.done[static_cast<std::size_t>(e)]) {
          const EpisodeStats& es = venv_->last_episode(e);
          episodes += 1;
          episode_return += es.reward_total;
          episode_length += es.steps * venv_->control_dt_s();
          // success counts only under a forward command: the tracks are laid out along +x
          forward_episodes += forward_command[static_cast<std::size_t>(e)];
          successes += es.crossed_goal && forward_command[static_cast<std::size_t>(e)] ? 1 : 0;
          falls += r.termination[static_cast<std::size_t>(e)] == Termination::kFall ? 1 : 0;
        }
      }
      venv_->write_observations(&obs_);
    }
    torch::Tensor last_values;
    {
      torch::NoGradGuard no_grad;
      last_values = net_->critic(nets::to_torch(obs_, fields_, num_tokens_)).squeeze(1);
    }
    const double sim_s = seconds_since(t0);
    const std::int64_t B = static_cast<std::int64_t>(T) * N;
    ro.actions = torch::stack(actions).reshape({B, kNumActions});
    ro.log_prob = torch::stack(log_probs).reshape({B});
    ro.values = torch::stack(values).reshape({B});
    ro.mean = torch::stack(means).reshape({B, kNumActions});
    ro.log_std = torch::stack(log_stds).reshape({B, kNumActions});
    for (int f = 0; f < kNumObsFields; ++f) {
      if (!(fields_ & (1u << f))) continue;
      const torch::Tensor s = torch::stack(obs_steps[static_cast<std::size_t>(f)]);
      std::vector<std::int64_t> shape{B};
      for (std::int64_t d = 2; d < s.dim(); ++d) shape.push_back(s.size(d));
      ro.obs.emplace_back(static_cast<ObsField>(f), s.reshape(shape));
    }
    const AdvantageBatch adv = compute_gae(ro.rewards, to_vector(ro.values), ro.done,
                                           to_vector(last_values), T, N, config_.ppo.gamma,
                                           config_.ppo.gae_lambda);

    const Clock::time_point l0 = Clock::now();
    set_blas_threads(config_.learn_threads);
    const LossFigures us = update(ro, adv);
    // normalization follows the data after the update, so an iteration's rollout and update
    // see the same normalization (the probability ratio starts at exactly 1)
    if (config_.ppo.normalize_observations) {
      for (const auto& [f, t] : ro.obs) {
        if (f == ObsField::kPrivileged) merge_batch_stats(&privileged_stats_, t);
      }
      std::vector<torch::Tensor> proprio{obs_of(ro, ObsField::kProprioHistory).reshape({B, -1}),
                                         obs_of(ro, ObsField::kCommand)};
      if (config_.network.gait_clock) proprio.push_back(obs_of(ro, ObsField::kGaitClock));
      merge_batch_stats(&proprio_stats_, torch::cat(proprio, 1));
      apply_normalization();
    }
    const double learn_s = seconds_since(l0);
    env_steps_ += B * ranks_;

    // statistics over all ranks
    std::vector<double> sums{episodes, episode_return, episode_length, successes, falls,
                             forward_episodes, reward_total};
    for (double x : ro.reward_terms) sums.push_back(x);
    for (TerrainType type : kAllTerrainTypes) {
      double level_sum = 0, count = 0;
      for (int e = 0; e < N; ++e)
        if (venv_->curriculum().type(e) == type) {
          level_sum += venv_->curriculum().level(e);
          count += 1;
        }
      sums.push_back(level_sum);
      sums.push_back(count);
    }
    sum_over_ranks(&sums);
    const double total_steps = static_cast<double>(B) * ranks_;
    LogRow row;
    row.emplace_back("iteration", iteration_);
    row.emplace_back("env_steps", static_cast<double>(env_steps_));
    row.emplace_back("wall_time_s", 0.0);  // set by the caller
    row.emplace_back("sim_s", sim_s);
    row.emplace_back("policy_s", policy_s);
    row.emplace_back("learn_s", learn_s);
    row.emplace_back("sim_steps_per_s", total_steps / std::max(1e-9, sim_s));
    row.emplace_back("train_steps_per_s", total_steps / std::max(1e-9, sim_s + learn_s));
    row.emplace_back("mean_step_reward", sums[6] / total_steps);
    for (int k = 0; k < kNumRewardTerms; ++k)
      row.emplace_back("reward_" + std::string(reward_term_name(static_cast<RewardTerm>(k))),
                       sums[7 + static_cast<std::size_t>(k)] / total_steps);
    const double n_ep = sums[0];
    auto per_episode = [&](double x) { return n_ep > 0 ? x / n_ep : std::nan(""); };
    row.emplace_back("episodes", n_ep);
    row.emplace_back("mean_episode_return", per_episode(sums[1]));
    row.emplace_back("mean_episode_length_s", per_episode(sums[2]));
    row.emplace_back("success_rate", sums[5] > 0 ? sums[3] / sums[5] : std::nan(""));
    row.emplace_back("fall_rate", per_episode(sums[4]));
    double all_levels = 0, all_count = 0;
    std::size_t k = 7 + kNumRewardTerms;
    for (TerrainType type : kAllTerrainTypes) {
      const double level_sum = sums[k++], count = sums[k++];
      row.emplace_back("level_" + std::string(terrain_type_name(type)), count > 0 ? level_sum / count : std::nan(""));
      all_levels += level_sum;
      all_count += count;
    }
    row.emplace_back("mean_level", all_levels / all_count);
    row.emplace_back("surrogate_loss", us.surrogate);
    row.emplace_back("value_loss", us.value);
    row.emplace_back("entropy", us.entropy);
    row.emplace_back("approx_kl", us.kl);
    row.emplace_back("clip_fraction", us.clip_fraction);
    row.emplace_back("learning_rate", learning_rate_);
    row.emplace_back("action_std", action_std(ro));
    row.emplace_back("symmetry_loss", us.symmetry);
    return row;
  }

  // Mean action standard deviation of the rollout, over all ranks' samples (a state-dependent
  // log-std differs by rank).
  double action_std(const Rollout& ro) const {
    if (ranks_ == 1) return ro.log_std.exp().mean().item<double>();
    std::vector<double> m{ro.log_std.exp().to(torch::kFloat64).sum().item<double>(),
                          static_cast<double>(ro.log_std.numel())};
    sum_over_ranks(&m);
    return m[0] / m[1];
  }

  static const torch::Tensor& obs_of(const Rollout& ro, ObsField f) {
    for (const auto& [field, t] : ro.obs)
      if (field == f) return t;
    throw std::logic_error("rollout holds no field " + std::string(obs_field_name(f)));
  }

  // Replaces each rank's gradient g_r (of its share's mean loss) by sum_r weight_r * g_r, with
  // weight_r = m_r / m its share of the minibatch: the gradient of the whole minibatch's mean loss.
  void allreduce_gradients(double weight) {
    if (ranks_ == 1) return;
    std::vector<torch::Tensor> grads;
    for (auto& p : net_->parameters())
      if (p.grad().defined()) grads.push_back(p.grad().reshape({-1}));
    torch::Tensor flat = torch::cat(grads).contiguous();
    flat.mul_(weight);
    mpi::allreduce_sum(flat.data_ptr<float>(), static_cast<std::size_t>(flat.numel()));
    std::int64_t offset = 0;
    for (auto& p : net_->parameters()) {
      if (!p.grad().defined()) continue;
      const std::int64_t n = p.grad().numel();
      p.grad().copy_(flat.slice(0, offset, offset + n).view_as(p.grad()));
      offset += n;
    }
  }

  // The loss terms of the samples `idx`, as a graph to differentiate, and their values.
  struct PartLoss {
    torch::Tensor total;
    LossFigures figures;
  };
  // The mirror loss is taken on the samples of idx at the positions `mirror.positions`, and its
  // mean over them is multiplied by `mirror.factor` (mirror_part_of below).
  struct MirrorPart {
    torch::Tensor positions;  // into idx; undefined: every sample; empty: none
    double factor = 1.0;
  };
  PartLoss part_loss(const Rollout& ro, const torch::Tensor& idx, const torch::Tensor& advantages,
                     const torch::Tensor& returns,
                     const std::vector<std::pair<ObsField, torch::Tensor>>& mirrored_obs,
                     const MirrorPart& mirror) {
    const PpoConfig& ppo = config_.ppo;
    nets::TorchObs o;
    o.batch = idx.numel();
    for (const auto& [f, t] : ro.obs) field_of(o, f) = t.index_select(0, idx);
    const nets::ActorOutput out = net_->actor(o);
    const torch::Tensor value = net_->critic(o).squeeze(1);
    PpoMinibatch batch;
    batch.actions = ro.actions.index_select(0, idx);
    batch.mean = out.mean;
    batch.log_std = out.log_std;
    batch.old_mean = ro.mean.index_select(0, idx);
    batch.old_log_std = ro.log_std.index_select(0, idx);
    batch.old_log_prob = ro.log_prob.index_select(0, idx);
    batch.value = value;
    batch.old_value = ro.values.index_select(0, idx);
    batch.returns = returns.index_select(0, idx);
    batch.advantages = advantages.index_select(0, idx);
    const PpoLossTerms terms = ppo_loss_terms(batch, ppo);
    PartLoss p;
    p.total = terms.total;
    const bool all = !mirror.positions.defined();
    if (mirror_ && (all || mirror.positions.numel() > 0)) {
      // the mirror loss: the action on the mirrored observation, mirrored back, should be the
      // action on the observation itself
      const torch::Tensor rows = all ? idx : idx.index_select(0, mirror.positions);
      nets::TorchObs mirrored;
      mirrored.batch = rows.numel();
      for (const auto& [f, t] : mirrored_obs) field_of(mirrored, f) = t.index_select(0, rows);
      const torch::Tensor own = all ? out.mean : out.mean.index_select(0, mirror.positions);
      torch::Tensor symmetry = (own - mirror_->action(net_->actor(mirrored).mean)).pow(2).mean();
      // a factor of exactly 1 (every sample mirrored) leaves the graph as it was before
      // ppo.symmetry_sample_fraction existed, so such runs repeat theirs bit for bit
      if (mirror.factor != 1.0) symmetry = symmetry * mirror.factor;
      p.total = p.total + ppo.symmetry_loss_weight * symmetry;
      p.figures.symmetry = symmetry.item<double>();
    }
    p.figures.total = p.total.item<double>();
    p.figures.surrogate = terms.surrogate.item<double>();
    p.figures.value = terms.value.item<double>();
    p.figures.entropy = terms.entropy.item<double>();
    p.figures.kl = terms.approx_kl;
    p.figures.clip_fraction = clip_fraction(terms.ratio, ppo);
    return p;
  }

  // The gradient of the mean loss over the samples `idx`, left in the parameters' .grad, and
  // the loss terms.
  LossFigures minibatch_gradients(const Rollout& ro, const torch::Tensor& idx,
                                      const torch::Tensor& advantages, const torch::Tensor& returns,
                                      const std::vector<std::pair<ObsField, torch::Tensor>>& mirrored_obs) {
    optimizer_->zero_grad();
    const std::int64_t m = idx.numel();
    const int workers = static_cast<int>(std::min<std::int64_t>(config_.update_workers, m));
    // pieces of at most update_chunk_samples, at least one per worker
    const std::int64_t chunk = config_.update_chunk_samples > 0 ? config_.update_chunk_samples : m;
    const std::int64_t pieces = std::max<std::int64_t>(workers, (m + chunk - 1) / chunk);
    // ppo.symmetry_sample_fraction: the mirror loss is the mean over k of the minibatch's samples
    // at fixed, evenly spread positions (a random subset: the minibatch is a slice of a random
    // permutation), however the minibatch is cut into pieces
    const std::int64_t k = mirrored_samples(m);
    if (workers <= 1 && pieces == 1) {
      PartLoss p = part_loss(ro, idx, advantages, returns, mirrored_obs, mirror_part_of(0, m, m, k));
      p.total.backward();
      return p.figures;
    }
    // Data-parallel over threads: worker w takes the contiguous part [m*w/W, m*(w+1)/W) of the
    // minibatch and computes the gradient of its part's mean loss (torch::autograd::grad: into its
    // own tensors, so nothing is accumulated concurrently). The minibatch's mean loss is
    // sum_w (m_w/m) loss_w, so its gradient and figures are the parts' weighted by m_w/m, summed
    // in worker order whatever thread finished first. With update_chunk_samples a worker's part
    // is itself the pieces [m*p/P, m*(p+1)/P) of its share of the P pieces, whose gradients and
    // figures it sums weighted by m_p/m_w, in piece order.
    const std::vector<torch::Tensor> params = net_->parameters();
    std::vector<std::vector<torch::Tensor>> grads(static_cast<std::size_t>(workers));
    std::vector<LossFigures> figures(static_cast<std::size_t>(workers));
    std::vector<double> share(static_cast<std::size_t>(workers));
    auto work = [&](std::size_t w) {
      // a test's failure, thrown where libtorch's was: inside worker 0's part
      if (w == 0 && injected_update_failures.load() > 0 && injected_update_failures.fetch_sub(1) > 0) {
        throw c10::Error({__func__, __FILE__, __LINE__}, "injected for a test");
      }
      const std::int64_t first_piece = pieces * static_cast<std::int64_t>(w) / workers;
      const std::int64_t end_piece = pieces * static_cast<std::int64_t>(w + 1) / workers;
      const std::int64_t begin = m * first_piece / pieces, end = m * end_piece / pieces;
      share[w] = static_cast<double>(end - begin) / static_cast<double>(m);
      for (std::int64_t piece = first_piece; piece < end_piece; ++piece) {
        const std::int64_t b = m * piece / pieces, e = m * (piece + 1) / pieces;
        PartLoss p = part_loss(ro, idx.slice(0, b, e), advantages, returns, mirrored_obs,
                               mirror_part_of(b, e, m, k));
        std::vector<torch::Tensor> g = torch::autograd::grad({p.total}, params, /*grad_outputs=*/{},
                                                             /*retain_graph=*/false, /*create_graph=*/false,
                                                             /*allow_unused=*/true);
        if (end_piece - first_piece == 1) {  // one piece: the part itself
          grads[w] = std::move(g);
          figures[w] = p.figures;
          break;
        }
        const double piece_share = static_cast<double>(e - b) / static_cast<double>(end - begin);
        figures[w].add_scaled(p.figures, piece_share);
        add_scaled_gradients(g, piece_share, &grads[w]);
      }
    };
    // libtorch 1.13 once failed an internal assert inside a worker's autograd::grad (session 15,
    // docs/training.md "Update workers"). Nothing is written before all parts are done, and the
    // parts are a deterministic function of the weights and samples, so the minibatch is
    // computed again: the same gradient as without the failure. A second failure in a row stops
    // the run, which keeps its last checkpoint.
    for (int attempt = 0;; ++attempt) {
      try {
        if (workers > 1) {
          update_pool_->parallel_for(static_cast<std::size_t>(workers), work);
        } else {
          work(0);
        }
        break;
      } catch (const c10::Error& e) {
        if (attempt >= 1) throw;
        const std::string what = e.what();
        std::cerr << "train: libtorch failed inside the update (" << what.substr(0, what.find('\n'))
                  << "); computing the minibatch again\n";
        for (auto& g : grads) g.clear();
        for (auto& f : figures) f = LossFigures{};
      }
    }
    LossFigures r;
    std::vector<torch::Tensor> sum;
    for (std::size_t w = 0; w < grads.size(); ++w) {
      r.add_scaled(figures[w], share[w]);
      add_scaled_gradients(grads[w], share[w], &sum);
    }
    for (std::size_t j = 0; j < params.size(); ++j)
      if (sum[j].defined()) params[j].mutable_grad() = sum[j];
    return r;
  }

  // How many of a minibatch of m samples the mirror loss is taken on: ceil(fraction * m), at
  // least 1 (the 1e-9 keeps 0.3 * 10 from rounding up to 4).
  std::int64_t mirrored_samples(std::int64_t m) const {
    const double f = config_.ppo.symmetry_sample_fraction;
    if (f >= 1.0) return m;
    const auto k = static_cast<std::int64_t>(std::ceil(f * static_cast<double>(m) - 1e-9));
    return std::clamp<std::int64_t>(k, 1, m);
  }

  // The piece [b, e) of a minibatch of m samples of which k are mirrored: position i is when
  // floor((i + 1) k / m) > floor(i k / m), k positions spread evenly, so that every piece (and
  // every update worker) mirrors its share. Returns the piece's mirrored positions (relative to
  // b), and the factor on their mean that makes the minibatch's mirror loss (1/k) sum over the k
  // once the piece's loss is weighted by its share (e - b) / m.
  static MirrorPart mirror_part_of(std::int64_t b, std::int64_t e, std::int64_t m, std::int64_t k) {
    MirrorPart part;
    const std::int64_t rows = (e * k) / m - (b * k) / m;
    if (rows < e - b) {
      std::vector<std::int64_t> at;
      at.reserve(static_cast<std::size_t>(rows));
      for (std::int64_t i = b; i < e; ++i)
        if (((i + 1) * k) / m > (i * k) / m) at.push_back(i - b);
      part.positions = torch::tensor(at, torch::kLong);
    }
    if (rows == 0) return part;
    const double num = static_cast<double>(rows) * static_cast<double>(m);
    const double den = static_cast<double>(e - b) * static_cast<double>(k);
    part.factor = num == den ? 1.0 : num / den;
    return part;
  }

  // *sum += weight * g, per parameter, for the parameters g has a gradient of (*sum is sized to
  // g on first use; a parameter's first term is weight * g). The parts of a minibatch combine
  // through this in a fixed order, so a run repeats itself bit for bit.
  static void add_scaled_gradients(const std::vector<torch::Tensor>& g, double weight,
                                   std::vector<torch::Tensor>* sum) {
    torch::NoGradGuard no_grad;
    if (sum->empty()) sum->resize(g.size());
    for (std::size_t j = 0; j < g.size(); ++j) {
      if (!g[j].defined()) continue;
      torch::Tensor& acc = (*sum)[j];
      acc = acc.defined() ? acc.add(g[j], weight) : g[j].mul(weight);
    }
  }

  LossFigures update(const Rollout& ro, const AdvantageBatch& adv_batch) {
    const PpoConfig& ppo = config_.ppo;
    const std::int64_t B = ro.actions.size(0);
    torch::Tensor advantages = from_vector(adv_batch.advantages);
    const torch::Tensor returns = from_vector(adv_batch.returns);
    if (ppo.normalize_advantages) {
      std::vector<double> m{static_cast<double>(B), advantages.sum().item<double>(),
                            (advantages * advantages).sum().item<double>()};
      sum_over_ranks(&m);
      const double mean = m[1] / m[0];
      const double std = std::sqrt(std::max(0.0, m[2] / m[0] - mean * mean));
      advantages = (advantages - mean) / (std + 1e-8);
    }
    auto gen = at::make_generator<at::CPUGeneratorImpl>(iteration_seed(config_.seed, iteration_, 2));
    // minibatches of the run's samples over all ranks (B_all = T * N_all, sample t * N_all + i)
    const std::int64_t n_local = venv_->num_envs();
    const std::int64_t n_all = n_local * ranks_;
    const std::int64_t B_all = B * ranks_;
    const std::int64_t mb_size = B_all / ppo.minibatches;
    // the mirrored observations of the whole rollout, once per update (the epochs reuse them)
    std::vector<std::pair<ObsField, torch::Tensor>> mirrored_obs;
    if (mirror_)
      for (const auto& [f, t] : ro.obs) mirrored_obs.emplace_back(f, mirror_->field(f, t));
    LossFigures s;
    int updates = 0;
    net_->train();
    for (int epoch = 0; epoch < ppo.epochs; ++epoch) {
      const torch::Tensor perm = torch::randperm(B_all, gen, torch::kLong);
      for (int mb = 0; mb < ppo.minibatches; ++mb) {
        torch::Tensor idx = perm.slice(0, mb * mb_size, (mb + 1) * mb_size);
        // this rank's share of the minibatch, as local sample indices t * n_local + (i - first)
        double weight = 1.0;
        if (ranks_ > 1) {
          const torch::Tensor env = idx.remainder(n_all);
          const torch::Tensor step = idx.div(n_all, "floor");
          const torch::Tensor mine = env.ge(first_env_).logical_and(env.lt(first_env_ + n_local));
          idx = (step * n_local + env - first_env_).masked_select(mine);
          weight = static_cast<double>(idx.numel()) / static_cast<double>(mb_size);
          // a rank with no sample in this minibatch still takes part in the allreduce (with a
          // zero-weighted loss on one sample, so that its gradients exist and are 0)
          if (idx.numel() == 0) idx = torch::zeros({1}, torch::kLong);
        }
        const LossFigures r = minibatch_gradients(ro, idx, advantages, returns, mirrored_obs);
        if (ppo.schedule == LearningRateSchedule::kAdaptive) {
          // the KL over the whole minibatch (a per-sample mean, like the loss)
          std::vector<double> k{weight * r.kl};
          sum_over_ranks(&k);
          learning_rate_ = adapt_learning_rate(learning_rate_, k[0], ppo);
          for (auto& group : optimizer_->param_groups())
            static_cast<torch::optim::AdamOptions&>(group.options()).lr(learning_rate_);
        }
        if (!std::isfinite(r.total))
          throw TrainingDiverged("iteration " + std::to_string(iteration_) + ", epoch " +
                                 std::to_string(epoch) + ": the loss is " + std::to_string(r.total) +
                                 " (surrogate " + std::to_string(r.surrogate) + ", value " +
                                 std::to_string(r.value) + ")");
        allreduce_gradients(weight);
        torch::nn::utils::clip_grad_norm_(net_->parameters(), ppo.grad_norm_cap);
        optimizer_->step();
        // weighted by the rank's share; summed over ranks below: the whole minibatch's values
        s.add_scaled(r, weight);
        ++updates;
      }
    }
    if (ranks_ > 1) {
      std::vector<double> sums{s.surrogate, s.value, s.entropy, s.kl, s.clip_fraction, s.symmetry, s.total};
      sum_over_ranks(&sums);
      s.surrogate = sums[0], s.value = sums[1], s.entropy = sums[2], s.kl = sums[3];
      s.clip_fraction = sums[4], s.symmetry = sums[5], s.total = sums[6];
    }
    net_->eval();
    for (const auto& p : net_->parameters())
      if (!torch::isfinite(p).all().item<bool>())
        throw TrainingDiverged("iteration " + std::to_string(iteration_) +
                               ": a weight became non-finite after the update");
    s.surrogate /= updates;
    s.value /= updates;
    s.entropy /= updates;
    s.kl /= updates;
    s.clip_fraction /= updates;
    s.symmetry /= updates;
    s.total /= updates;
    return s;
  }

  // ---- checkpoints ----------------------------------------------------------------------------

  // This rank's running episodes (VecEnv::ResumeState): indices, levels, fingerprints and step
  // counts as JSON, the actions as the bytes of their floats (bit for bit; JSON would round them).
  struct EnvStateParts {
    std::string json;
    std::string action_bytes;
  };
  EnvStateParts venv_state_parts() const {
    const VecEnv::ResumeState st = venv_->resume_state();
    std::vector<std::size_t> steps;
    EnvStateParts parts;
    for (const std::vector<float>& a : st.actions) {
      steps.push_back(a.size() / kNumActions);
      if (!a.empty()) parts.action_bytes.append(reinterpret_cast<const char*>(a.data()), a.size() * sizeof(float));
    }
    parts.json = nlohmann::json{{"running_episode", st.running_episode},
                                {"level", st.level},
                                {"replay_steps", steps},
                                {"fingerprint", st.fingerprint}}
                     .dump();
    return parts;
  }

  // Name of rank r's actions in the trainer state archive.
  static std::string actions_entry(int rank) { return "env_actions_rank_" + std::to_string(rank); }

  // The environment state of this rank from a trainer state: a state of format 2 continues the
  // running episodes by replay; format 1 (until session 11) restarted every environment at each
  // checkpoint, so its environments start their `next_episode` afresh.
  static bool saves_running_episodes(const nlohmann::json& mine) { return mine.contains("running_episode"); }

  VecEnv::ResumeState read_venv_state(torch::serialize::InputArchive& archive, const nlohmann::json& mine) const {
    VecEnv::ResumeState rs;
    rs.level = mine.at("level").get<std::vector<int>>();
    const std::size_t n = rs.level.size();
    if (!saves_running_episodes(mine)) {
      rs.running_episode = mine.at("next_episode").get<std::vector<std::uint64_t>>();
      rs.actions.assign(n, {});
      rs.fingerprint.assign(n, {});
      return rs;
    }
    rs.running_episode = mine.at("running_episode").get<std::vector<std::uint64_t>>();
    rs.fingerprint = mine.at("fingerprint").get<std::vector<std::array<double, 4>>>();
    const auto steps = mine.at("replay_steps").get<std::vector<std::size_t>>();
    torch::Tensor flat;
    archive.read(actions_entry(rank_), flat);
    std::size_t total = 0;
    for (std::size_t k : steps) total += k * kNumActions;
    if (flat.scalar_type() != torch::kFloat32 || static_cast<std::size_t>(flat.numel()) != total)
      throw std::runtime_error("entry '" + actions_entry(rank_) + "' holds " + std::to_string(flat.numel()) +
                               " values, field 'replay_steps' says " + std::to_string(total) + " floats");
    flat = flat.contiguous();
    const float* p = flat.data_ptr<float>();
    for (std::size_t k : steps) {
      if (k == 0) {  // an episode that had just started (and an empty tensor has no data pointer)
        rs.actions.emplace_back();
        continue;
      }
      rs.actions.emplace_back(p, p + k * kNumActions);
      p += k * kNumActions;
    }
    return rs;
  }

  // A new row of sessions_ for this process (the state's rows before it are earlier sessions').
  void begin_session(const std::string& began) {
    session_first_env_steps_ = env_steps_;
    session_first_wall_time_s_ = wall_time_s_;
    const BuildInfo build = build_info();
    auto count = [](int n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); };
    TrainingSession s;
    s.first_iteration = s.end_iteration = iteration_;
    s.started_utc = utc_now_iso8601();
    s.began = began;
    s.git_commit = build.git_commit;
    s.build_type = build.build_type + ", " + build.compiler;
    s.machine = machine_description();
    s.layout = count(ranks_, "rank", "MPI ranks") + " x " +
               count(config_.threads, "simulation thread", "simulation threads") + ", " +
               count(config_.update_workers, "update worker", "update workers") + ", " +
               count(config_.learn_threads, "BLAS thread", "BLAS threads");
    sessions_.push_back(std::move(s));
  }

  // The current session's row brought up to this iteration.
  void update_session() {
    TrainingSession& s = sessions_.back();
    s.end_iteration = iteration_;
    s.env_steps = env_steps_ - session_first_env_steps_;
    s.wall_time_s = wall_time_s_ - session_first_wall_time_s_;
  }

  // The sessions a resumed state lists, or for a state from before they were kept one row for
  // all its iterations, with what its policy.ckpt says of the build that last checkpointed it.
  std::vector<TrainingSession> earlier_sessions(const nlohmann::json& st) const {
    if (st.contains("sessions")) return sessions_from_json(st.at("sessions").dump());
    std::string commit, machine;
    try {
      const CheckpointMeta m = read_checkpoint_meta(options_.out_dir / kPolicyFile);
      commit = m.git_commit;
      machine = m.machine;
    } catch (const std::exception&) {
      // no readable policy.ckpt beside the state: the row says "not recorded"
    }
    return {session_before_sessions_were_kept(st.at("iteration").get<int>(), st.at("env_steps").get<std::int64_t>(),
                                              st.at("wall_time_s").get<double>(), commit, machine)};
  }

  CheckpointMeta checkpoint_meta() const {
    CheckpointMeta m;
    m.steps = env_steps_;
    m.wall_time_s = wall_time_s_;
    m.machine = machine_description() + (ranks_ > 1 ? ", " + std::to_string(ranks_) + " MPI ranks" : "");
    m.seed = config_.seed;
    m.git_commit = build_info().git_commit;
    return m;
  }

  // Every rank must hold the same weights (same start, same averaged gradients); a checksum
  // compared over ranks at each checkpoint turns a silent divergence into an error.
  void check_ranks_agree() {
    if (ranks_ == 1) return;
    double local = 0;
    for (const auto& p : net_->parameters()) local += p.to(torch::kFloat64).abs().sum().item<double>();
    std::vector<double> sum{local};
    sum_over_ranks(&sum);
    if (sum[0] != local * ranks_)
      throw std::runtime_error("iteration " + std::to_string(iteration_) +
                               ": the MPI ranks' weights differ (gradient averaging is broken)");
  }

  // Saves the state (rank 0 writes; every rank's environment state is gathered to it). The
  // episodes run on: a resume replays them (VecEnv::ResumeState).
  void checkpoint() {
    check_ranks_agree();
    update_session();
    const EnvStateParts mine = venv_state_parts();
    const std::vector<std::string> per_rank = mpi::gather_strings_to_root(mine.json);
    const std::vector<std::string> per_rank_actions = mpi::gather_strings_to_root(mine.action_bytes);
    if (rank_ == 0) {
      nlohmann::json state = {
          {"format", "unipoint-trainer-state-2"},
          {"policy", std::string(network_kind_info(config_.policy).name)},
          {"gait_clock", config_.network.gait_clock},
          {"iteration", iteration_},
          {"env_steps", env_steps_},
          {"wall_time_s", wall_time_s_},
          {"learning_rate", learning_rate_},
          {"ranks", ranks_},
          {"num_envs", config_.num_envs},
          {"proprio_stats", stats_to_json(proprio_stats_)},
          {"privileged_stats", stats_to_json(privileged_stats_)},
      };
      if (!init_from_.is_null()) state["init_from"] = init_from_;
      state["sessions"] = nlohmann::json::parse(sessions_to_json(sessions_));
      nlohmann::json envs = nlohmann::json::array();
      for (const std::string& s : per_rank) envs.push_back(nlohmann::json::parse(s));
      state["envs"] = envs;
      torch::serialize::OutputArchive archive;
      archive.write("state", c10::IValue(state.dump()));
      for (std::size_t r = 0; r < per_rank_actions.size(); ++r) {
        const std::string& bytes = per_rank_actions[r];
        torch::Tensor t = torch::empty({static_cast<std::int64_t>(bytes.size() / sizeof(float))}, torch::kFloat32);
        if (!bytes.empty()) std::memcpy(t.data_ptr<float>(), bytes.data(), bytes.size());  // else no data pointer
        archive.write(actions_entry(static_cast<int>(r)), t);
      }
      torch::serialize::OutputArchive model, optim;
      net_->save(model);
      optimizer_->save(optim);
      archive.write("model", model);
      archive.write("optimizer", optim);
      {
        AtomicFileWriter w(options_.out_dir / kStateFile);
        archive.save_to(w.stream());
        w.commit();
      }
      policy_->save_checkpoint(options_.out_dir / kPolicyFile, checkpoint_meta());
      if (iteration_ % config_.keep_snapshot_every == 0) {
        std::filesystem::create_directories(options_.out_dir / "snapshots");
        char name[64];
        std::snprintf(name, sizeof name, "policy_iter_%06d.ckpt", iteration_);
        policy_->save_checkpoint(options_.out_dir / "snapshots" / name, checkpoint_meta());
      }
      write_learning_curve(options_.out_dir / kLogFile, options_.out_dir / "learning_curve.svg");
      TrainingCard card;
      card.policy = std::string(network_kind_info(config_.policy).name);
      card.iterations = iteration_;
      card.env_steps = env_steps_;
      card.wall_time_s = wall_time_s_;
      card.machine = checkpoint_meta().machine;
      card.seed = config_.seed;
      card.num_envs = config_.num_envs * ranks_;
      card.threads = config_.threads;
      card.git_commit = build_info().git_commit;
      for (const nlohmann::json* src = &init_from_; src->is_object();
           src = src->contains("init_from") ? &src->at("init_from") : &kNoSource) {
        char what[160];
        // a source's kind is recorded since warm starts could change it; older states lack it
        const std::string kind = src->contains("policy") ? src->at("policy").get<std::string>() + ", " : "";
        std::snprintf(what, sizeof what, " (%s%d iterations, %lld steps, %.2f h)", kind.c_str(),
                      src->at("iteration").get<int>(),
                      static_cast<long long>(src->at("env_steps").get<std::int64_t>()),
                      src->at("wall_time_s").get<double>() / 3600.0);
        card.initialized_from.push_back("`" + src->at("dir").get<std::string>() + "`" + what);
      }
      for (TerrainType t : kAllTerrainTypes) card.level_histograms.push_back(venv_->curriculum().level_histogram(t));
      card.level0_values = config_.curriculum.level0_values;
      card.terrain_weights = config_.curriculum.type_weights;
      card.sessions = sessions_;
      write_training_card(options_.out_dir, card);
    }
    mpi::barrier();
  }

  // Opens `dir`'s trainer state; `flag` (--resume, --init-from) names the option in errors.
  static void open_state(const std::filesystem::path& dir, const char* flag,
                         torch::serialize::InputArchive* archive, nlohmann::json* st) {
    const std::filesystem::path path = dir / kStateFile;
    if (!std::filesystem::exists(path))
      throw std::runtime_error(std::string(flag) + " " + dir.string() + ": no " + kStateFile +
                               " (the run never reached a checkpoint, or this is not a run folder)");
    try {
      archive->load_from(path.string());
    } catch (const c10::Error& e) {
      throw std::runtime_error("trainer state '" + path.string() + "': cannot be read (" +
                               e.msg().substr(0, e.msg().find('\n')) + ")");
    }
    c10::IValue value;
    if (!archive->try_read("state", value) || !value.isString())
      throw std::runtime_error("trainer state '" + path.string() + "': no 'state' entry");
    try {
      *st = nlohmann::json::parse(value.toStringRef());
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error("trainer state '" + path.string() + "': malformed (" + e.what() + ")");
    }
  }

  void check_policy_kind(const nlohmann::json& st) const {
    const std::string policy = st.at("policy").get<std::string>();
    if (policy != network_kind_info(config_.policy).name)
      throw std::runtime_error("field 'policy' is '" + policy + "', this run trains '" +
                               std::string(network_kind_info(config_.policy).name) + "'");
  }

  // Runs `read` on the trainer state at `path`, turning what can go wrong into one error that
  // names the file: malformed JSON, weights that do not fit (`misfit` says what), or a field's
  // check (`prefix` names the option that was reading it).
  template <class Read>
  static void read_state_or_fail(const std::filesystem::path& path, const std::string& prefix,
                                 const std::string& misfit, Read&& read) {
    try {
      read();
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error("trainer state '" + path.string() + "': malformed (" + e.what() + ")");
    } catch (const c10::Error& e) {
      throw std::runtime_error("trainer state '" + path.string() + "': " + misfit + " (" +
                               e.msg().substr(0, e.msg().find('\n')) + ")");
    } catch (const std::runtime_error& e) {
      std::string message = prefix;  // appended, not `prefix + ...`: GCC 12 misreads that as an overlap
      message += "trainer state '" + path.string() + "': " + e.what();
      throw std::runtime_error(message);
    }
  }

  // The network's weights and the observation normalizers it was trained with: what a resume
  // and a warm start both take from a state. A warm start (`widen`) may add the gait clock to a
  // network that had none, and may start a perceptive kind from a blind run (check_warm_start_kind).
  void load_network_and_normalizers(torch::serialize::InputArchive& archive, const nlohmann::json& st,
                                    bool widen = false) {
    const bool source_clock = st.value("gait_clock", false);  // absent: a run from before the clock
    if (source_clock != config_.network.gait_clock && !(widen && !source_clock))
      throw std::runtime_error(std::string("field 'gait_clock' is ") + (source_clock ? "true" : "false") +
                               ", the configuration's network.gait_clock is " +
                               (config_.network.gait_clock ? "true" : "false") +
                               (widen ? " (a warm start can add the clock, not remove it)" : ""));
    const NetworkKind source_kind = network_kind_from_name(st.at("policy").get<std::string>());
    const bool adds_clock = source_clock != config_.network.gait_clock;
    stats_from_json(st.at("privileged_stats"), &privileged_stats_);
    torch::serialize::InputArchive model;
    archive.read("model", model);
    if (!adds_clock && source_kind == config_.network.kind) {
      stats_from_json(st.at("proprio_stats"), &proprio_stats_);
      net_->load(model);
      return;
    }
    // the source's own network, then (if it had none) the clock added, into this run's network
    // or, when the kind changes too, into a clocked network of the source's kind; then (if it was
    // blind) the perception added
    NetworkConfig as_saved = config_.network;
    as_saved.kind = source_kind;
    as_saved.gait_clock = source_clock;
    nets::ActorCritic source = nets::make_actor_critic(as_saved, config_.seed);
    source->load(model);
    const bool changes_kind = source_kind != config_.network.kind;
    const nets::ActorCriticImpl* copied = source.get();
    nets::ActorCritic clocked_source{nullptr};
    if (adds_clock) {
      nets::ActorCriticImpl* target = net_;
      if (changes_kind) {
        NetworkConfig clocked = as_saved;
        clocked.gait_clock = true;
        clocked_source = nets::make_actor_critic(clocked, config_.seed);
        target = clocked_source.get();
      }
      nets::copy_adding_gait_clock(*copied, target);
      copied = target;
    }
    if (changes_kind) nets::copy_blind_into_perceptive(*copied, net_);
    RunningStats saved;
    stats_from_json(st.at("proprio_stats"), &saved);
    if (!adds_clock) {
      proprio_stats_ = saved;
      return;
    }
    // the clock's statistics as if already seen over as many samples: mean 0, variance 1/2
    std::vector<double> mean = saved.mean(), m2 = saved.m2();
    mean.resize(mean.size() + kGaitClockDim, 0.0);
    m2.resize(m2.size() + kGaitClockDim, 0.5 * saved.count());
    proprio_stats_.restore(saved.count(), mean, m2);
  }

  // A warm start takes a run of the same kind, or a blind run into a perceptive kind.
  void check_warm_start_kind(const nlohmann::json& st) const {
    const std::string policy = st.at("policy").get<std::string>();
    const std::string_view mine = network_kind_info(config_.policy).name;
    const std::string_view blind = network_kind_info(NetworkKind::kBlind).name;
    if (policy != mine && policy != blind)
      throw std::runtime_error("field 'policy' is '" + policy + "', this run trains '" + std::string(mine) +
                               "' (a warm start takes a run of the same kind, or a '" + std::string(blind) +
                               "' one)");
  }

  void warm_start() {
    torch::serialize::InputArchive archive;
    nlohmann::json st;
    open_state(options_.init_from, "--init-from", &archive, &st);
    read_state_or_fail(options_.init_from / kStateFile, "--init-from: ", "weights do not fit this network", [&] {
      check_warm_start_kind(st);
      load_network_and_normalizers(archive, st, /*widen=*/true);
      net_->set_action_log_std(config_.network.init_log_std);
      init_from_ = {{"dir", options_.init_from.string()},
                    {"policy", st.at("policy").get<std::string>()},
                    {"iteration", st.at("iteration").get<int>()},
                    {"env_steps", st.at("env_steps").get<std::int64_t>()},
                    {"wall_time_s", st.at("wall_time_s").get<double>()}};
      // a warm start of a warm start keeps the whole lineage
      if (st.contains("init_from")) init_from_["init_from"] = st.at("init_from");
    });
  }

  void load_state() {
    torch::serialize::InputArchive archive;
    nlohmann::json st;
    open_state(options_.out_dir, "--resume", &archive, &st);
    read_state_or_fail(options_.out_dir / kStateFile, "", "weights or optimizer do not fit", [&] {
      check_policy_kind(st);
      if (st.contains("init_from")) init_from_ = st.at("init_from");
      if (st.at("ranks").get<int>() != ranks_)
        throw std::runtime_error("field 'ranks' is " + std::to_string(st.at("ranks").get<int>()) +
                                 ": resume with the same number of MPI ranks (" +
                                 std::to_string(ranks_) + " now)");
      if (st.at("num_envs").get<int>() != config_.num_envs)
        throw std::runtime_error("field 'num_envs' is " + std::to_string(st.at("num_envs").get<int>()) +
                                 ", the configuration says " + std::to_string(config_.num_envs));
      iteration_ = st.at("iteration").get<int>();
      env_steps_ = st.at("env_steps").get<std::int64_t>();
      wall_time_s_ = st.at("wall_time_s").get<double>();
      sessions_ = earlier_sessions(st);
      // the adaptive schedule's rate is state; a fixed one is the configuration's
      if (config_.ppo.schedule == LearningRateSchedule::kAdaptive)
        learning_rate_ = st.at("learning_rate").get<double>();
      const nlohmann::json& mine = st.at("envs").at(static_cast<std::size_t>(rank_));
      state_has_episodes_ = saves_running_episodes(mine);
      const VecEnv::ResumeState rs = read_venv_state(archive, mine);
      load_network_and_normalizers(archive, st);
      torch::serialize::InputArchive optim;
      archive.read("optimizer", optim);
      optimizer_->load(optim);
      for (auto& group : optimizer_->param_groups())
        static_cast<torch::optim::AdamOptions&>(group.options()).lr(learning_rate_);
      replay_diverged_ = venv_->restore(rs);
    });
  }

  TrainConfig config_;
  TrainOptions options_;
  int rank_, ranks_;
  int first_env_ = 0;  // global index of this rank's first environment
  ObsFieldMask fields_ = 0;
  int num_tokens_ = kNumTokens;
  std::unique_ptr<RolloutEnv> venv_;
  int replay_diverged_ = 0;  // environments a resume's replay did not bring to their fingerprint
  bool state_has_episodes_ = true;  // false for a format-1 state: nothing to replay
  std::unique_ptr<TorchMirror> mirror_;  // set when ppo.symmetry_loss_weight > 0
  std::unique_ptr<NetworkPolicy> policy_;
  nets::ActorCriticImpl* net_ = nullptr;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  std::unique_ptr<ThreadPool> update_pool_;  // config_.update_workers threads (the caller is one)
  double learning_rate_ = 0;
  RunningStats proprio_stats_, privileged_stats_;
  Observation obs_;
  int iteration_ = 0;
  std::int64_t env_steps_ = 0;
  double wall_time_s_ = 0;
  nlohmann::json init_from_;  // the warm start's source run (null: initialized from the seed)
  std::vector<TrainingSession> sessions_;  // oldest first; this process's is the last
  std::int64_t session_first_env_steps_ = 0;
  double session_first_wall_time_s_ = 0;
  inline static const nlohmann::json kNoSource;  // null: ends the walk over init_from_'s chain
};

}  // namespace

TrainSummary run_training(const TrainConfig& config, const TrainOptions& options,
                          const RolloutEnvFactory& make_envs) {
  Trainer trainer(config, options, make_envs);
  return trainer.run();
}

TrainSummary run_training(const TrainConfig& config, const TrainOptions& options) {
  return run_training(config, options, [](const TrainConfig& c, const VecEnvConfig& rank_config) {
    // the grid from the run seed: every rank walks the same tiles with its slice of the environments
    return std::make_unique<HumanoidRolloutEnv>(rank_config, c.seed);
  });
}

void fail_next_update_gradients_for_testing(int count) { injected_update_failures.store(count); }

}  // namespace unipoint
