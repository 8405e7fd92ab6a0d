#include "sensors/height_scan.h"

#include <gtest/gtest.h>

#include <cmath>

#include "terrains/primitives.h"

namespace unipoint {
namespace {

// Flat ground at z = 0 for x < 1, a 0.2 m step for x >= 1; a gap (no geometry) for x in [2, 2.5).
TerrainMesh step_and_gap() {
  const Block blocks[] = {make_box(-3, 1, -2, 2, -1, 0.0), make_box(1, 2, -2, 2, -1, 0.2),
                          make_box(2.5, 5, -2, 2, -1, 0.2)};
  return mesh_from_blocks(blocks, "test terrain");
}

TEST(HeightScan, GridHeightsMatchTheSteps) {
  const EmbreeScene scene(EmbreeDevice::shared(), step_and_gap());
  std::vector<Eigen::Vector3d> pts;
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
  const ScanGrid grid = height_map_scan_grid();
  scan_heights_W(scene, Eigen::Vector3d(0.55, 0.0, 0.885), 0.0, grid, 0.5, 3.0, &pts, &rays, &hits);
  ASSERT_EQ(pts.size(), 17u * 11u);
  for (const auto& p : pts) {
    const double expected = p.x() < 1.0 ? 0.0 : 0.2;
    EXPECT_NEAR(p.z(), expected, 1e-5) << "at x = " << p.x();
  }
  // the grid's first sample is 0.8 m behind and 0.5 m right of the base
  EXPECT_NEAR(pts.front().x(), 0.55 - 0.8, 1e-6);
  EXPECT_NEAR(pts.front().y(), -0.5, 1e-6);
}

TEST(HeightScan, YawRotatesTheGridAndGapsReadNaN) {
  const EmbreeScene scene(EmbreeDevice::shared(), step_and_gap());
  std::vector<Eigen::Vector3d> pts;
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
  // facing +y: grid x runs along world +y
  scan_heights_W(scene, Eigen::Vector3d(2.25, 0.0, 1.0), M_PI / 2, ScanGrid{3, 1, 0.1, 0.0, 0.0},
                 0.5, 3.0, &pts, &rays, &hits);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(pts[static_cast<std::size_t>(i)].x(), 2.25, 1e-6);
    EXPECT_NEAR(pts[static_cast<std::size_t>(i)].y(), -0.1 + 0.1 * i, 1e-6);
    EXPECT_TRUE(std::isnan(pts[static_cast<std::size_t>(i)].z())) << "over the gap";
  }
}

TEST(HeightScan, PlaneOfScanOnARamp) {
  const double pitch = 20.0 * M_PI / 180.0;
  const Block ramp[] = {make_ramp(-2, 4, -2, 2, -1, -2 * std::tan(pitch), 4 * std::tan(pitch))};
  const EmbreeScene scene(EmbreeDevice::shared(), mesh_from_blocks(ramp, "ramp"));
  std::vector<Eigen::Vector3d> pts;
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
  scan_heights_W(scene, Eigen::Vector3d(1.0, 0.0, 1.3), 0.0, reward_plane_scan_grid(), 0.5, 3.0,
                 &pts, &rays, &hits);
  ASSERT_EQ(pts.size(), 144u);
  for (const auto& p : pts) EXPECT_NEAR(p.z(), std::tan(pitch) * p.x(), 1e-5);
}

TEST(HeightScan, FootHalfOverAGapEdgeCountsTheOverhang) {
  // a 0.5 m deep pit beyond x = 1: the sole centred on the edge, toes over the pit
  const Block blocks[] = {make_box(-3, 1, -2, 2, -1, 0.0), make_box(1, 3, -2, 2, -1, -0.5)};
  const EmbreeScene scene(EmbreeDevice::shared(), mesh_from_blocks(blocks, "edge"));
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
  X_WF.translation() = Eigen::Vector3d(0.99, 0.0, 0.0);  // centre 1 cm before the edge
  std::vector<double> d;
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
  scan_sole(scene, X_WF, SoleScanConfig{}, &d, &rays, &hits);
  ASSERT_EQ(d.size(), 21u);
  // rows at x offsets -0.12..0.12 every 0.04: the front three rows (0.04, 0.08, 0.12 -> x 1.03..)
  // overhang by 0.5 m, the other four rows rest on the ground
  int overhang = 0, supported = 0;
  for (double v : d) {
    if (std::abs(v + 0.5) < 1e-4) ++overhang;
    if (std::abs(v) < 1e-4) ++supported;
  }
  EXPECT_EQ(overhang, 9);
  EXPECT_EQ(supported, 12);
  // a protrusion: a 5 cm bump under the heel reads +0.05
  const Block bump[] = {make_box(-3, 3, -2, 2, -1, 0.0), make_box(-0.2, -0.1, -1, 1, 0.0, 0.05)};
  const EmbreeScene bumpy(EmbreeDevice::shared(), mesh_from_blocks(bump, "bump"));
  X_WF.translation() = Eigen::Vector3d(0.0, 0.0, 0.0);
  scan_sole(bumpy, X_WF, SoleScanConfig{}, &d, &rays, &hits);
  EXPECT_NEAR(d[0], 0.05, 1e-4);   // heel row at x = -0.12
  EXPECT_NEAR(d[20], 0.0, 1e-4);   // toe row
}

}  // namespace
}  // namespace unipoint
