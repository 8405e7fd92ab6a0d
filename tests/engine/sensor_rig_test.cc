#include "engine/sensor_rig.h"

#include <gtest/gtest.h>

#include "engine/env.h"
#include "terrains/primitives.h"
#include "terrains/terrain_generator.h"

namespace unipoint {
namespace {

std::shared_ptr<const RobotAsset> robot() {
  static const auto asset = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  return asset;
}

TerrainTile tile_of(TerrainType type, int level) {
  TerrainTile t;
  t.mesh = std::make_shared<const TerrainMesh>(generate_level_tile(type, level, 7));
  t.bullet = std::make_shared<const BulletTerrain>(*t.mesh);
  t.embree = std::make_shared<const EmbreeScene>(EmbreeDevice::shared(), *t.mesh);
  return t;
}

TEST(SensorRig, StandingRobotSeesTheFloorAsTokens) {
  EnvConfig cfg;
  cfg.domain_randomization = false;
  cfg.obs_noise.enabled = false;
  cfg.simulate_sensors = true;
  cfg.sensors.degradation.noise_sigma_m = 0.0f;
  cfg.sensors.degradation.dropout = 0.0f;
  cfg.sensors.degradation.outlier_fraction = 0.0f;
  const TerrainTile tile = tile_of(TerrainType::kStairs, 0);
  Env env(robot(), cfg, 1, 0);
  env.reset(tile, 0, Eigen::Vector3d::Zero());
  for (int i = 0; i < 10; ++i) env.step(Eigen::VectorXd::Zero(kNumActions));  // 0.2 s: 4 LiDAR frames
  Observation obs;
  const ObsFieldMask m = field_bit(ObsField::kTokens) | field_bit(ObsField::kTokenMask) |
                         field_bit(ObsField::kDepth);
  obs.allocate(1, m);
  env.write_observation(m, 0, &obs);
  int valid = 0, on_floor = 0;
  const double base_z = env.state().X_WB.translation().z();
  for (int t = 0; t < kNumTokens; ++t) {
    if (obs.token_mask.data[static_cast<std::size_t>(t)] == 0.0f) continue;
    ++valid;
    // the start area is flat ground at z = 0: tokens of it sit base_z below the base (a voxel
    // mean lies within half a voxel of the surface); the first step up is 1.5 m ahead
    const float z = obs.tokens.data[static_cast<std::size_t>(4 * t + 2)];
    const float x = obs.tokens.data[static_cast<std::size_t>(4 * t)];
    if (x < 1.2f && std::abs(z + base_z) < 0.06) ++on_floor;
  }
  EXPECT_EQ(valid, kNumTokens) << "5 frames x 80 voxels after 0.2 s";
  EXPECT_GT(on_floor, valid / 2);
  // LiDAR and both cameras contributed
  int sources[3] = {0, 0, 0};
  for (const Point& p : env.sensors()->last_fused_cloud_B().points) ++sources[static_cast<int>(p.source)];
  EXPECT_GT(sources[0], 1000);
  EXPECT_GT(sources[1], 500);
  EXPECT_GT(sources[2], 500);
  // depth images: the front camera, pitched down at the flat floor, reads ranges under 3 m
  int near = 0;
  for (int k = 0; k < kDepthHeight * kDepthWidth; ++k) near += obs.depth.data[static_cast<std::size_t>(k)] < 2.9f;
  EXPECT_GT(near, kDepthHeight * kDepthWidth / 2);
}

TEST(SensorRig, FailedLidarRemovesExactlyItsPoints) {
  EnvConfig cfg;
  cfg.domain_randomization = false;
  cfg.simulate_sensors = true;
  const TerrainTile tile = tile_of(TerrainType::kPlatform, 3);
  Env env(robot(), cfg, 1, 0);
  DegradationConfig covered;
  covered.lidar_off = true;  // the occlusion test: LiDAR fully covered
  env.set_degradation(covered);
  env.reset(tile, 0, Eigen::Vector3d::Zero());
  for (int i = 0; i < 5; ++i) env.step(Eigen::VectorXd::Zero(kNumActions));
  int lidar = 0, cameras = 0;
  for (const Point& p : env.sensors()->last_fused_cloud_B().points) {
    (p.source == PointSource::kLidar ? lidar : cameras)++;
  }
  EXPECT_EQ(lidar, 0);
  EXPECT_GT(cameras, 1000);
}

}  // namespace
}  // namespace unipoint
