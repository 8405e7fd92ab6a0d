#include "engine/render/camera.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace unipoint {

CameraMode parse_camera_mode(std::string_view name) {
  if (name == "chase") return CameraMode::kChase;
  if (name == "side") return CameraMode::kSide;
  if (name == "top") return CameraMode::kTop;
  if (name == "sensor") return CameraMode::kSensor;
  throw std::runtime_error("camera '" + std::string(name) +
                           "': expected chase, side, top or sensor");
}

std::string_view camera_mode_name(CameraMode mode) {
  switch (mode) {
    case CameraMode::kChase: return "chase";
    case CameraMode::kSide: return "side";
    case CameraMode::kTop: return "top";
    case CameraMode::kSensor: return "sensor";
  }
  return "?";
}

CameraPose place_camera(CameraMode mode, const Eigen::Isometry3d& X_WB,
                        const std::optional<Eigen::Isometry3d>& X_W_sensor) {
  const Eigen::Vector3d p = X_WB.translation();
  CameraPose c;
  switch (mode) {
    case CameraMode::kChase:
      // behind, to the left and above, looking a little ahead of the robot at its feet
      c.eye_W = p + Eigen::Vector3d(-2.6, -1.6, 1.0);
      c.target_W = p + Eigen::Vector3d(0.8, 0.0, -0.4);
      break;
    case CameraMode::kSide:
      c.eye_W = p + Eigen::Vector3d(0.3, -4.2, 0.1);
      c.target_W = p + Eigen::Vector3d(0.3, 0.0, -0.2);
      c.fov_y_deg = 40.0;
      break;
    case CameraMode::kTop:
      // straight down with +x to the right of the image and +y up
      c.eye_W = p + Eigen::Vector3d(0.5, 0.0, 6.0);
      c.target_W = p + Eigen::Vector3d(0.5, 0.0, -1.0);
      c.up_W = Eigen::Vector3d(0, 1, 0);
      c.fov_y_deg = 40.0;
      break;
    case CameraMode::kSensor: {
      if (!X_W_sensor) throw std::runtime_error("camera 'sensor': the robot has no sensor frame");
      // the D435i's own view: its frame's x is the optical axis, z its up; 58 deg vertical
      const Eigen::Isometry3d& X = *X_W_sensor;
      c.eye_W = X.translation();
      c.target_W = X.translation() + X.linear().col(0);
      c.up_W = X.linear().col(2);
      c.fov_y_deg = 58.0;
      c.near_m = 0.02;
      break;
    }
  }
  return c;
}

Eigen::Matrix4d view_matrix(const CameraPose& c) {
  const Eigen::Vector3d f = (c.target_W - c.eye_W).normalized();
  Eigen::Vector3d s = f.cross(c.up_W);
  // an up vector along the view direction: fall back to +y (or +x) so the matrix stays valid
  if (s.norm() < 1e-9) s = f.cross(Eigen::Vector3d::UnitY());
  if (s.norm() < 1e-9) s = f.cross(Eigen::Vector3d::UnitX());
  s.normalize();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(c.eye_W);
  m(1, 3) = -u.dot(c.eye_W);
  m(2, 3) = f.dot(c.eye_W);
  return m;
}

Eigen::Matrix4d projection_matrix(const CameraPose& c, int width, int height) {
  const double t = 1.0 / std::tan(0.5 * c.fov_y_deg * M_PI / 180.0);
  const double aspect = static_cast<double>(width) / height;
  const double n = c.near_m, f = c.far_m;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2.0 * f * n / (n - f);
  m(3, 2) = -1.0;
  return m;
}

std::optional<Eigen::Vector2d> project(const CameraPose& c, int width, int height,
                                       const Eigen::Vector3d& p_W) {
  const Eigen::Vector4d clip =
      projection_matrix(c, width, height) * view_matrix(c) * p_W.homogeneous();
  if (clip.w() <= 1e-9) return std::nullopt;
  const double ndc_x = clip.x() / clip.w(), ndc_y = clip.y() / clip.w();
  // OpenGL's window y grows upwards; the image's row 0 is the top
  return Eigen::Vector2d(0.5 * (ndc_x + 1.0) * width, 0.5 * (1.0 - ndc_y) * height);
}

}  // namespace unipoint
