#include "engine/render/camera.h"

#include <gtest/gtest.h>

namespace unipoint {
namespace {

TEST(Camera, TargetProjectsToTheImageCentre) {
  CameraPose c;
  c.eye_W = {-3, -2, 1.5};
  c.target_W = {1, 0.5, 0.2};
  const auto px = project(c, 640, 480, c.target_W);
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x(), 320.0, 1e-6);
  EXPECT_NEAR(px->y(), 240.0, 1e-6);
  // a point above the target is above it in the image (row 0 is the top), behind: nothing
  EXPECT_LT(project(c, 640, 480, c.target_W + Eigen::Vector3d(0, 0, 0.5))->y(), 240.0);
  EXPECT_FALSE(project(c, 640, 480, c.eye_W - (c.target_W - c.eye_W)));
}

TEST(Camera, FieldOfViewSpansTheImageHeight) {
  CameraPose c;
  c.eye_W = {0, 0, 0};
  c.target_W = {1, 0, 0};
  c.fov_y_deg = 90.0;
  // 45 degrees up from the axis is the top edge
  EXPECT_NEAR(project(c, 200, 100, {1, 0, 1})->y(), 0.0, 1e-6);
  // the image's right is the camera's right: -y when looking along +x with z up
  EXPECT_GT(project(c, 200, 100, {1, -0.5, 0})->x(), 100.0);
}

TEST(Camera, ModesFollowTheBase) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(4.0, 0.2, 0.9);
  for (CameraMode m : {CameraMode::kChase, CameraMode::kSide, CameraMode::kTop}) {
    const CameraPose c = place_camera(m, X_WB);
    const auto px = project(c, 640, 480, X_WB.translation());
    ASSERT_TRUE(px) << camera_mode_name(m);
    EXPECT_GT(px->x(), 0);
    EXPECT_LT(px->x(), 640);
    EXPECT_GT(px->y(), 0);
    EXPECT_LT(px->y(), 480);
    EXPECT_EQ(parse_camera_mode(camera_mode_name(m)), m);
  }
  // the sensor view looks along the sensor's x
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.translation() = Eigen::Vector3d(1, 2, 1.2);
  const CameraPose s = place_camera(CameraMode::kSensor, X_WB, X_WS);
  EXPECT_TRUE((s.target_W - s.eye_W).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_THROW(place_camera(CameraMode::kSensor, X_WB), std::runtime_error);
  EXPECT_THROW(parse_camera_mode("fly"), std::runtime_error);
}

}  // namespace
}  // namespace unipoint
