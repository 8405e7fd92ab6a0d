#include "engine/sensor_rig.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>

#include "engine/env.h"
#include "terrains/primitives.h"
#include "terrains/terrain_generator.h"
#include "terrains/terrain_grid.h"

namespace unipoint {
namespace {

std::shared_ptr<const RobotAsset> robot() {
  static const auto asset = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  return asset;
}

TerrainTile tile_of(TerrainType type, int level) {
  return make_terrain_tile(generate_level_tile(type, level, 7));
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

// A LiDAR moving at speed v along +x past a wall x = 3 m sees each point shifted by the motion
// between its firing and the frame's end: in the frame-end base frame, a point fired at time t
// lies at x = 3 - v t, where the true wall is at 3 - v T. Still, there is no shear.
void check_sweep(double v) {
  const Block wall[] = {make_box(3.0, 3.5, -20, 20, -5, 5)};
  const EmbreeScene scene(EmbreeDevice::shared(), mesh_from_blocks(wall, "wall"));
  SensorRigConfig cfg;
  cfg.cameras = false;
  cfg.crop_aware_casting = false;  // the wall is beyond the crop box
  cfg.jt128.range_noise_sigma_m = 0.0f;
  cfg.jt128.range_quantum_m = 0.0f;
  cfg.jt128.calibration_jitter_deg = 0.0f;
  cfg.degradation = DegradationConfig{};
  cfg.degradation.noise_sigma_m = cfg.degradation.dropout = cfg.degradation.outlier_fraction = 0.0f;
  cfg.degradation.max_frame_lag = 0;
  SensorRig rig(cfg);
  rig.reset(1, 0, 0);
  const double dt = 0.005;
  for (int k = 0; k < 10; ++k) {  // one 50 ms frame
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation().x() = v * (k + 1) * dt;  // base and sensor move together
    rig.on_substep(k * dt, (k + 1) * dt, scene, X, X, X, X);
  }
  rig.end_control_step(BoxB{});
  const auto& pts = rig.last_fused_cloud_B().points;
  ASSERT_GT(pts.size(), 10000u);
  double worst = 0, x_min = 1e9, x_max = -1e9;
  for (const Point& p : pts) {
    worst = std::max(worst, std::abs(p.p.x() - (3.0 - v * p.time_s)));
    x_min = std::min<double>(x_min, p.p.x());
    x_max = std::max<double>(x_max, p.p.x());
  }
  // the pose is sampled per 5 ms substep, so a ray sees the sensor where the substep ends
  EXPECT_LT(worst, v * dt + 1e-4) << "v = " << v;
  EXPECT_NEAR(x_max - x_min, v * 0.05, v * dt + 1e-4) << "shear across the sweep, v = " << v;
}

// Standing 1 m before a 0.45 m thin barrier: the point tokens include the plate's face, while the
// height map (1.6 x 1.0 m around the base, 0.1 m cells) records at most a thin strip of it.
TEST(SensorRig, ThinBarrierVisibleInTokensNotInTheHeightMap) {
  TerrainMesh mesh = generate_tile(params_with_difficulty(TerrainType::kBarrier, std::vector<double>{0.45}), 0);
  const auto geometry = [&](const char* name) {
    for (const NamedValue& v : mesh.meta.geometry) {
      if (v.name == name) return v.value;
    }
    throw std::runtime_error(std::string("barrier tile has no geometry value ") + name);
  };
  // the first plate's near face (terrains/README.md: the section starts with a lead of ground)
  const double face_x = geometry("obstacle_start_x") + geometry("barrier_lead");
  mesh.meta.start.x = face_x - 1.0;
  TerrainTile tile;
  tile.mesh = std::make_shared<const TerrainMesh>(mesh);
  tile.bullet = std::make_shared<const BulletTerrain>(*tile.mesh);
  tile.embree = std::make_shared<const EmbreeScene>(EmbreeDevice::shared(), *tile.mesh);
  EnvConfig cfg;
  cfg.domain_randomization = false;
  cfg.obs_noise.enabled = false;
  // the geometry alone: the map's outliers (uniform over the crop box's height) would read as
  // raised cells too
  cfg.sensors.degradation.dropout = 0.0f;
  cfg.sensors.degradation.outlier_fraction = 0.0f;
  cfg.simulate_sensors = true;
  Env env(robot(), cfg, 1, 0);
  env.reset(tile, 0, Eigen::Vector3d::Zero());
  for (int i = 0; i < 10; ++i) env.step(Eigen::VectorXd::Zero(kNumActions));
  Observation obs;
  const ObsFieldMask m = field_bit(ObsField::kTokens) | field_bit(ObsField::kTokenMask) |
                         field_bit(ObsField::kHeightMap);
  obs.allocate(1, m);
  env.write_observation(m, 0, &obs);
  const double base_x = env.state().X_WB.translation().x(), base_z = env.state().X_WB.translation().z();
  int face_tokens = 0;
  for (int t = 0; t < kNumTokens; ++t) {
    if (obs.token_mask.data[static_cast<std::size_t>(t)] == 0.0f) continue;
    const float* tok = &obs.tokens.data[static_cast<std::size_t>(4 * t)];
    // on the plate: within a voxel of its face, clearly above the ground
    if (std::abs(tok[0] - (face_x - base_x)) < 0.1 && tok[2] + base_z > 0.1) ++face_tokens;
  }
  int raised_cells = 0;
  for (float h : obs.height_map.data) raised_cells += h + base_z > 0.1;
  std::cout << "thin barrier 1 m ahead: " << face_tokens << " of 400 tokens on its face, "
            << raised_cells << " of 187 height-map cells raised\n";
  EXPECT_GE(face_tokens, 3);
  EXPECT_LE(raised_cells, 11);  // at most one row of the 17 x 11 map
}

// The ground right in front of the feet is where the next footholds are: count the returns of
// `sources` in the patch `length_m` long and 0.3 m wide ahead of each toe. Returns the counts
// per foot.
std::vector<int> returns_ahead_of_the_toes(bool self_occlusion, std::vector<PointSource> sources,
                                           double length_m = 0.3) {
  EnvConfig cfg;
  cfg.sensors.self_occlusion = self_occlusion;
  cfg.domain_randomization = false;
  cfg.obs_noise.enabled = false;
  cfg.simulate_sensors = true;
  const TerrainTile tile = tile_of(TerrainType::kStairs, 0);
  Env env(robot(), cfg, 1, 0);
  env.reset(tile, 0, Eigen::Vector3d::Zero());
  for (int i = 0; i < 3; ++i) env.step(Eigen::VectorXd::Zero(kNumActions));  // one full sweep
  std::vector<Point> frame;
  for (PointSource s : sources) {
    const std::vector<Point>* f = env.sensors()->latest_frame_B(s);
    if (f == nullptr) throw std::runtime_error("no frame of a requested sensor");
    frame.insert(frame.end(), f->begin(), f->end());
  }
  std::vector<int> counts;
  const Eigen::Isometry3d X_BW = env.state().X_WB.inverse();
  for (const FootState& foot : env.state().feet) {
    const Eigen::Vector3d sole_B = X_BW * foot.X_WF.translation();
    const double toe_x = sole_B.x() + 0.135;  // soles are 0.27 m long (robots/README.md)
    int hits = 0;
    for (const Point& p : frame) {
      if (p.p.x() > toe_x && p.p.x() < toe_x + length_m && std::abs(p.p.y() - sole_B.y()) < 0.15 &&
          std::abs(p.p.z() - sole_B.z()) < 0.03) {
        ++hits;
      }
    }
    std::cout << sources.size() << " sensor(s): returns in the " << length_m
              << " x 0.3 m ahead of the foot at y = " << sole_B.y()
              << (self_occlusion ? " (self-occlusion on): " : ": ") << hits << "\n";
    counts.push_back(hits);
  }
  return counts;
}

// The head LiDAR's dome (pitched 85 deg forward) reaches the ground just ahead of the toes; with
// the robot's own links in the way, the torso hides that ground from the head (0 returns here).
TEST(SensorRig, LidarCoversTheGroundJustAheadOfTheFeet) {
  const auto clear = returns_ahead_of_the_toes(false, {PointSource::kLidar});
  for (int hits : clear) EXPECT_GE(hits, 5);
  const auto occluded = returns_ahead_of_the_toes(true, {PointSource::kLidar});
  ASSERT_EQ(occluded.size(), clear.size());
  for (std::size_t f = 0; f < clear.size(); ++f) EXPECT_LT(occluded[f], clear[f]);
}

// What the policy gets: with self-occlusion on (training), the front D435i (pitched 60 deg down)
// covers the strip ahead of the toes that the torso hides from the LiDAR: 0.15 m from the toe,
// the next foothold. At a 50 deg pitch the camera's field began 0.3 m ahead of the base and this
// count was 0 per foot (60 over the 0.3 m patch); at 60 deg it is ~90 (robots/README.md).
TEST(SensorRig, FusedSensorsCoverTheGroundJustAheadOfTheFeet) {
  const auto fused =
      returns_ahead_of_the_toes(true, {PointSource::kLidar, PointSource::kCameraFront}, 0.15);
  for (int hits : fused) EXPECT_GE(hits, 20);
}

// The depth images a policy reads are the camera frame of the episode's lag: with a 1-frame lag
// the one before the newest, with 0 the newest (no degradation here, so frame for frame equal).
// The cameras' stereo noise makes consecutive frames of a still scene differ.
TEST(SensorRig, DepthImagesReadTheCameraLag) {
  const Block floor[] = {make_box(-10, 10, -10, 10, -0.2, 0.0)};
  const EmbreeScene scene(EmbreeDevice::shared(), mesh_from_blocks(floor, "floor"));
  SensorRigConfig cfg;
  cfg.lidar = false;
  cfg.degradation.noise_sigma_m = cfg.degradation.dropout = cfg.degradation.outlier_fraction = 0.0f;
  cfg.degradation.max_frame_lag = 1;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation().z() = 1.0;
  Eigen::Isometry3d X_WS = X_WB;
  X_WS.rotate(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitY()));  // pitched 46 deg down at the floor
  int seen_lag[2] = {0, 0};
  for (std::uint64_t episode = 0; episode < 12; ++episode) {
    SensorRig rig(cfg);
    rig.reset(1, 0, episode);
    const int lag = rig.camera_lag();
    ASSERT_TRUE(lag == 0 || lag == 1);
    ++seen_lag[lag];
    std::vector<std::vector<float>> frames;  // every front frame as the camera formed it
    const double dt = 0.005;
    for (int step = 0; step < 5; ++step) {  // 0.1 s of 0.02 s control steps: 6 frames at 60 Hz
      for (int k = 0; k < 4; ++k) {
        const double t1 = (step * 4 + k + 1) * dt;
        const bool due = rig.camera_frame_due(t1);
        rig.on_substep(t1 - dt, t1, scene, X_WB, X_WS, X_WS, X_WS);
        if (due) frames.push_back(rig.depth(0).depth_m);
      }
      rig.end_control_step(BoxB{});
      ASSERT_FALSE(frames.empty());
      const std::size_t want = frames.size() >= 2 ? frames.size() - 1 - lag : frames.size() - 1;
      EXPECT_EQ(rig.policy_depth(0).depth_m, frames[want]) << "episode " << episode << " step " << step;
      if (frames.size() >= 2 && lag == 1) {
        EXPECT_NE(rig.policy_depth(0).depth_m, frames.back());
      }
    }
    std::size_t valid = 0;
    for (float z : frames.back()) valid += z > 0.0f;
    EXPECT_GT(valid, frames.back().size() / 2) << "the camera sees the floor";
  }
  EXPECT_GT(seen_lag[0], 0);
  EXPECT_GT(seen_lag[1], 0);
}

// A protocol's camera failure reaches the depth observation: the failed front camera reads the
// maximum range everywhere, the rear one still sees the floor; the point loss of the degradation
// sweep drops its share of the image's valid pixels.
TEST(SensorRig, DegradationReachesTheDepthObservation) {
  EnvConfig cfg;
  cfg.domain_randomization = false;
  cfg.obs_noise.enabled = false;
  cfg.simulate_sensors = true;
  const TerrainTile tile = tile_of(TerrainType::kStairs, 0);
  const ObsFieldMask m = field_bit(ObsField::kDepth);
  const std::size_t per_image = static_cast<std::size_t>(kDepthHeight * kDepthWidth);
  // pixels under the maximum range per camera after 0.1 s, with degradation d
  const auto near_pixels = [&](const DegradationConfig& d) {
    Env env(robot(), cfg, 1, 0);
    env.set_degradation(d);
    env.reset(tile, 0, Eigen::Vector3d::Zero());
    for (int i = 0; i < 5; ++i) env.step(Eigen::VectorXd::Zero(kNumActions));
    Observation obs;
    obs.allocate(1, m);
    env.write_observation(m, 0, &obs);
    std::array<std::size_t, 2> near{0, 0};
    for (std::size_t c = 0; c < 2; ++c)
      for (std::size_t k = 0; k < per_image; ++k) near[c] += obs.depth.data[c * per_image + k] < kDepthMaxRange;
    return near;
  };
  DegradationConfig clean;
  clean.noise_sigma_m = clean.dropout = clean.outlier_fraction = 0.0f;
  const auto nominal = near_pixels(clean);
  EXPECT_GT(nominal[0], per_image / 2) << "the front camera, pitched down, sees the floor";
  EXPECT_GT(nominal[1], 200u) << "so does the rear one, less of it";
  DegradationConfig front_off = clean;
  front_off.camera_front_off = true;
  const auto failed = near_pixels(front_off);
  EXPECT_EQ(failed[0], 0u);
  EXPECT_EQ(failed[1], nominal[1]);
  DegradationConfig loss = clean;
  loss.dropout = 0.25f;
  const auto lossy = near_pixels(loss);
  for (std::size_t c = 0; c < 2; ++c) {
    // the same frames (the degradation moves nothing): a binomial 75 % of them survive; 4 sigma
    const double n = static_cast<double>(nominal[c]);
    EXPECT_NEAR(static_cast<double>(lossy[c]) / n, 0.75, 4.0 * std::sqrt(0.75 * 0.25 / n)) << "camera " << c;
  }
}

TEST(SensorRig, SweepShearsByTheMotionDuringTheFrame) { check_sweep(1.0); }
TEST(SensorRig, StillSensorNoShear) { check_sweep(0.0); }

}  // namespace
}  // namespace unipoint
