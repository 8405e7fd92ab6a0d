// How the sensor rig casts: analytic ranges on a plane, a box and a thin plate; crop-aware casting
// gives the same cropped points and tokens as full casting with a fraction of the rays; with
// self-occlusion in an Env the robot's own points never appear, a failed modality removes exactly
// its own points, and rollouts stay identical for any thread count.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "engine/env.h"
#include "engine/sensor_rig.h"
#include "engine/vec_env.h"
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

// first entry of a ray into an axis-aligned box, or inf
float slab_entry(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& lo,
                 const Eigen::Vector3f& hi) {
  float t0 = 0.0f, t1 = 1e9f;
  for (int a = 0; a < 3; ++a) {
    const float ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t0 <= t1 ? t0 : std::numeric_limits<float>::infinity();
}

SensorRigConfig noise_free_rig() {
  SensorRigConfig cfg;
  cfg.crop_aware_casting = false;  // every ray in full (the analytic checks reach beyond the box)
  cfg.jt128.range_noise_sigma_m = 0.0f;
  cfg.jt128.range_quantum_m = 0.0f;
  cfg.jt128.calibration_jitter_deg = 0.0f;
  cfg.d435i.noise = false;
  cfg.degradation.noise_sigma_m = cfg.degradation.dropout = cfg.degradation.outlier_fraction = 0.0f;
  cfg.degradation.max_frame_lag = 0;
  return cfg;
}

// One LiDAR sweep and camera frame from fixed poses at the box scene; every point's range equals
// the analytic first entry into one of the boxes within 1 mm.
void check_analytic(const std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>>& boxes,
                    const Eigen::Isometry3d& X_WS, const char* what) {
  std::vector<Block> blocks;
  for (const auto& [lo, hi] : boxes) {
    Block b = make_box(lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
    b.bottom_face = true;
    blocks.push_back(b);
  }
  const EmbreeScene scene(EmbreeDevice::shared(), mesh_from_blocks(blocks, what));
  SensorRig rig(noise_free_rig());
  rig.reset(1, 0, 0);
  const Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // points come back in W
  for (int k = 0; k < 10; ++k) rig.on_substep(k * 0.005, (k + 1) * 0.005, scene, X_WB, X_WS, X_WS, X_WS);
  const Eigen::Vector3f o = X_WS.translation().cast<float>();
  for (PointSource source : {PointSource::kLidar, PointSource::kCameraFront}) {
    const std::vector<Point>* frame = rig.latest_frame_B(source);
    ASSERT_NE(frame, nullptr);
    ASSERT_GT(frame->size(), 100u) << what;
    double worst = 0.0;
    for (const Point& p : *frame) {
      const float r = (p.p - o).norm();
      const Eigen::Vector3f d = (p.p - o) / r;
      float expected = std::numeric_limits<float>::infinity();
      for (const auto& [lo, hi] : boxes) expected = std::min(expected, slab_entry(o, d, lo, hi));
      worst = std::max(worst, static_cast<double>(std::abs(r - expected)));
    }
    std::cout << what << ", source " << static_cast<int>(source) << ": " << frame->size()
              << " points, worst range error " << worst * 1e3 << " mm\n";
    EXPECT_LT(worst, 1e-3) << what;
  }
}

TEST(SensorRigCasting, RangesOnAPlaneABoxAndAThinPlateAreAnalytic) {
  // looking down from 1.2 m (sensor z, the LiDAR's spin axis, points down; cameras look down)
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();
  down.translation() = Eigen::Vector3d(0, 0, 1.2);
  down.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));  // camera x axis down
  check_analytic({{Eigen::Vector3f(-40, -40, -1), Eigen::Vector3f(40, 40, 0)}}, down, "plane");
  // a 1 x 2 x 2 m box 1.5 m ahead, level
  Eigen::Isometry3d ahead = Eigen::Isometry3d::Identity();
  ahead.translation() = Eigen::Vector3d(0, 0, 1.0);
  check_analytic({{Eigen::Vector3f(1.5f, -1, 0), Eigen::Vector3f(2.5f, 1, 2)}}, ahead, "box");
  // a 1 cm thin plate 1.0 m ahead, seen from the side, plus the floor
  check_analytic({{Eigen::Vector3f(1.0f, -2, 0), Eigen::Vector3f(1.01f, 2, 0.45f)},
                  {Eigen::Vector3f(-40, -40, -1), Eigen::Vector3f(40, 40, 0)}},
                 ahead, "thin plate");
}

EnvConfig quiet_sensor_env(bool crop_aware, bool self_occlusion) {
  EnvConfig cfg;
  cfg.simulate_sensors = true;
  cfg.sensors = noise_free_rig();
  cfg.sensors.degradation.max_frame_lag = 1;  // the lag draw is the same in both modes
  cfg.sensors.crop_aware_casting = crop_aware;
  cfg.sensors.self_occlusion = self_occlusion;
  return cfg;
}

// actions that swing the waist (the head moves against the base during sweeps) and the arms
Eigen::VectorXd swinging_action(int step) {
  const double t = step * 0.02;
  Eigen::VectorXd a = Eigen::VectorXd::Zero(kNumActions);
  a(12) = 1.6 * std::sin(2 * M_PI * 1.3 * t);  // waist yaw, up to 0.4 rad
  a(14) = 0.8 * std::sin(2 * M_PI * 0.9 * t);  // waist pitch
  a(15) = -4.0 * std::sin(2 * M_PI * 0.7 * t);  // left shoulder pitch: the arm swings forward
  return a;
}

std::vector<Point> cropped(const PointCloud& cloud_B, const BoxB& crop_B) {
  std::vector<Point> out;
  for (const Point& p : cloud_B.points) {
    if (crop_B.contains(p.p)) out.push_back(p);
  }
  return out;
}

TEST(SensorRigCasting, CropAwareCastingGivesTheSameCroppedPointsWithFarFewerRays) {
  SensorRig::RayCounts total{};
  for (const auto& [type, level] : {std::pair{TerrainType::kStairs, 6}, {TerrainType::kGap, 5},
                                    {TerrainType::kBarrier, 4}}) {
    const TerrainTile tile = tile_of(type, level);
    Env full(robot(), quiet_sensor_env(false, true), 3, 0);
    Env aware(robot(), quiet_sensor_env(true, true), 3, 0);
    full.reset(tile, 0, Eigen::Vector3d(0.8, 0, 0));
    aware.reset(tile, 0, Eigen::Vector3d(0.8, 0, 0));
    const ObsFieldMask m = field_bit(ObsField::kTokens) | field_bit(ObsField::kTokenMask);
    Observation a, b;
    a.allocate(1, m);
    b.allocate(1, m);
    const BoxB crop_B = full.config().sensors.pipeline.crop_B;
    int compared = 0;
    for (int s = 0; s < 30; ++s) {
      const auto ra = full.step(swinging_action(s));
      const auto rb = aware.step(swinging_action(s));
      const auto pa = cropped(full.sensors()->last_fused_cloud_B(), crop_B);
      const auto pb = cropped(aware.sensors()->last_fused_cloud_B(), crop_B);
      ASSERT_EQ(pa.size(), pb.size()) << terrain_type_name(type) << " step " << s;
      for (std::size_t i = 0; i < pa.size(); ++i) {
        ASSERT_EQ(pa[i].p, pb[i].p) << terrain_type_name(type) << " step " << s << " point " << i;
        ASSERT_EQ(pa[i].source, pb[i].source);
      }
      full.write_observation(m, 0, &a);
      aware.write_observation(m, 0, &b);
      ASSERT_EQ(a.tokens.data, b.tokens.data) << "step " << s;
      ASSERT_EQ(a.token_mask.data, b.token_mask.data) << "step " << s;
      compared += static_cast<int>(pa.size());
      if (ra.done() || rb.done()) break;
    }
    EXPECT_GT(compared, 10000) << terrain_type_name(type);
    const auto& cf = full.sensors()->ray_counts();
    const auto& ca = aware.sensors()->ray_counts();
    EXPECT_EQ(cf.lidar_pattern, ca.lidar_pattern);
    EXPECT_EQ(cf.lidar_cast, cf.lidar_pattern);
    total.lidar_pattern += ca.lidar_pattern;
    total.lidar_cast += ca.lidar_cast;
    total.camera_pattern += ca.camera_pattern;
    total.camera_cast += ca.camera_cast;
  }
  const double lidar_ratio = double(total.lidar_pattern) / double(total.lidar_cast);
  std::cout << "crop-aware: LiDAR " << total.lidar_cast << " of " << total.lidar_pattern
            << " rays cast (" << lidar_ratio << "x fewer); cameras " << total.camera_cast << " of "
            << total.camera_pattern << " (clipped, not skipped)\n";
  // the dome is pitched forward over the box: about half its rays can reach the box (the
  // others look up or far ahead), so the saving is mostly in the shortened rays
  EXPECT_GT(lidar_ratio, 1.5);
}

// The environment that training and evaluation run: the env section of
// policies/configs/unified.yaml over the defaults (the paper's degradation, LiDAR range noise,
// calibration jitter, stereo noise, frame lag, domain randomization, self-occlusion).
EnvConfig recipe_env() {
  const ConfigNode file = ConfigNode::load_file(std::filesystem::path(UNIPOINT_SOURCE_DIR) /
                                                "policies/configs/unified.yaml");
  EnvConfig cfg = read_env_config(*file.find("env"));
  cfg.simulate_sensors = true;  // as for every policy that reads tokens or depth images
  return cfg;
}

TEST(SensorRigCasting, CropAwareCastingIsTheDefaultOfTrainingAndEvaluation) {
  EXPECT_TRUE(EnvConfig{}.sensors.crop_aware_casting);
  EXPECT_TRUE(recipe_env().sensors.crop_aware_casting);
  EXPECT_TRUE(recipe_env().sensors.self_occlusion);
  const EnvConfig off = read_env_config(ConfigNode::parse("sensors:\n  crop_aware_casting: false\n", "e.yaml"));
  EXPECT_FALSE(off.sensors.crop_aware_casting);
}

// The points the degradation acts on: those in reach of the crop box (sensors/degradation.h).
std::vector<Point> in_reach(const PointCloud& cloud_B, const EnvConfig& cfg) {
  std::vector<Point> out;
  for (const Point& p : cloud_B.points) {
    if (cfg.sensors.degradation.in_reach(cfg.sensors.pipeline.crop_B, p.p)) out.push_back(p);
  }
  return out;
}

// With everything the training setting switches on (noise of every kind, dropout, outliers,
// lag, randomization, self-occlusion), crop-aware casting gives full casting's points in reach of
// the crop box, its outliers, tokens and depth images, bit for bit, while the waist and arms swing.
TEST(SensorRigCasting, InTheTrainingSettingCropAwareEqualsFullCastingBitForBit) {
  SensorRig::RayCounts total{};
  for (const auto& [type, level] : {std::pair{TerrainType::kStairs, 6}, {TerrainType::kDiscrete, 5},
                                    {TerrainType::kBarrier, 4}}) {
    const TerrainTile tile = tile_of(type, level);
    EnvConfig fc = recipe_env(), ac = recipe_env();
    fc.sensors.crop_aware_casting = false;
    ASSERT_TRUE(ac.sensors.crop_aware_casting);
    ASSERT_GT(ac.sensors.degradation.outlier_fraction, 0.0f);
    ASSERT_GT(ac.sensors.jt128.range_noise_sigma_m, 0.0f);
    Env full(robot(), fc, 3, 1);
    Env aware(robot(), ac, 3, 1);
    full.reset(tile, 2, Eigen::Vector3d(0.8, 0, 0));
    aware.reset(tile, 2, Eigen::Vector3d(0.8, 0, 0));
    const ObsFieldMask m = field_bit(ObsField::kTokens) | field_bit(ObsField::kTokenMask) |
                           field_bit(ObsField::kDepth);
    Observation a, b;
    a.allocate(1, m);
    b.allocate(1, m);
    std::size_t compared = 0, outliers = 0, far = 0;
    for (int s = 0; s < 40; ++s) {
      const auto ra = full.step(swinging_action(s));
      const auto rb = aware.step(swinging_action(s));
      const PointCloud& ca = full.sensors()->last_fused_cloud_B();
      const PointCloud& cb = aware.sensors()->last_fused_cloud_B();
      const auto pa = in_reach(ca, fc), pb = in_reach(cb, ac);
      ASSERT_EQ(pa.size(), pb.size()) << terrain_type_name(type) << " step " << s;
      for (std::size_t i = 0; i < pa.size(); ++i) {
        ASSERT_EQ(pa[i].p, pb[i].p) << terrain_type_name(type) << " step " << s << " point " << i;
        ASSERT_EQ(pa[i].source, pb[i].source);
        ASSERT_EQ(pa[i].time_s, pb[i].time_s);
      }
      ASSERT_EQ(full.sensors()->last_outlier_count(), aware.sensors()->last_outlier_count());
      full.write_observation(m, 0, &a);
      aware.write_observation(m, 0, &b);
      ASSERT_EQ(a.tokens.data, b.tokens.data) << "step " << s;
      ASSERT_EQ(a.token_mask.data, b.token_mask.data) << "step " << s;
      ASSERT_EQ(a.depth.data, b.depth.data) << "step " << s;
      compared += pa.size();
      outliers += aware.sensors()->last_outlier_count();
      far += ca.size() - pa.size();
      if (ra.done() || rb.done()) break;
    }
    std::cout << terrain_type_name(type) << ": " << compared << " points in reach equal, "
              << outliers << " outliers, " << far << " full-casting points out of reach\n";
    EXPECT_GT(compared, 20000u) << terrain_type_name(type);
    EXPECT_GT(outliers, 500u);
    EXPECT_GT(far, compared / 10) << "full casting also returned the points beyond the box";
    const auto& cf = full.sensors()->ray_counts();
    const auto& ca = aware.sensors()->ray_counts();
    EXPECT_EQ(cf.lidar_cast, cf.lidar_pattern);
    EXPECT_EQ(ca.camera_cast, cf.camera_cast) << "camera rays are all cast in both modes";
    total.lidar_pattern += ca.lidar_pattern;
    total.lidar_cast += ca.lidar_cast;
  }
  const double lidar_ratio = double(total.lidar_pattern) / double(total.lidar_cast);
  std::cout << "training setting, swinging: LiDAR " << total.lidar_cast << " of "
            << total.lidar_pattern << " rays cast (" << lidar_ratio << "x fewer)\n";
  EXPECT_GT(lidar_ratio, 1.5);
}

// "4% outliers": 4 per 100 points of the source in the crop box, in either casting mode, measured
// over many frames against the configured fraction (each frame rounds to whole outliers).
TEST(SensorRigCasting, OutlierRateIsPerPointInTheCropBoxInBothCastingModes) {
  double rate[2][3] = {};
  for (const bool crop_aware : {false, true}) {
    std::size_t in_box[3] = {}, out[3] = {};
    int frames = 0;
    EnvConfig cfg = recipe_env();
    cfg.sensors.crop_aware_casting = crop_aware;
    cfg.sensors.degradation.outlier_fraction = 0.07f;  // not the default: the rate follows the setting
    const BoxB& crop = cfg.sensors.pipeline.crop_B;
    for (const auto& [type, level] : {std::pair{TerrainType::kStairs, 6}, {TerrainType::kGap, 3}}) {
      const TerrainTile tile = tile_of(type, level);
      Env env(robot(), cfg, 9, 0);
      env.reset(tile, 0, Eigen::Vector3d(0.5, 0, 0));
      for (int s = 0; s < 40; ++s) {
        const bool done = env.step(swinging_action(s)).done();
        const auto& pts = env.sensors()->last_fused_cloud_B().points;
        const std::size_t k = env.sensors()->last_outlier_count();
        std::size_t frame_in[3] = {}, frame_out[3] = {};
        for (std::size_t i = 0; i < pts.size(); ++i) {
          const auto src = static_cast<std::size_t>(pts[i].source);
          ASSERT_LT(src, 3u);
          if (i >= pts.size() - k) {
            ASSERT_TRUE(crop.contains(pts[i].p)) << "an outlier outside the crop box";
            ++frame_out[src];
          } else if (crop.contains(pts[i].p)) {
            ++frame_in[src];
          }
        }
        for (std::size_t src = 0; src < 3; ++src) {
          // per frame: the configured fraction of the in-box points, rounded
          EXPECT_LE(std::abs(double(frame_out[src]) - cfg.sensors.degradation.outlier_fraction * double(frame_in[src])), 0.5 + 1e-3)
              << "source " << src << " step " << s << (crop_aware ? " crop-aware" : " full");
          in_box[src] += frame_in[src];
          out[src] += frame_out[src];
        }
        ++frames;
        if (done) break;
      }
    }
    for (std::size_t src = 0; src < 3; ++src) {
      ASSERT_GT(in_box[src], 10000u) << "source " << src;
      rate[crop_aware][src] = double(out[src]) / double(in_box[src]);
      std::cout << (crop_aware ? "crop-aware" : "full") << " casting, source " << src << ": "
                << out[src] << " outliers per " << in_box[src] << " points in the box over "
                << frames << " frames = " << rate[crop_aware][src] << "\n";
      EXPECT_NEAR(rate[crop_aware][src], cfg.sensors.degradation.outlier_fraction, 0.001);
    }
  }
  for (std::size_t src = 0; src < 3; ++src) EXPECT_NEAR(rate[0][src], rate[1][src], 0.001);
}

TEST(SensorRigCasting, WithSelfOcclusionAFailedModalityRemovesExactlyItsOwnPoints) {
  const TerrainTile tile = tile_of(TerrainType::kPlatform, 3);
  const auto camera_points = [&](bool lidar_off, std::size_t* lidar_points) {
    EnvConfig cfg = quiet_sensor_env(false, true);
    cfg.sensors.degradation.lidar_off = lidar_off;
    Env env(robot(), cfg, 1, 0);
    env.reset(tile, 0, Eigen::Vector3d::Zero());
    for (int i = 0; i < 8; ++i) env.step(swinging_action(i));
    std::vector<Point> cams;
    *lidar_points = 0;
    for (const Point& p : env.sensors()->last_fused_cloud_B().points) {
      if (p.source == PointSource::kLidar) ++*lidar_points;
      else cams.push_back(p);
    }
    EXPECT_GT(env.sensors()->ray_counts().on_robot, 0u) << "the robot is in view";
    return cams;
  };
  std::size_t lidar_on = 0, lidar_off = 0;
  const auto with = camera_points(false, &lidar_on);
  const auto without = camera_points(true, &lidar_off);
  EXPECT_GT(lidar_on, 1000u);
  EXPECT_EQ(lidar_off, 0u);
  ASSERT_EQ(with.size(), without.size());
  ASSERT_GT(with.size(), 1000u);
  for (std::size_t i = 0; i < with.size(); ++i) {
    ASSERT_EQ(with[i].p, without[i].p) << i;
    ASSERT_EQ(with[i].source, without[i].source) << i;
  }
}

std::vector<float> rollout_tokens(int threads) {
  static const auto grid = std::make_shared<const TerrainGrid>(TerrainGridOptions{});
  VecEnvConfig cfg;
  cfg.num_envs = 2;
  cfg.threads = threads;
  cfg.run_seed = 5;
  cfg.env.simulate_sensors = true;
  cfg.env.sensors.self_occlusion = true;
  cfg.env.sensors.crop_aware_casting = true;
  cfg.fields = field_bit(ObsField::kTokens) | field_bit(ObsField::kTokenMask);
  VecEnv venv(robot(), grid, cfg);
  venv.reset_all();
  std::vector<float> actions(2 * kNumActions), out;
  Observation obs;
  for (int s = 0; s < 12; ++s) {
    for (int e = 0; e < 2; ++e) {
      const Eigen::VectorXd a = swinging_action(s + 7 * e);
      for (int j = 0; j < kNumActions; ++j) actions[static_cast<std::size_t>(e * kNumActions + j)] = static_cast<float>(a(j));
    }
    venv.step(actions);
    venv.write_observations(&obs);
    out.insert(out.end(), obs.tokens.data.begin(), obs.tokens.data.end());
  }
  return out;
}

TEST(SensorRigCasting, SelfOcclusionAndCropAwareRolloutsAreIdenticalOnOneAndTwoThreads) {
  const auto a = rollout_tokens(1), b = rollout_tokens(2);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace unipoint
