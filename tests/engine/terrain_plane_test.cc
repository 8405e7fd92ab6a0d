#include "engine/terrain_plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace unipoint {
namespace {

std::vector<Eigen::Vector3d> ramp_scan(double pitch_rad, double cx, double cy) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j) {
      const double x = cx + 0.11 * i, y = cy + 0.11 * j;
      pts.emplace_back(x, y, std::tan(pitch_rad) * x + 0.3);
    }
  return pts;
}

TEST(TerrainPlane, FitsARampExactly) {
  const double pitch = 20.0 * M_PI / 180.0;
  const auto plane = fit_terrain_plane(ramp_scan(pitch, 1.0, -0.5), 0.0);
  EXPECT_NEAR(plane.a, std::tan(pitch), 1e-9);
  EXPECT_NEAR(plane.b, 0.0, 1e-9);
  EXPECT_NEAR(plane.height_at(2.0, 7.0), std::tan(pitch) * 2.0 + 0.3, 1e-9);
}

TEST(TerrainPlane, CommandOnATwentyDegreeRampFollowsTheTangent) {
  const double pitch = 20.0 * M_PI / 180.0;
  const auto plane = fit_terrain_plane(ramp_scan(pitch, 0.0, 0.0), 0.0);
  // walking up the ramp (+x) at 1 m/s: the command rises at 20 deg with unit speed
  const Eigen::Vector3d v = slope_aligned_command_W(plane, 0.0, 1.0, 0.0);
  EXPECT_NEAR(v.norm(), 1.0, 1e-9);
  EXPECT_NEAR(v.x(), std::cos(pitch), 1e-9);
  EXPECT_NEAR(v.z(), std::sin(pitch), 1e-9);
  EXPECT_NEAR(v.dot(plane.normal_up_W()), 0.0, 1e-9) << "command must lie in the plane";
  // sideways command stays horizontal (the ramp does not rise along y) and points left
  const Eigen::Vector3d s = slope_aligned_command_W(plane, 0.0, 0.0, 0.5);
  EXPECT_NEAR(s.y(), 0.5, 1e-9);
  EXPECT_NEAR(s.z(), 0.0, 1e-9);
  // facing down the ramp, forward goes down
  const Eigen::Vector3d d = slope_aligned_command_W(plane, M_PI, 1.0, 0.0);
  EXPECT_NEAR(d.z(), -std::sin(pitch), 1e-9);
  EXPECT_NEAR(d.x(), -std::cos(pitch), 1e-9);
}

TEST(TerrainPlane, MissedRaysAreSkippedAndDegenerateScansFallBack) {
  auto pts = ramp_scan(0.0, 0.0, 0.0);
  pts[3].z() = std::nan("");
  EXPECT_NEAR(fit_terrain_plane(pts, 9.0).c, 0.3, 1e-12);
  std::vector<Eigen::Vector3d> none(4, Eigen::Vector3d(0, 0, std::nan("")));
  EXPECT_EQ(fit_terrain_plane(none, -1.5).c, -1.5);
  // collinear points: no slope can be fitted, horizontal at their mean
  std::vector<Eigen::Vector3d> line = {{0, 0, 1}, {1, 0, 2}, {2, 0, 3}};
  const auto p = fit_terrain_plane(line, 0.0);
  EXPECT_EQ(p.a, 0.0);
  EXPECT_NEAR(p.c, 2.0, 1e-12);
}

}  // namespace
}  // namespace unipoint
