#include "engine/terrain_plane.h"

#include <Eigen/Dense>

#include <cmath>

namespace unipoint {

Eigen::Vector3d TerrainPlane::normal_up_W() const {
  return Eigen::Vector3d(-a, -b, 1.0).normalized();
}

TerrainPlane fit_terrain_plane(std::span<const Eigen::Vector3d> points_W, double fallback_z) {
  // normal equations on centred coordinates: well conditioned for a local scan
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& p : points_W) {
    if (!p.allFinite()) continue;
    mean += p;
    ++n;
  }
  TerrainPlane plane;
  if (n == 0) {
    plane.c = fallback_z;
    return plane;
  }
  mean /= n;
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (const auto& p : points_W) {
    if (!p.allFinite()) continue;
    const Eigen::Vector2d d(p.x() - mean.x(), p.y() - mean.y());
    A += d * d.transpose();
    rhs += d * (p.z() - mean.z());
  }
  plane.c = mean.z();
  if (n >= 3 && std::abs(A.determinant()) > 1e-12 * std::max(1.0, A.trace() * A.trace())) {
    const Eigen::Vector2d ab = A.ldlt().solve(rhs);
    plane.a = ab.x();
    plane.b = ab.y();
    plane.c = mean.z() - plane.a * mean.x() - plane.b * mean.y();
  }
  return plane;
}

Eigen::Vector3d slope_aligned_command_W(const TerrainPlane& plane, double heading_yaw_rad,
                                        double vx_cmd, double vy_cmd) {
  const Eigen::Vector3d n_down = -plane.normal_up_W();
  const Eigen::Vector3d heading(std::cos(heading_yaw_rad), std::sin(heading_yaw_rad), 0.0);
  Eigen::Vector3d t_x = heading - heading.dot(n_down) * n_down;
  if (t_x.norm() < 1e-9) t_x = heading;  // a vertical plane: keep the horizontal heading
  t_x.normalize();
  const Eigen::Vector3d t_y = t_x.cross(n_down);
  return vx_cmd * t_x + vy_cmd * t_y;
}

}  // namespace unipoint
