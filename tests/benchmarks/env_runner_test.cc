// The benchmark's episode runner gives each policy the fields it reads: here a checkpoint whose
// network reads the gait clock gets, at every control step, the clock of the episode time it
// acts at (phase 0 at the start), and a plain network's checkpoint gets none.

#include "benchmarks/env_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "policies/network_policy.h"

namespace unipoint {
namespace {

Protocol one_flat_episode(const std::string& spec) {
  Protocol p;
  p.name = "env_runner_test";
  p.run_seed = 5;
  p.methods = {MethodSpec{"clocked", spec}};
  p.terrains = {"slope"};
  p.levels = {0};
  p.conditions = {EvalCondition{}};
  p.training_seeds = p.envs = p.rollouts = 1;
  return p;
}

TEST(EnvEpisodeRunner, AClockedCheckpointReadsTheClockOfItsEpisodeTime) {
  const auto dir = std::filesystem::temp_directory_path() / "unipoint_env_runner_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (bool clocked : {true, false}) {
    NetworkConfig config;
    config.kind = NetworkKind::kBlind;
    config.gait_clock = clocked;
    const auto ckpt = dir / (clocked ? "clocked.ckpt" : "plain.ckpt");
    NetworkPolicy(config, 3).save_checkpoint(ckpt, {});
    const Protocol p = one_flat_episode("ckpt:" + ckpt.string());
    EnvEpisodeRunner runner(make_env_runner_shared(p, EnvConfig{}), 0);
    int steps = 0;
    double worst = 0;
    runner.run_observed(plan_episodes(p).front(), [&](const EpisodeStepView& v) {
      if (v.final) return;
      if (!clocked) {
        EXPECT_TRUE(v.obs.gait_clock.empty());
        ++steps;
        return;
      }
      ASSERT_EQ(v.obs.gait_clock.data.size(), 2u);
      const double angle = 2.0 * M_PI * gait_phase(v.env.state().time_s);
      worst = std::max({worst, std::abs(v.obs.gait_clock.data[0] - std::sin(angle)),
                        std::abs(v.obs.gait_clock.data[1] - std::cos(angle))});
      if (steps == 0) {
        EXPECT_EQ(v.obs.gait_clock.data[1], 1.0f);  // phase 0 at the start
      }
      ++steps;
    });
    // an untrained network falls within a second or two, long enough to see the phase turn
    EXPECT_GT(steps, 10) << (clocked ? "clocked" : "plain");
    EXPECT_LT(worst, 1e-6);
  }
}

}  // namespace
}  // namespace unipoint
