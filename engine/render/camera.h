#pragma once
// Cameras of the renderer: a pinhole pose in the world (eye, target, up, vertical field of view)
// and the view modes of a locomotion video — chase, side, top, and the robot's own front depth
// camera — placed from the robot's state each frame. The same matrices drive OpenGL and
// project(), so a test can say where a world point must appear in the image.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string_view>

namespace unipoint {

struct CameraPose {
  Eigen::Vector3d eye_W = {-3, -1.5, 1.5};   // m
  Eigen::Vector3d target_W = {0, 0, 0.8};    // m, the point at the image centre
  Eigen::Vector3d up_W = {0, 0, 1};          // the image's up direction (need not be unit)
  double fov_y_deg = 45.0;                   // vertical field of view
  double near_m = 0.05, far_m = 60.0;        // clip planes
};

enum class CameraMode { kChase, kSide, kTop, kSensor };
// "chase", "side", "top", "sensor"; throws std::runtime_error naming the text otherwise.
CameraMode parse_camera_mode(std::string_view name);
std::string_view camera_mode_name(CameraMode mode);

// The camera of `mode` for a base pose X_WB. Chase, side and top follow the base position in the
// track frame (the robot walks +x), not its heading, so a fall does not spin the picture. The
// sensor view needs the pose of the front depth camera's frame (x forward, y left, z up).
CameraPose place_camera(CameraMode mode, const Eigen::Isometry3d& X_WB,
                        const std::optional<Eigen::Isometry3d>& X_W_sensor = std::nullopt);

// Column-major OpenGL matrices: world -> eye (look-at) and eye -> clip (perspective).
Eigen::Matrix4d view_matrix(const CameraPose& c);
Eigen::Matrix4d projection_matrix(const CameraPose& c, int width, int height);

// Pixel coordinates (x right, y down, pixel centres at +0.5) of a world point, or nullopt when
// it is behind the camera.
std::optional<Eigen::Vector2d> project(const CameraPose& c, int width, int height,
                                       const Eigen::Vector3d& p_W);

}  // namespace unipoint
