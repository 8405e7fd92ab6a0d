#include "sensors/voxel_sampler.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace unipoint {
namespace {

// A grid with `n` occupied cells along the x axis (one point each, at the cell centre).
VoxelGrid line_grid(int n) {
  VoxelGrid grid(paper_crop_box_B(), 0.1f);
  for (int i = 0; i < n; ++i) {
    const float x = -1.05f + 0.1f * static_cast<float>(i % 24);
    const float y = -0.65f + 0.1f * static_cast<float>(i / 24);
    grid.add(Eigen::Vector3f(x, y, -0.55f));
  }
  return grid;
}

std::pair<int, int> key(const Eigen::Vector3f& p) {
  return {static_cast<int>(std::lround(p.x() * 100)), static_cast<int>(std::lround(p.y() * 100))};
}

TEST(VoxelSampler, NoDuplicatesWhenMoreThanKOccupied) {
  const VoxelGrid grid = line_grid(200);
  auto rng = make_stream(1, 0, 0, StreamPurpose::kVoxelSampling);
  SampledFrame f;
  std::vector<std::uint32_t> scratch;
  sample_voxels(grid, 80, rng, &f, &scratch);
  ASSERT_EQ(f.valid, 80u);
  ASSERT_EQ(f.points_B.size(), 80u);
  std::set<std::pair<int, int>> seen;
  for (const auto& p : f.points_B) seen.insert(key(p));
  EXPECT_EQ(seen.size(), 80u);
}

TEST(VoxelSampler, PadsWhenFewerThanKOccupied) {
  const VoxelGrid grid = line_grid(30);
  auto rng = make_stream(1, 0, 0, StreamPurpose::kVoxelSampling);
  SampledFrame f;
  std::vector<std::uint32_t> scratch;
  sample_voxels(grid, 80, rng, &f, &scratch);
  EXPECT_EQ(f.valid, 30u);
  std::set<std::pair<int, int>> seen;
  for (std::size_t i = 0; i < 30; ++i) seen.insert(key(f.points_B[i]));
  EXPECT_EQ(seen.size(), 30u) << "all 30 voxels must be taken, each once";
  for (std::size_t i = 30; i < 80; ++i) EXPECT_EQ(f.points_B[i], Eigen::Vector3f::Zero());
}

TEST(VoxelSampler, UniformInclusionFrequencyChiSquare) {
  // 100 occupied, K = 80: each voxel is included with probability 0.8
  const VoxelGrid grid = line_grid(100);
  auto rng = make_stream(2, 0, 0, StreamPurpose::kVoxelSampling);
  SampledFrame f;
  std::vector<std::uint32_t> scratch;
  std::map<std::pair<int, int>, int> hits;
  const int draws = 5000;
  for (int d = 0; d < draws; ++d) {
    sample_voxels(grid, 80, rng, &f, &scratch);
    for (const auto& p : f.points_B) ++hits[key(p)];
  }
  ASSERT_EQ(hits.size(), 100u);
  // inclusion counts are Binomial(5000, 0.8): variance 800 each; sum of standardized squares
  // is approximately chi-square with ~99 degrees of freedom (slightly fewer: the total is fixed)
  double chi2 = 0;
  for (const auto& [k, c] : hits) chi2 += (c - 4000.0) * (c - 4000.0) / 800.0;
  EXPECT_LT(chi2, 148.2);  // p = 0.001 critical value for 99 degrees of freedom
  // and the first slot is uniform over all 100 voxels (chi-square, 99 dof)
  std::map<std::pair<int, int>, int> first;
  for (int d = 0; d < draws; ++d) {
    sample_voxels(grid, 80, rng, &f, &scratch);
    ++first[key(f.points_B[0])];
  }
  double chi2_first = 0;
  for (const auto& [k, c] : first) chi2_first += (c - 50.0) * (c - 50.0) / 50.0;
  chi2_first += 50.0 * static_cast<double>(100 - first.size());  // voxels never drawn first
  EXPECT_LT(chi2_first, 148.2);
}

TEST(VoxelSampler, SameStreamSameSample) {
  const VoxelGrid grid = line_grid(150);
  SampledFrame a, b;
  std::vector<std::uint32_t> scratch;
  auto r1 = make_stream(9, 4, 2, StreamPurpose::kVoxelSampling);
  auto r2 = make_stream(9, 4, 2, StreamPurpose::kVoxelSampling);
  sample_voxels(grid, 80, r1, &a, &scratch);
  sample_voxels(grid, 80, r2, &b, &scratch);
  EXPECT_EQ(a.points_B, b.points_B);
}

}  // namespace
}  // namespace unipoint
