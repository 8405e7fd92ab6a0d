#pragma once
// Least-squares plane of a privileged height scan, and the slope-aligned command it gives.
// The reward projects the horizontal velocity command onto the local terrain plane (the paper's
// slope-aligned velocity decomposition) and the termination rule compares the base height with
// the plane of a wider scan.

#include <Eigen/Core>

#include <span>

namespace unipoint {

// z = a x + b y + c, fitted in the world frame.
struct TerrainPlane {
  double a = 0.0, b = 0.0, c = 0.0;

  double height_at(double x, double y) const { return a * x + b * y + c; }
  // Unit normal pointing up (+z side).
  Eigen::Vector3d normal_up_W() const;
};

// Fits the plane to scan points (world frame) by least squares; points with non-finite z
// (rays that found nothing) are skipped. Needs 3 non-collinear finite points; otherwise returns
// a horizontal plane at the mean finite height (or z = fallback_z with none).
TerrainPlane fit_terrain_plane(std::span<const Eigen::Vector3d> points_W, double fallback_z);

// The slope-aligned command velocity v* = v_x t_x + v_y t_y (world frame): t_x is the base
// heading projected onto the plane, t_y = t_x x n with n the downward normal (so t_y points left).
Eigen::Vector3d slope_aligned_command_W(const TerrainPlane& plane, double heading_yaw_rad,
                                        double vx_cmd, double vy_cmd);

}  // namespace unipoint
