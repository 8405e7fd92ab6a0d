// The real PPO trainer (policies/ppo_trainer.h: the rollout, GAE and update of `unipoint train`)
// learns a small control task: a 1-D point mass driven to a target (tests/policies/point_mass_env.h).
// A broken update leaves this task unlearned, which the humanoid's tiny runs in ppo_trainer_test.cc
// (they compare runs with each other) cannot show: with the surrogate's sign flipped in
// policies/ppo_loss.cc the mean action ended 3.3 m from the target (checked once, by hand).

#include <gtest/gtest.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <utility>

#include "policies/network_policy.h"
#include "policies/ppo_trainer.h"
#include "policies/training_log.h"
#include "tests/policies/point_mass_env.h"

namespace unipoint {
namespace {

struct Evaluation {
  double mean_return = 0;  // m s: minus the time integral of the distance to the target
  double mean_final_distance_m = 0;
};

// One episode of 64 fresh environments (starts the training never saw) under `policy`'s mean
// action, or under zero force when `policy` is null.
Evaluation evaluate(Policy* policy) {
  PointMassConfig pc;
  pc.num_envs = 64;
  pc.seed = 1000;
  pc.fields = field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kCommand) |
              field_bit(ObsField::kPrivileged);
  PointMassEnv env(pc);
  env.reset_all();
  Observation obs;
  ActionBatch a;
  const std::vector<float> zero(static_cast<std::size_t>(pc.num_envs) * kNumActions, 0.0f);
  for (int t = 0; t < pc.episode_steps; ++t) {
    env.write_observations(&obs);
    if (policy) {
      EXPECT_TRUE(policy->act_mean(obs, &a).ok());
    }
    env.step(policy ? a.actions.data : zero);
  }
  Evaluation e;
  for (int i = 0; i < pc.num_envs; ++i) {
    e.mean_return += env.last_episode(i).reward_total / pc.num_envs;
    e.mean_final_distance_m += env.last_final_distance_m(i) / pc.num_envs;
  }
  return e;
}

TrainConfig point_mass_config(int iterations) {
  TrainConfig c = default_train_config(NetworkKind::kBlind);  // the paper's PPO, fixed rate 3e-4
  c.seed = 3;
  c.num_envs = 32;
  c.threads = 1;
  c.iterations = iterations;
  c.checkpoint_every = c.iterations;
  // one rollout is exactly one episode of every environment, so iteration 0's returns are those
  // of the untrained policy
  c.ppo.steps_per_env = PointMassConfig{}.episode_steps;
  c.network.init_log_std = -0.5f;  // force noise of 0.6 x max_force_n around the mean
  return c;
}

TrainSummary train_point_mass(const TrainConfig& c, const std::filesystem::path& dir,
                              bool positive_half = false) {
  std::filesystem::remove_all(dir);
  TrainOptions o;
  o.out_dir = dir;
  o.progress = false;
  return run_training(c, o, [positive_half](const TrainConfig&, const VecEnvConfig& rank) {
    PointMassConfig p;
    p.num_envs = rank.num_envs;
    p.seed = rank.run_seed;
    p.fields = rank.fields;
    p.positive_half = positive_half;
    return std::make_unique<PointMassEnv>(p);
  });
}

// Measured (release build, seed 3):
//   training rollouts: mean return -1.26 in iteration 0 (untrained), -0.44 over iterations 27-29
//     (seeds 4, 5, 6: -1.42, -1.00, -1.21 -> -0.37, -0.49, -0.37);
//     reached within 0.1 m at the episode's end: 6% -> 79%
//   mean action on 64 fresh starts: return -0.33 and final distance 0.023 m, against -1.29 and
//     0.64 m for zero force (what the untrained network's ~0 mean amounts to)
//   32 s CPU on one core (30 iterations of 32 envs x 20 steps, 5 epochs x 4 minibatches)
TEST(PpoTrainer, LearnsToDriveAPointMassToItsTarget) {
  const auto dir = std::filesystem::temp_directory_path() / "unipoint_ppo_point_mass";
  const TrainConfig c = point_mass_config(30);
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  const TrainSummary s = train_point_mass(c, dir);
  const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(s.iterations_done, c.iterations);
  EXPECT_EQ(s.env_steps, static_cast<std::int64_t>(c.iterations) * c.num_envs * c.ppo.steps_per_env);

  const LogTable log = read_training_log(dir / "log.csv");
  ASSERT_EQ(log.rows.size(), static_cast<std::size_t>(c.iterations));
  const std::size_t ret = log.column("mean_episode_return"), reached = log.column("success_rate");
  const double untrained = log.rows.front()[ret];
  double trained = 0, trained_reached = 0;
  for (std::size_t i = log.rows.size() - 3; i < log.rows.size(); ++i) {
    trained += log.rows[i][ret] / 3;
    trained_reached += log.rows[i][reached] / 3;
  }
  const Evaluation still = evaluate(nullptr);
  const auto policy = NetworkPolicy::load_checkpoint(dir / "policy.ckpt", NetworkKind::kBlind);
  const Evaluation learned = evaluate(policy.get());
  std::cerr << "point mass: rollout return " << untrained << " untrained -> " << trained
            << " (last 3 iterations), reached " << log.rows.front()[reached] << " -> "
            << trained_reached << "; mean action: return " << learned.mean_return << " (zero force "
            << still.mean_return << "), final distance " << learned.mean_final_distance_m
            << " m (zero force " << still.mean_final_distance_m << " m); " << cpu_s << " s CPU, "
            << wall_s << " s wall\n";
  EXPECT_LT(untrained, -0.9);
  EXPECT_GT(trained, -0.7);
  EXPECT_GT(trained_reached, 0.5);
  EXPECT_GT(still.mean_final_distance_m, 0.5);  // the task is not solved by doing nothing
  EXPECT_GT(learned.mean_return, -0.6);
  EXPECT_LT(learned.mean_final_distance_m, 0.15);
}

// How far `policy`'s mean force is from odd, f(-o) = -f(o), on the states it visits itself: the
// mean of |f(o) + f(-o)| and of |f(o)| over 32 fresh episodes of the rightward task (20 steps
// each, acting on its mean force). Their mirror images are where the symmetry loss acts in
// training, and where a policy without it has never been.
std::pair<double, double> asymmetry_on_visited(Policy* policy) {
  PointMassConfig p;
  p.seed = 11;  // fresh starts, not the training's
  p.positive_half = true;
  p.fields = field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kCommand) |
             field_bit(ObsField::kPrivileged);
  PointMassEnv env(p);
  env.reset_all();
  Observation obs, mirrored;
  ActionBatch a, b;
  double odd = 0, size = 0;
  const int n = p.num_envs * p.episode_steps;
  for (int step = 0; step < p.episode_steps; ++step) {
    env.write_observations(&obs);
    mirrored = obs;
    for (int i = 0; i < p.num_envs; ++i)
      for (int k = 0; k < 3; ++k) mirrored.proprio_history.row(i)[static_cast<std::size_t>(k)] *= -1.0f;
    EXPECT_TRUE(policy->act_mean(obs, &a).ok());
    EXPECT_TRUE(policy->act_mean(mirrored, &b).ok());
    for (int i = 0; i < p.num_envs; ++i) {
      const float fa = a.actions.data[static_cast<std::size_t>(i) * kNumActions];
      const float fb = b.actions.data[static_cast<std::size_t>(i) * kNumActions];
      odd += std::abs(fa + fb) / n;
      size += std::abs(fa) / n;
    }
    env.step(a.actions.data);
  }
  return {odd, size};
}

// The symmetry loss (ppo.symmetry_loss_weight) makes the learned force an odd function of the
// state, as the task is, on states the rollouts never visit: trained on rightward targets only
// (0 <= x <= g, PointMassConfig::positive_half), a policy has never seen a target to its left,
// which is what the mirror of every training state is. Both runs start from the same plainly
// initialized network (torch's init of the mean head, mean_head_init_scale 1: not odd to begin
// with) and draw the same noise, so the loss is the only difference between them.
// Why this setup (session 14): session 13's version drew x and g anywhere in [0, 1], so both
// signs of g - x, the feature the force depends on, were seen, and a policy without the loss
// came out nearly odd by chance (0.054-0.67 over seeds 3-8 on two machines); on this session's
// machine seed 3 read 0.066 without the loss and 0.11 with it (weight 10), and failed. The loss
// averages over all 23 action components, of which the point mass uses one, so weight 30 is ~1.3
// on the force. Measured here (release build, 12 iterations, seeds 3-8, a Zen 4 VM, 2026-12-22):
// mean |f(o) + f(-o)| on visited states 0.19-0.70 without the loss, 0.021-0.072 with it, a ratio
// of the two of 0.07-0.30; mean |f(o)| 0.13-0.19 with it. Weight 100 gives ratios 0.07-0.14 but
// stalls learning the task (returns -0.83 -> -0.78 on seed 8; -0.54 at weight 30, -0.36 without).
TEST(PpoTrainer, TheSymmetryLossMakesThePolicyMirrorSymmetric) {
  const auto root = std::filesystem::temp_directory_path() / "unipoint_ppo_point_mass_symmetry";
  TrainConfig c = point_mass_config(12);
  c.mean_head_init_scale = 1.0f;
  train_point_mass(c, root / "off", true);
  c.ppo.symmetry_loss_weight = 30.0;
  train_point_mass(c, root / "on", true);
  const auto off = asymmetry_on_visited(NetworkPolicy::load_checkpoint(root / "off" / "policy.ckpt", NetworkKind::kBlind).get());
  const auto on = asymmetry_on_visited(NetworkPolicy::load_checkpoint(root / "on" / "policy.ckpt", NetworkKind::kBlind).get());
  std::cerr << "point mass symmetry on visited states: without the loss |f(o) + f(-o)| " << off.first
            << " (|f| " << off.second << "); with it " << on.first << " (|f| " << on.second << ")\n";
  EXPECT_GT(off.first, 0.12) << "odd by chance without the loss: the comparison says nothing";
  EXPECT_GT(on.second, 0.05) << "the symmetry loss stopped the policy from acting";
  EXPECT_LT(on.first, 0.5 * off.first);
  EXPECT_LT(on.first, 0.12);
  const LogTable log = read_training_log(root / "on" / "log.csv");
  const std::size_t k = log.column("symmetry_loss");
  EXPECT_GT(log.rows.front()[k], 0.0);
  EXPECT_EQ(read_training_log(root / "off" / "log.csv").rows.back()[k], 0.0);
}

TEST(PpoTrainer, TheSymmetryLossIsRefusedForATaskWithoutAMirror) {
  TrainConfig c = point_mass_config(1);
  c.ppo.symmetry_loss_weight = 1.0;
  TrainOptions o;
  o.out_dir = std::filesystem::temp_directory_path() / "unipoint_ppo_no_mirror";
  o.progress = false;
  struct NoMirror final : RolloutEnv {
    explicit NoMirror(PointMassConfig p) : task(p) {}
    int num_envs() const override { return task.num_envs(); }
    double control_dt_s() const override { return task.control_dt_s(); }
    void reset_all() override { task.reset_all(); }
    const VecStepResult& step(const std::vector<float>& a) override { return task.step(a); }
    void write_observations(Observation* obs) override { task.write_observations(obs); }
    VecEnv::ResumeState resume_state() const override { return task.resume_state(); }
    int restore(const VecEnv::ResumeState& s) override { return task.restore(s); }
    bool forward_command(int i) const override { return task.forward_command(i); }
    const EpisodeStats& last_episode(int i) const override { return task.last_episode(i); }
    const TerrainCurriculum& curriculum() const override { return task.curriculum(); }
    PointMassEnv task;
  };
  try {
    run_training(c, o, [](const TrainConfig&, const VecEnvConfig& rank) {
      PointMassConfig p;
      p.num_envs = rank.num_envs;
      p.fields = rank.fields;
      return std::make_unique<NoMirror>(p);
    });
    FAIL() << "a symmetry loss without a mirror was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ppo.symmetry_loss_weight"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no left-right mirror"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace unipoint
