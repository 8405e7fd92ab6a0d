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

// Height sampling's map takes a protocol's point loss (sensors/height_map_degradation.h) but
// has no camera to lose: under 25 % loss its map loses ~6x the nominal 4 % of its samples and
// the episode goes another way; with the cameras off it is its nominal twin step for step.
TEST(EnvEpisodeRunner, HeightSamplingLosesSamplesUnderPointLossAndNothingWithTheCamerasOff) {
  const auto dir = std::filesystem::temp_directory_path() / "unipoint_env_runner_height_loss";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  NetworkConfig config;
  config.kind = NetworkKind::kHeightSampling;
  const auto ckpt = dir / "height.ckpt";
  NetworkPolicy(config, 3).save_checkpoint(ckpt, {});
  Protocol p = one_flat_episode("ckpt:" + ckpt.string());
  p.terrains = {"stairs"};
  EvalCondition loss;
  loss.name = "point_loss_25";
  loss.degradation.dropout = 0.25f;
  loss.degradation_set = true;
  EvalCondition cameras_off;
  cameras_off.name = "cameras_off";
  cameras_off.degradation.camera_front_off = cameras_off.degradation.camera_rear_off = true;
  cameras_off.degradation_set = true;
  p.conditions.push_back(loss);
  p.conditions.push_back(cameras_off);
  const auto plan = plan_episodes(p);
  ASSERT_EQ(plan.size(), 3u);
  EnvEpisodeRunner runner(make_env_runner_shared(p, EnvConfig{}), 0);
  std::vector<std::size_t> lost(3, 0), samples(3, 0);  // cells reading -4 m over the first 10 steps
  std::vector<std::vector<double>> joint_path(3);
  for (std::size_t c = 0; c < 3; ++c) {
    int steps = 0;
    runner.run_observed(plan[c], [&](const EpisodeStepView& v) {
      if (v.final) return;
      if (steps++ < 10) {
        for (float h : v.obs.height_map.data) lost[c] += h == -4.0f;
        samples[c] += v.obs.height_map.data.size();
      }
      const Eigen::VectorXd& q = v.env.state().q;
      joint_path[c].insert(joint_path[c].end(), q.data(), q.data() + q.size());
    });
  }
  std::cerr << "height map samples lost in 10 steps: nominal " << lost[0] << ", 25 % loss " << lost[1]
            << ", cameras off " << lost[2] << " of " << samples[0] << "\n";
  ASSERT_EQ(samples[0], 1870u);  // 10 maps of 17 x 11
  // binomial(1870, 0.04): 75 +- 8; (1870, 0.25): 468 +- 19
  EXPECT_GT(lost[0], 40u);
  EXPECT_LT(lost[0], 115u);
  EXPECT_GT(lost[1], 400u);
  EXPECT_LT(lost[1], 540u);
  EXPECT_EQ(lost[2], lost[0]);
  EXPECT_NE(joint_path[1], joint_path[0]) << "the lost samples must reach the policy";
  EXPECT_EQ(joint_path[2], joint_path[0]) << "a camera failure must not reach the map";
}

// A policy gets a rig that makes only what it reads: the depth CNN no points (no LiDAR sweep, no
// cloud), a blind policy in a bench with sensors nothing at all. Its episode is the same as with
// everything made (no stream and nothing of the physics depends on them), step for step; and
// reading what a rig does not make is refused.
TEST(EnvEpisodeRunner, APolicyGetsOnlyTheSensorOutputsItReadsAndActsTheSame) {
  const auto dir = std::filesystem::temp_directory_path() / "unipoint_env_runner_outputs";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  EnvConfig with_sensors;
  with_sensors.simulate_sensors = true;  // as in a bench beside a perceptive method
  for (NetworkKind kind : {NetworkKind::kDepthCnn, NetworkKind::kBlind}) {
    const std::string name(network_kind_info(kind).name);
    NetworkConfig config;
    config.kind = kind;
    const auto ckpt = dir / (name + ".ckpt");
    NetworkPolicy(config, 3).save_checkpoint(ckpt, {});
    Protocol p = one_flat_episode("ckpt:" + ckpt.string());
    p.terrains = {"stairs"};
    std::vector<std::vector<double>> joint_path(2);
    std::vector<std::vector<float>> images(2);
    std::vector<std::size_t> lidar_rays(2), camera_rays(2), cloud(2);
    std::vector<EpisodeRecord> records;
    for (int every : {0, 1}) {  // 1: points for every policy, as `unipoint render` overlays ask
      EnvEpisodeRunner runner(make_env_runner_shared(p, with_sensors, every == 1), 0);
      records.push_back(runner.run_observed(plan_episodes(p).front(), [&](const EpisodeStepView& v) {
        if (v.final) return;
        const Eigen::VectorXd& q = v.env.state().q;
        joint_path[every].insert(joint_path[every].end(), q.data(), q.data() + q.size());
        images[every].insert(images[every].end(), v.obs.depth.data.begin(), v.obs.depth.data.end());
        lidar_rays[every] = v.env.sensors()->ray_counts().lidar_cast;
        camera_rays[every] = v.env.sensors()->ray_counts().camera_cast;
        cloud[every] += v.env.sensors()->last_fused_cloud_B().points.size();
      }));
    }
    ASSERT_GT(joint_path[0].size(), 10u * 31) << name;
    EXPECT_EQ(joint_path[0], joint_path[1]) << name << ": the outputs must not change the episode";
    EXPECT_EQ(images[0], images[1]) << name;
    EXPECT_EQ(records[0].distance_m, records[1].distance_m) << name;
    EXPECT_EQ(lidar_rays[0], 0u) << name << ": no LiDAR sweep for a policy without tokens";
    EXPECT_GT(lidar_rays[1], 10000u) << name;
    EXPECT_EQ(cloud[0], 0u) << name;
    EXPECT_GT(cloud[1], 1000u) << name;
    if (kind == NetworkKind::kDepthCnn) {
      EXPECT_EQ(camera_rays[0], camera_rays[1]) << "the images are cast either way";
      EXPECT_GT(images[0].size(), 0u);
    } else {
      EXPECT_EQ(camera_rays[0], 0u) << "a blind policy's cameras cast nothing";
      EXPECT_GT(camera_rays[1], 10000u);
    }
  }

  EnvConfig env = with_sensors;
  env.sensors.points = env.sensors.images = false;
  const auto shared = make_env_runner_shared(one_flat_episode("blind"), env);
  Env blind(shared->robot, env, 0, 0);
  blind.reset(shared->grid->tile(TerrainType::kSlope, 0), 1);
  for (ObsField f : {ObsField::kTokens, ObsField::kDepth}) {
    Observation obs;
    obs.allocate(1, field_bit(f), 400);
    EXPECT_THROW(blind.write_observation(field_bit(f), 0, &obs), std::logic_error);
  }
}

}  // namespace
}  // namespace unipoint
