// The occlusion protocol (benchmarks/protocols/occlusion.yaml) covers the LiDAR the way the
// benchmark runs it: the condition's degradation set on an Env with the simulated sensors, on the
// protocol's own tiles. No LiDAR point may reach the token set; the cameras' points still must.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "benchmarks/env_runner.h"
#include "benchmarks/protocol.h"
#include "engine/env.h"

namespace unipoint {
namespace {

std::shared_ptr<const RobotAsset> robot() {
  static const auto asset = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  return asset;
}

struct Seen {
  std::size_t lidar_points = 0, camera_points = 0;
  std::size_t newest_tokens = 0;      // valid tokens of the newest frame, over all steps
  std::size_t unexplained_tokens = 0;  // of those: no camera point in reach of its voxel
};

// A token is a voxel mean; it can only come from camera points if some camera point of the same
// fused cloud lies within one voxel edge of it on every axis.
bool near_a_camera_point(const float* t, const PointCloud& cloud_B, float voxel_m) {
  return std::any_of(cloud_B.points.begin(), cloud_B.points.end(), [&](const Point& p) {
    return p.source != PointSource::kLidar && std::abs(p.p.x() - t[0]) <= voxel_m &&
           std::abs(p.p.y() - t[1]) <= voxel_m && std::abs(p.p.z() - t[2]) <= voxel_m;
  });
}

Seen run_condition(const Protocol& p, const EvalCondition& c, const TerrainTile& tile) {
  EnvConfig cfg;
  cfg.simulate_sensors = true;
  cfg.end_at_goal = true;
  Env env(robot(), cfg, p.run_seed, 0);
  // as EnvEpisodeRunner::run does
  env.set_degradation(c.degradation_set ? c.degradation : cfg.sensors.degradation);
  env.reset(tile, 11, Eigen::Vector3d(p.command_vx_mps, 0, 0));
  const ObsFieldMask m = field_bit(ObsField::kTokens) | field_bit(ObsField::kTokenMask);
  Observation obs;
  obs.allocate(1, m);
  const float voxel_m = cfg.sensors.pipeline.voxel_m;
  Seen seen;
  const Eigen::VectorXd stand = Eigen::VectorXd::Zero(kNumActions);
  for (int step = 0; step < 12; ++step) {
    if (env.step(stand).done()) break;
    const PointCloud& cloud = env.sensors()->last_fused_cloud_B();
    for (const Point& q : cloud.points) {
      (q.source == PointSource::kLidar ? seen.lidar_points : seen.camera_points) += 1;
    }
    env.write_observation(m, 0, &obs);
    const int n = obs.num_tokens();
    for (int i = 0; i < n; ++i) {
      const float* t = obs.tokens.data.data() + 4 * static_cast<std::size_t>(i);
      // channel 3 is the frame code: 1 for the newest frame, the one made from this cloud
      if (obs.token_mask.data[static_cast<std::size_t>(i)] < 0.5f || t[3] < 0.999f) continue;
      ++seen.newest_tokens;
      if (!near_a_camera_point(t, cloud, voxel_m)) ++seen.unexplained_tokens;
    }
  }
  return seen;
}

TEST(OcclusionProtocol, NoLidarPointReachesTheTokensWhileTheCamerasDo) {
  const Protocol p = load_protocol("occlusion");
  const auto covered = std::find_if(p.conditions.begin(), p.conditions.end(),
                                    [](const EvalCondition& c) { return c.name == "lidar_covered"; });
  const auto nominal = std::find_if(p.conditions.begin(), p.conditions.end(),
                                    [](const EvalCondition& c) { return c.name == "nominal"; });
  ASSERT_NE(covered, p.conditions.end());
  ASSERT_NE(nominal, p.conditions.end());
  ASSERT_TRUE(covered->degradation_set);
  EXPECT_TRUE(covered->degradation.lidar_off);
  EXPECT_FALSE(covered->degradation.camera_front_off || covered->degradation.camera_rear_off);
  ASSERT_EQ(p.settings.size(), 2u);
  for (const ExactSetting& s : p.settings) {
    SCOPED_TRACE(s.name);
    const TerrainTile tile = make_setting_terrain_tile(s, p.run_seed);
    const Seen off = run_condition(p, *covered, tile);
    EXPECT_EQ(off.lidar_points, 0u) << "a covered LiDAR gives no point, outliers included";
    EXPECT_GT(off.camera_points, 1000u) << "the depth cameras still see the terrain";
    EXPECT_GT(off.newest_tokens, 100u) << "camera points reach the token set";
    EXPECT_EQ(off.unexplained_tokens, 0u) << "every token comes from camera points";
    // the check can fail: with the LiDAR on, some tokens come from LiDAR points alone
    const Seen on = run_condition(p, *nominal, tile);
    EXPECT_GT(on.lidar_points, 1000u);
    EXPECT_GT(on.unexplained_tokens, 0u);
  }
}

}  // namespace
}  // namespace unipoint
