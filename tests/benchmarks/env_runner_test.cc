// The benchmark's episode runner gives each policy the fields it reads: here a checkpoint whose
// network reads the gait clock gets, at every control step, the clock of the episode time it
// acts at (phase 0 at the start), and a plain network's checkpoint gets none.

#include "benchmarks/env_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "core/config_yaml.h"
#include "engine/env_config.h"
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

// benchmarks/env_configs/sensors_off.yaml blinds every exteroceptive input a policy can read: the
// depth CNN's images read the maximum range everywhere and UniPoint gets no valid token, where the
// default environment gives both something to see.
TEST(EnvEpisodeRunner, TheSensorsOffEnvConfigLeavesNothingToSee) {
  const auto dir = std::filesystem::temp_directory_path() / "unipoint_env_runner_sensors_off";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const EnvConfig off = read_env_config(
      ConfigNode::load_file(std::filesystem::path(UNIPOINT_SOURCE_DIR) / "benchmarks/env_configs/sensors_off.yaml"));
  for (NetworkKind kind : {NetworkKind::kDepthCnn, NetworkKind::kUniPoint}) {
    NetworkConfig config;
    config.kind = kind;
    const auto ckpt = dir / (std::string(network_kind_info(kind).name) + ".ckpt");
    NetworkPolicy(config, 3).save_checkpoint(ckpt, {});
    const Protocol p = one_flat_episode("ckpt:" + ckpt.string());
    for (bool sensors_off : {false, true}) {
      EnvEpisodeRunner runner(make_env_runner_shared(p, sensors_off ? off : EnvConfig{}), 0);
      int steps = 0;
      std::size_t seen = 0;  // depth pixels under the maximum range, valid tokens
      runner.run_observed(plan_episodes(p).front(), [&](const EpisodeStepView& v) {
        if (v.final) return;
        ++steps;
        for (float d : v.obs.depth.data) seen += d < kDepthMaxRange;
        for (float m : v.obs.token_mask.data) seen += m != 0.0f;
      });
      EXPECT_GT(steps, 10);
      if (sensors_off) {
        EXPECT_EQ(seen, 0u) << network_kind_info(kind).name;
      } else {
        EXPECT_GT(seen, 1000u) << network_kind_info(kind).name;
      }
    }
  }
}

// A degradation condition's episode is its nominal twin with the condition applied (the plan
// pairs them, tests/benchmarks/protocol_test.cc): a blind policy, which reads no sensor, acts the
// same under both, step for step, and a UniPoint network starts from the same observation but
// sees fewer points with its cameras off. Before session 15 each condition drew its own starts.
TEST(EnvEpisodeRunner, AConditionChangesOnlyWhatItDegrades) {
  const auto dir = std::filesystem::temp_directory_path() / "unipoint_env_runner_paired";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  EvalCondition cameras_off;
  cameras_off.name = "cameras_off";
  cameras_off.degradation.camera_front_off = cameras_off.degradation.camera_rear_off = true;
  cameras_off.degradation_set = true;
  for (NetworkKind kind : {NetworkKind::kBlind, NetworkKind::kUniPoint}) {
    NetworkConfig config;
    config.kind = kind;
    const auto ckpt = dir / (std::string(network_kind_info(kind).name) + ".ckpt");
    NetworkPolicy(config, 3).save_checkpoint(ckpt, {});
    Protocol p = one_flat_episode("ckpt:" + ckpt.string());
    p.terrains = {"stairs"};  // something for the cameras to see
    p.conditions.push_back(cameras_off);
    const auto plan = plan_episodes(p);
    ASSERT_EQ(plan.size(), 2u);
    ASSERT_EQ(plan[1].key.condition, "cameras_off");
    EnvEpisodeRunner runner(make_env_runner_shared(p, EnvConfig{}), 0);
    std::vector<std::vector<float>> first_proprio(2);
    std::vector<std::vector<double>> joint_path(2);  // every step's joint positions, rad
    std::vector<std::size_t> first_tokens(2, 0);  // valid tokens of the first 10 steps
    std::vector<EpisodeRecord> records;
    for (std::size_t c = 0; c < 2; ++c) {
      int steps = 0;
      records.push_back(runner.run_observed(plan[c], [&](const EpisodeStepView& v) {
        if (v.final) return;
        if (steps == 0) first_proprio[c] = v.obs.proprio_history.data;
        // the first frame comes with the first LiDAR sweep (no token at step 0)
        if (steps++ < 10) {
          for (float m : v.obs.token_mask.data) first_tokens[c] += m != 0.0f;
        }
        const Eigen::VectorXd& q = v.env.state().q;
        joint_path[c].insert(joint_path[c].end(), q.data(), q.data() + q.size());
      }));
    }
    const std::string name(network_kind_info(kind).name);
    EXPECT_EQ(first_proprio[0], first_proprio[1]) << name << ": the twins must start alike";
    if (kind == NetworkKind::kBlind) {
      EXPECT_EQ(joint_path[0], joint_path[1]) << "a blind policy must not notice the cameras";
      EXPECT_EQ(records[0].distance_m, records[1].distance_m);
      EXPECT_EQ(records[0].duration_s, records[1].duration_s);
    } else {
      EXPECT_GT(first_tokens[0], first_tokens[1]) << "the cameras' points must be gone";
      EXPECT_GT(first_tokens[1], 0u) << "the LiDAR still sees";
      EXPECT_NE(joint_path[0], joint_path[1]) << "UniPoint must notice the cameras";
    }
  }
}

// A policy that reads no tokens gets a rig that makes no points: no LiDAR sweep, no cloud. The
// depth CNN's episode is the same as with the points made (the images, their draws and the
// physics do not depend on them), step for step; and reading tokens from such a rig is refused.
TEST(EnvEpisodeRunner, APolicyWithoutTokensRunsNoLidarAndActsTheSame) {
  const auto dir = std::filesystem::temp_directory_path() / "unipoint_env_runner_points";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  NetworkConfig config;
  config.kind = NetworkKind::kDepthCnn;
  const auto ckpt = dir / "cnn.ckpt";
  NetworkPolicy(config, 3).save_checkpoint(ckpt, {});
  Protocol p = one_flat_episode("ckpt:" + ckpt.string());
  p.terrains = {"stairs"};
  std::vector<std::vector<double>> joint_path(2);
  std::vector<std::vector<float>> images(2);
  std::vector<std::size_t> lidar_rays(2), camera_rays(2), cloud(2);
  std::vector<EpisodeRecord> records;
  for (int points : {0, 1}) {
    EnvEpisodeRunner runner(make_env_runner_shared(p, EnvConfig{}, points == 1), 0);
    records.push_back(runner.run_observed(plan_episodes(p).front(), [&](const EpisodeStepView& v) {
      if (v.final) return;
      const Eigen::VectorXd& q = v.env.state().q;
      joint_path[points].insert(joint_path[points].end(), q.data(), q.data() + q.size());
      images[points].insert(images[points].end(), v.obs.depth.data.begin(), v.obs.depth.data.end());
      lidar_rays[points] = v.env.sensors()->ray_counts().lidar_cast;
      camera_rays[points] = v.env.sensors()->ray_counts().camera_cast;
      cloud[points] += v.env.sensors()->last_fused_cloud_B().points.size();
    }));
  }
  ASSERT_GT(joint_path[0].size(), 10u * 31);
  EXPECT_EQ(joint_path[0], joint_path[1]) << "the points must not change the CNN's episode";
  EXPECT_EQ(images[0], images[1]);
  EXPECT_EQ(records[0].distance_m, records[1].distance_m);
  EXPECT_EQ(lidar_rays[0], 0u) << "no LiDAR sweep for a policy without tokens";
  EXPECT_GT(lidar_rays[1], 10000u);
  EXPECT_EQ(cloud[0], 0u);
  EXPECT_GT(cloud[1], 1000u);
  EXPECT_EQ(camera_rays[0], camera_rays[1]) << "the images are cast either way";

  EnvConfig env;
  env.simulate_sensors = true;
  env.sensors.points = false;
  const auto shared = make_env_runner_shared(p, env);
  Env no_points(shared->robot, env, 0, 0);
  no_points.reset(shared->grid->tile(TerrainType::kStairs, 0), 1);
  Observation obs;
  obs.allocate(1, field_bit(ObsField::kTokens), 400);
  EXPECT_THROW(no_points.write_observation(field_bit(ObsField::kTokens), 0, &obs), std::logic_error);
}

}  // namespace
}  // namespace unipoint
