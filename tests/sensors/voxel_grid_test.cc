#include "sensors/voxel_grid.h"

#include <gtest/gtest.h>

#include <set>

namespace unipoint {
namespace {

TEST(VoxelGrid, PaperBoxHasTheIssuesDimensions) {
  EXPECT_EQ(VoxelGrid(paper_crop_box_B(), 0.1f).dims(), Eigen::Vector3i(24, 14, 16));
  EXPECT_EQ(VoxelGrid(paper_crop_box_B(), 0.05f).dims(), Eigen::Vector3i(48, 28, 32));
  EXPECT_EQ(VoxelGrid(paper_crop_box_B(), 0.2f).dims(), Eigen::Vector3i(12, 7, 8));
  EXPECT_THROW(VoxelGrid(paper_crop_box_B(), 0.3f), std::invalid_argument);
  EXPECT_THROW(VoxelGrid(paper_crop_box_B(), 0.0f), std::invalid_argument);
}

TEST(VoxelGrid, MeanOfHandBuiltCloud) {
  VoxelGrid grid(paper_crop_box_B(), 0.1f);
  // three points in the cell [0.0,0.1) x [0.0,0.1) x [-0.5,-0.4)
  grid.add(Eigen::Vector3f(0.01f, 0.02f, -0.49f));
  grid.add(Eigen::Vector3f(0.05f, 0.08f, -0.45f));
  grid.add(Eigen::Vector3f(0.09f, 0.05f, -0.41f));
  // one point alone in another cell
  grid.add(Eigen::Vector3f(1.25f, -0.65f, 0.15f));
  ASSERT_EQ(grid.occupied().size(), 2u);
  const auto cell = static_cast<std::uint32_t>(grid.cell_of(Eigen::Vector3f(0.05f, 0.05f, -0.45f)));
  EXPECT_EQ(grid.count(cell), 3u);
  EXPECT_TRUE(grid.mean_B(cell).isApprox(Eigen::Vector3f(0.05f, 0.05f, -0.45f), 1e-6f));
  const auto lone = static_cast<std::uint32_t>(grid.cell_of(Eigen::Vector3f(1.25f, -0.65f, 0.15f)));
  EXPECT_TRUE(grid.mean_B(lone).isApprox(Eigen::Vector3f(1.25f, -0.65f, 0.15f), 1e-6f));
}

TEST(VoxelGrid, PointsOutsideTheCropBoxAreIgnored) {
  VoxelGrid grid(paper_crop_box_B(), 0.1f);
  EXPECT_EQ(grid.add(Eigen::Vector3f(1.3f, 0.0f, 0.0f)), 0u);   // on the open max face
  EXPECT_EQ(grid.add(Eigen::Vector3f(-1.1f, 0.0f, 0.0f)), 1u);  // on the closed min face
  EXPECT_EQ(grid.add(Eigen::Vector3f(0.0f, 0.0f, -1.41f)), 0u);
  EXPECT_EQ(grid.add(Eigen::Vector3f(0.0f, 0.71f, 0.0f)), 0u);
  EXPECT_EQ(grid.add(Eigen::Vector3f(0.0f, 0.0f, 0.2f)), 0u);
  EXPECT_EQ(grid.add(Eigen::Vector3f(std::nanf(""), 0.0f, 0.0f)), 0u);
  EXPECT_EQ(grid.occupied().size(), 1u);
}

TEST(VoxelGrid, BoundaryPointsLandInExactlyOneVoxel) {
  VoxelGrid grid(paper_crop_box_B(), 0.1f);
  // points on every interior cell boundary along x (and on y/z boundaries too)
  std::size_t added = 0;
  for (int i = 1; i < 24; ++i) {
    const float x = -1.1f + 0.1f * static_cast<float>(i);
    added += grid.add(Eigen::Vector3f(x, 0.0f, -0.4f));
  }
  EXPECT_EQ(added, 23u);
  std::uint32_t total = 0;
  for (std::uint32_t c : grid.occupied()) total += grid.count(c);
  EXPECT_EQ(total, 23u) << "a boundary point was counted twice or lost";
  // each point's cell must contain it within one voxel plus float slack
  for (std::uint32_t c : grid.occupied()) {
    const Eigen::Vector3f m = grid.mean_B(c);
    EXPECT_EQ(grid.cell_of(m), static_cast<std::int64_t>(c));
  }
}

TEST(VoxelGrid, ClearEmptiesOnlyWhatWasUsedAndOrderIsCanonical) {
  VoxelGrid grid(paper_crop_box_B(), 0.1f);
  grid.add(Eigen::Vector3f(1.0f, 0.5f, 0.1f));
  grid.add(Eigen::Vector3f(-1.0f, -0.5f, -1.3f));
  grid.add(Eigen::Vector3f(0.0f, 0.0f, 0.0f));
  const auto occ = grid.occupied();
  ASSERT_EQ(occ.size(), 3u);
  EXPECT_TRUE(std::is_sorted(occ.begin(), occ.end()));
  grid.clear();
  EXPECT_EQ(grid.occupied().size(), 0u);
  grid.add(Eigen::Vector3f(0.0f, 0.0f, 0.0f));
  const auto c = static_cast<std::uint32_t>(grid.cell_of(Eigen::Vector3f::Zero()));
  EXPECT_EQ(grid.count(c), 1u) << "stale counts survived clear()";
}

}  // namespace
}  // namespace unipoint
