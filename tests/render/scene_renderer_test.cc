#include "engine/render/scene_renderer.h"

#include <gtest/gtest.h>

#include "engine/env_config.h"
#include "robots/robot.h"
#include "terrains/terrain_mesh.h"

namespace unipoint {
namespace {

// A flat 20 m x 20 m ground at z = 0, as two triangles.
TerrainMesh flat_ground() {
  TerrainMesh m;
  m.vertices = {-10, -10, 0, 10, -10, 0, 10, 10, 0, -10, 10, 0};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.surface = {SurfaceKind::kGround, SurfaceKind::kGround};
  return m;
}

const RobotAsset& robot() {
  static const RobotAsset asset = load_robot(default_robot_yaml());
  return asset;
}

// The robot standing in its default stance with its soles on z = 0, base over the origin.
std::vector<Eigen::Isometry3d> standing_bodies() {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0, 0, robot().standing_base_height);
  return robot().model->forward_kinematics(robot().default_q, X_WB);
}

bool same_pixel(const RgbImage& a, const RgbImage& b, const Eigen::Vector2d& px) {
  const int x = static_cast<int>(px.x()), y = static_cast<int>(px.y());
  EXPECT_TRUE(x >= 0 && y >= 0 && x < a.width && y < a.height) << "off the image: " << px.transpose();
  if (!(x >= 0 && y >= 0 && x < a.width && y < a.height)) return false;
  const std::uint8_t *p = a.pixel(x, y), *q = b.pixel(x, y);
  return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}

class KnownScene : public ::testing::Test {
 protected:
  static constexpr int kW = 320, kH = 240;
  void SetUp() override {
    camera_.eye_W = {0.5, -4.0, 1.0};
    camera_.target_W = {0.0, 0.0, 0.7};
    camera_.fov_y_deg = 45.0;
    robot_frame_.X_W_bodies = standing_bodies();
  }
  CameraPose camera_;
  SceneFrame robot_frame_;
};

// Sky only, terrain only, robot only and both: a pixel belongs to what changes it.
TEST_F(KnownScene, TerrainRobotAndBackgroundWhereTheProjectionSays) {
  SceneRenderer empty(kW, kH), ground(kW, kH), bot(kW, kH), full(kW, kH);
  ground.set_terrain(flat_ground());
  full.set_terrain(flat_ground());
  bot.set_robot(*robot().model);
  full.set_robot(*robot().model);
  const RgbImage sky = empty.render(camera_, {});
  const RgbImage terrain_only = ground.render(camera_, {});
  const RgbImage robot_only = bot.render(camera_, robot_frame_);
  const RgbImage both = full.render(camera_, robot_frame_);

  // the base's projection is covered by the robot, over terrain and over sky alike
  const Eigen::Vector3d base = robot_frame_.X_W_bodies[0].translation();
  const auto px_base = project(camera_, kW, kH, base);
  ASSERT_TRUE(px_base);
  EXPECT_FALSE(same_pixel(robot_only, sky, *px_base));
  EXPECT_FALSE(same_pixel(both, terrain_only, *px_base));

  // ground 2 m to the side and 2 m behind the robot is terrain in the full frame
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(2.0, 0.0, 0.0), Eigen::Vector3d(-2.0, 1.0, 0.0)}) {
    const auto px = project(camera_, kW, kH, p);
    ASSERT_TRUE(px);
    EXPECT_FALSE(same_pixel(terrain_only, sky, *px)) << p.transpose();
    EXPECT_TRUE(same_pixel(both, terrain_only, *px)) << p.transpose();
  }
  // 2 m up beside the robot there is nothing: the background
  const auto px_air = project(camera_, kW, kH, Eigen::Vector3d(-1.0, 0.0, 2.0));
  ASSERT_TRUE(px_air);
  EXPECT_TRUE(same_pixel(both, sky, *px_air));

  // the silhouette's lowest row is the soles' projection (z = 0 under the base), its highest
  // below the top of the robot (about 1.5 m), both within a few pixels of the projection
  int top = kH, bottom = -1, left = kW, right = -1;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (!same_pixel(robot_only, sky, {x + 0.5, y + 0.5})) {
        top = std::min(top, y), bottom = std::max(bottom, y);
        left = std::min(left, x), right = std::max(right, x);
      }
    }
  }
  ASSERT_GE(bottom, 0) << "no robot pixel at all";
  double sole_z = 1e9, top_z = -1e9;
  for (const auto& X : robot_frame_.X_W_bodies) {
    sole_z = std::min(sole_z, X.translation().z());
    top_z = std::max(top_z, X.translation().z());
  }
  EXPECT_GT(px_base->x(), left);
  EXPECT_LT(px_base->x(), right);
  EXPECT_GT(px_base->y(), top);
  EXPECT_LT(px_base->y(), bottom);
  // body origins span less than the meshes: the silhouette reaches past the highest origin
  const auto px_top = project(camera_, kW, kH, Eigen::Vector3d(base.x(), base.y(), top_z));
  EXPECT_LE(top, px_top->y() + 2);
  const auto px_sole = project(camera_, kW, kH, Eigen::Vector3d(base.x(), base.y(), 0.0));
  EXPECT_NEAR(bottom, px_sole->y(), 8.0);
}

TEST_F(KnownScene, SameInputsGiveIdenticalFrames) {
  SceneRenderer a(kW, kH), b(kW, kH);
  for (SceneRenderer* r : {&a, &b}) {
    r->set_terrain(flat_ground());
    r->set_robot(*robot().model);
  }
  SceneFrame f = robot_frame_;
  f.shadow_plane_z = 0.0;
  f.point_sets.push_back({{Eigen::Vector3f(1, 0, 0.01f), Eigen::Vector3f(1, 0.2f, 0.01f)},
                          {Rgb8{255, 0, 0}, Rgb8{0, 255, 0}}, 4.0f, false});
  f.arrows.push_back({Eigen::Vector3d(0, 0, 0.9), Eigen::Vector3d(1, 0, 0.9), {0, 200, 0}});
  f.text = "UNIPOINT | STAIRS L3 | T 1.00 S";
  const RgbImage first = a.render(camera_, f);
  EXPECT_EQ(first, a.render(camera_, f));  // the same renderer again
  EXPECT_EQ(first, b.render(camera_, f));  // and another one
  // and a changed pose changes the picture
  f.X_W_bodies[0].translation().x() += 0.3;
  EXPECT_NE(first, a.render(camera_, f));
}

TEST_F(KnownScene, OverlaysLandWhereProjected) {
  SceneRenderer r(kW, kH);
  r.set_terrain(flat_ground());
  const RgbImage plain = r.render(camera_, {});
  SceneFrame f;
  f.point_sets.push_back({{Eigen::Vector3f(1.5f, 0.5f, 0.0f)}, {Rgb8{255, 0, 255}}, 6.0f, false});
  const RgbImage with_point = r.render(camera_, f);
  const auto px = project(camera_, kW, kH, Eigen::Vector3d(1.5, 0.5, 0.0));
  ASSERT_TRUE(px);
  const std::uint8_t* p = with_point.pixel(static_cast<int>(px->x()), static_cast<int>(px->y()));
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], 0);
  EXPECT_EQ(p[2], 255);
  // nothing else moved: 10 px away the frame is as before
  EXPECT_TRUE(same_pixel(plain, with_point, *px + Eigen::Vector2d(10, 0)));
}

TEST(AttentionColor, ColdLowWarmHigh) {
  const Rgb8 low = attention_color(0.0f), high = attention_color(1.0f);
  EXPECT_GT(low[2], low[0]);    // blue
  EXPECT_GT(high[0], high[2]);  // red
  EXPECT_EQ(attention_color(-1.0f), low);
  EXPECT_EQ(attention_color(2.0f), high);
  EXPECT_EQ(attention_color(std::nanf("")), low);
}

}  // namespace
}  // namespace unipoint
