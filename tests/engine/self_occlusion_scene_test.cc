// Self-occlusion: the robot's links as ray-cast geometry. A LiDAR ray toward the robot's own
// raised arm stops on the arm and gives no point; points on the robot are never returned; the
// links follow the body poses.

#include "engine/self_occlusion_scene.h"

#include <gtest/gtest.h>

#include <iostream>
#include <set>

#include "engine/env.h"
#include "engine/sensor_rig.h"
#include "terrains/primitives.h"

namespace unipoint {
namespace {

std::shared_ptr<const RobotAsset> robot() {
  static const auto asset = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  return asset;
}

std::shared_ptr<const EmbreeScene> ground() {
  const Block plate = make_plate(-20, 20, -20, 20, 0.0);
  return std::make_shared<const EmbreeScene>(EmbreeDevice::shared(),
                                             mesh_from_blocks(std::span(&plate, 1), "ground"));
}

int body_named(const RobotModel& m, const std::string& name) {
  for (std::size_t b = 0; b < m.bodies().size(); ++b) {
    if (m.bodies()[b].name == name) return static_cast<int>(b);
  }
  throw std::runtime_error("no body " + name);
}

// The robot standing upright on z = 0 with its left arm raised forward (shoulder pitch -1.3 rad),
// in front of the head's LiDAR.
std::vector<Eigen::Isometry3d> arm_forward_pose() {
  const RobotModel& m = *robot()->model;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.num_dofs());
  q(m.dof_of("left_shoulder_pitch_joint", "test")) = -1.3;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation().z() = 1.0;
  auto X = m.forward_kinematics(q, X_WB);
  // stand the lowest collider on the ground
  const double lift = -m.lowest_collision_z(X);
  for (auto& x : X) x.translation().z() += lift;
  return X;
}

int sensor_link(const char* frame) {
  const RobotAsset& a = *robot();
  for (std::size_t i = 0; i < a.config.sensor_frames.size(); ++i) {
    if (a.config.sensor_frames[i] == frame) return a.sensor_frame_links[i];
  }
  throw std::runtime_error(std::string("no sensor frame ") + frame);
}
Eigen::Isometry3d sensor_pose(const std::vector<Eigen::Isometry3d>& X, const char* frame) {
  return robot()->model->link_pose(X, sensor_link(frame));
}
// the LiDAR's view: everything but the head it sits on
SelfOcclusionScene lidar_view() {
  return SelfOcclusionScene(robot()->model,
                            {robot()->model->links()[static_cast<std::size_t>(sensor_link("jt128"))].body});
}

TEST(SelfOcclusionScene, EveryBodyOfTheRobotHasGeometry) {
  const RobotModel& m = *robot()->model;
  std::size_t total = 0;
  for (std::size_t b = 0; b < m.bodies().size(); ++b) {
    const TerrainMesh mesh = body_visual_mesh(m, static_cast<int>(b));
    EXPECT_GT(mesh.num_triangles(), 0u) << m.bodies()[b].name;
    EXPECT_NO_THROW(validate_mesh(mesh, m.bodies()[b].name));
    total += mesh.num_triangles();
  }
  SelfOcclusionScene s(robot()->model, {-1});
  s.set_terrain(ground());
  EXPECT_EQ(s.num_robot_triangles(), total);
  EXPECT_THROW(SelfOcclusionScene(robot()->model, {static_cast<int>(m.bodies().size())}),
               std::invalid_argument);
}

TEST(SelfOcclusionScene, ARayTowardTheArmStopsOnTheArmAndFollowsIt) {
  const RobotModel& m = *robot()->model;
  const auto X = arm_forward_pose();
  SelfOcclusionScene s = lidar_view();
  s.set_terrain(ground());
  s.update(X);
  const int forearm = body_named(m, "left_forearm_link");
  const Eigen::Vector3f lidar_W = sensor_pose(X, "jt128").translation().cast<float>();
  const Eigen::Vector3f target_W = X[static_cast<std::size_t>(forearm)].translation().cast<float>();
  const Eigen::Vector3f d = (target_W - lidar_W).normalized();
  const RayHit h = s.scene(0).intersect(Ray{lidar_W, d, 30.0f, 0.1f});
  ASSERT_EQ(h.status, RayStatus::kHit);
  EXPECT_TRUE(SelfOcclusionScene::on_robot(h));
  // the forearm's joint sits at the elbow end: the ray meets the arm before or at it
  const int hit_body = s.body_of(0, h);
  ASSERT_GE(hit_body, 0);
  EXPECT_NE(m.bodies()[static_cast<std::size_t>(hit_body)].name.find("left_"), std::string::npos)
      << m.bodies()[static_cast<std::size_t>(hit_body)].name;
  EXPECT_LT(h.distance, (target_W - lidar_W).norm() + 0.06f);
  // with the terrain alone the same ray reaches the ground
  const RayHit g = ground()->intersect(Ray{lidar_W, d, 30.0f, 0.1f});
  ASSERT_EQ(g.status, RayStatus::kHit);
  EXPECT_GT(g.distance, h.distance + 0.3f);
  // the robot moved 2 m aside: the ray goes on to the ground
  auto moved = X;
  for (auto& x : moved) x.translation().y() += 2.0;
  s.update(moved);
  const RayHit after = s.scene(0).intersect(Ray{lidar_W, d, 30.0f, 0.1f});
  EXPECT_FALSE(SelfOcclusionScene::on_robot(after));
  EXPECT_NEAR(after.distance, g.distance, 1e-4f);
}

// One full 20 Hz LiDAR sweep from the standing robot, noise off, with and without the robot in
// the scene.
std::vector<Point> sweep(bool self_occlusion, const std::vector<Eigen::Isometry3d>& X,
                         SensorRig::RayCounts* counts) {
  SensorRigConfig cfg;
  cfg.cameras = false;
  cfg.self_occlusion = self_occlusion;
  cfg.jt128.range_noise_sigma_m = 0.0f;
  cfg.jt128.range_quantum_m = 0.0f;
  cfg.jt128.calibration_jitter_deg = 0.0f;
  SensorRig rig(cfg);
  rig.reset(1, 0, 0);
  SelfOcclusionScene occlusion = lidar_view();
  const auto terrain = ground();
  occlusion.set_terrain(terrain);
  occlusion.update(X);
  const RayScene& scene = self_occlusion ? occlusion.scene(0) : static_cast<const RayScene&>(*terrain);
  const Eigen::Isometry3d lidar = sensor_pose(X, "jt128");
  for (int k = 0; k < 10; ++k) rig.on_substep(k * 0.005, (k + 1) * 0.005, scene, X[0], lidar, lidar, lidar);
  *counts = rig.ray_counts();
  return *rig.latest_frame_B(PointSource::kLidar);
}

TEST(SelfOcclusionScene, LidarPointsBehindTheArmAreDroppedAndNoneLieOnTheRobot) {
  const RobotModel& m = *robot()->model;
  const auto X = arm_forward_pose();
  SensorRig::RayCounts with{}, without{};
  const std::vector<Point> occluded = sweep(true, X, &with);
  const std::vector<Point> clear = sweep(false, X, &without);
  EXPECT_EQ(without.on_robot, 0u);
  ASSERT_GT(with.on_robot, 100u);
  // the rays not stopped by the robot give exactly the points of the robot-free sweep
  const auto key = [](const Point& p) { return std::tuple(p.time_s, p.p.x(), p.p.y(), p.p.z()); };
  std::set<std::tuple<float, float, float, float>> clear_keys;
  for (const Point& p : clear) clear_keys.insert(key(p));
  for (const Point& p : occluded) EXPECT_TRUE(clear_keys.count(key(p))) << p.p.transpose();
  EXPECT_LT(occluded.size(), clear.size());
  EXPECT_LE(clear.size() - occluded.size(), with.on_robot);

  // every missing point is behind the robot: its ray stops on a body, many on the left arm
  SelfOcclusionScene s = lidar_view();
  s.set_terrain(ground());
  s.update(X);
  const Eigen::Isometry3d lidar_W = sensor_pose(X, "jt128");
  const Eigen::Isometry3d X_WB = X[0];
  std::set<std::tuple<float, float, float, float>> kept;
  for (const Point& p : occluded) kept.insert(key(p));
  // (a re-cast ray toward a stored point may graze a different edge: allow a few)
  int missing = 0, on_arm = 0, missing_unexplained = 0, kept_on_robot = 0;
  for (const Point& p : clear) {
    if (kept.count(key(p))) continue;
    ++missing;
    const Eigen::Vector3f o = lidar_W.translation().cast<float>();
    const Eigen::Vector3f d = ((X_WB * p.p.cast<double>()).cast<float>() - o).normalized();
    const RayHit h = s.scene(0).intersect(Ray{o, d, 30.0f, 0.1f});
    if (!SelfOcclusionScene::on_robot(h)) {
      ++missing_unexplained;
      continue;
    }
    const std::string& name = m.bodies()[static_cast<std::size_t>(s.body_of(0, h))].name;
    on_arm += name.find("left_") == 0 && (name.find("arm") != std::string::npos ||
                                          name.find("wrist") != std::string::npos ||
                                          name.find("hand") != std::string::npos);
  }
  // and no kept point lies on the robot: its ray reaches the terrain at the point's range
  for (const Point& p : occluded) {
    const Eigen::Vector3f o = lidar_W.translation().cast<float>();
    const Eigen::Vector3f to = (X_WB * p.p.cast<double>()).cast<float>() - o;
    const RayHit h = s.scene(0).intersect(Ray{o, to.normalized(), 30.0f, 0.1f});
    kept_on_robot += SelfOcclusionScene::on_robot(h);
  }
  EXPECT_LE(missing_unexplained, 2 + missing / 100) << "points missing without the robot in the way";
  EXPECT_LE(kept_on_robot, 2 + static_cast<int>(occluded.size()) / 1000) << "points on the robot";
  std::cout << "arm raised before the LiDAR: " << with.on_robot << " rays stop on the robot, "
            << missing << " ground points missing, " << on_arm << " of them behind the left arm\n";
  EXPECT_GT(on_arm, 20);
}

}  // namespace
}  // namespace unipoint
