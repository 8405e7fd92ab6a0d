#include "sensors/camera_d435i.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unipoint {
namespace {

// True ranges for a wall perpendicular to the optical axis at depth z.
std::vector<float> wall_ranges(const std::vector<Eigen::Vector3f>& dirs, float z) {
  std::vector<float> r(dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i) r[i] = z / dirs[i].x();
  return r;
}

TEST(D435i, RaysCoverTheFieldOfView) {
  D435iConfig c;
  const auto dirs = d435i_ray_directions(c);
  ASSERT_EQ(dirs.size(), static_cast<std::size_t>(c.width_px * c.height_px));
  // the outermost pixel centres are half a pixel inside the 87 x 58 deg edges
  const Eigen::Vector3f& left = dirs[static_cast<std::size_t>(c.height_px / 2) * c.width_px];
  const double half_h = std::atan2(left.y(), left.x()) * 180.0 / M_PI;
  EXPECT_NEAR(half_h, 43.5, 1.0);
  EXPECT_LT(half_h, 43.5);
  const Eigen::Vector3f& top = dirs[static_cast<std::size_t>(c.width_px / 2)];
  EXPECT_NEAR(std::atan2(top.z(), top.x()) * 180.0 / M_PI, 29.0, 1.0);
}

TEST(D435i, NoiseMatchesStereoFormulaAt1To3Metres) {
  D435iConfig c;
  c.width_px = 424;  // more pixels per image for a tight estimate
  c.height_px = 240;
  const auto dirs = d435i_ray_directions(c);
  auto rng = make_stream(1, 0, 0, StreamPurpose::kCameraNoise);
  for (float z : {1.0f, 2.0f, 3.0f}) {
    const DepthImage img = form_depth_image(c, dirs, wall_ranges(dirs, z), rng);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (float d : img.depth_m) {
      if (d <= 0) continue;
      sum += d - z;
      sum2 += (d - z) * (d - z);
      ++n;
    }
    ASSERT_GT(n, 50000);
    const double measured = std::sqrt(sum2 / n - (sum / n) * (sum / n));
    // the native 848 px stream's formula, z^2 s / (f B)
    const double expected = z * z * 0.08 / (848.0 / 2.0 / std::tan(43.5 * M_PI / 180.0) * 0.05);
    EXPECT_NEAR(measured, expected, 0.1 * expected) << "at " << z << " m";
  }
}

TEST(D435i, LeftBandAndMinimumRange) {
  D435iConfig c;
  c.noise = false;
  const auto dirs = d435i_ray_directions(c);
  auto rng = make_stream(1, 0, 0, StreamPurpose::kCameraNoise);
  const float z = 0.5f;
  const DepthImage img = form_depth_image(c, dirs, wall_ranges(dirs, z), rng);
  const int band = static_cast<int>(std::ceil(c.fx_px() * c.baseline_m / z));
  for (int v = 0; v < c.height_px; ++v) {
    for (int u = 0; u < c.width_px; ++u) {
      if (u < band) EXPECT_EQ(img.at(u, v), 0.0f) << u;
      else EXPECT_NEAR(img.at(u, v), z, 1e-5f) << u;
    }
  }
  // nothing closer than the minimum range, f B / 126 = 0.177 m for 848 px at 87 deg
  EXPECT_NEAR(c.min_depth_m(), 0.177, 0.002);
  const DepthImage close = form_depth_image(c, dirs, wall_ranges(dirs, 0.17f), rng);
  for (float d : close.depth_m) EXPECT_EQ(d, 0.0f);
}

TEST(D435i, HolesAtTheLeftOfANearBoxEdge) {
  D435iConfig c;
  c.noise = false;
  const auto dirs = d435i_ray_directions(c);
  // a box face at 1 m covers the right half of the image, a wall at 2 m behind it
  std::vector<float> ranges(dirs.size());
  const int edge_u = c.width_px / 2;
  for (int v = 0; v < c.height_px; ++v)
    for (int u = 0; u < c.width_px; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * c.width_px + u;
      ranges[i] = (u >= edge_u ? 1.0f : 2.0f) / dirs[i].x();
    }
  auto rng = make_stream(1, 0, 0, StreamPurpose::kCameraNoise);
  const DepthImage img = form_depth_image(c, dirs, ranges, rng);
  // shadow width = f B (1/z_near - 1/z_far) pixels, left of the edge
  const double shadow = c.fx_px() * c.baseline_m * (1.0 / 1.0 - 1.0 / 2.0);
  const int v = c.height_px / 2;
  int holes = 0;
  for (int u = edge_u - 1; u >= 0 && img.at(u, v) == 0.0f; --u) ++holes;
  EXPECT_NEAR(holes, shadow, 1.0);
  EXPECT_GT(holes, 0);
  EXPECT_NEAR(img.at(edge_u, v), 1.0f, 1e-5f) << "the near face itself stays valid";
  EXPECT_NEAR(img.at(edge_u - holes - 1, v), 2.0f, 1e-5f);
}

TEST(D435i, BackProjectionInvertsTheRays) {
  D435iConfig c;
  c.noise = false;
  const auto dirs = d435i_ray_directions(c);
  auto rng = make_stream(1, 0, 0, StreamPurpose::kCameraNoise);
  const DepthImage img = form_depth_image(c, dirs, wall_ranges(dirs, 1.5f), rng);
  std::vector<Point> pts;
  depth_image_to_points(c, img, 0.25f, PointSource::kCameraFront, &pts);
  ASSERT_FALSE(pts.empty());
  for (const Point& p : pts) {
    EXPECT_NEAR(p.p.x(), 1.5f, 1e-5f);
    EXPECT_EQ(p.source, PointSource::kCameraFront);
    EXPECT_FLOAT_EQ(p.time_s, 0.25f);
  }
}

}  // namespace
}  // namespace unipoint
