// The fast paths of fusion and voxelization against the pipeline written the obvious way (Eigen
// expressions, a std::map of cells), bit for bit, and the tokens of a fixed scenario against the
// bytes the pipeline produced before its SIMD rewrite.
#include "sensors/point_pipeline.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <vector>

#include "sensors/point_fusion.h"
#include "sensors/synthetic_cloud.h"

namespace unipoint {
namespace {

// the frames of the benchmark's sensor set through tilted, offset mounts (non-trivial rotations), plus
// points on cell faces, on the crop box faces, outside it, and non-finite ones
struct Scene {
  SyntheticSensorSet set = synthetic_sensor_set(3000, 1500);
  std::vector<Point> extra;
  std::array<SensorFrameView, 4> views;

  Scene() {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    for (int i = 0; i <= 24; ++i) {
      const float x = -1.1f + 0.1f * static_cast<float>(i);
      extra.push_back({Eigen::Vector3f(x, 0.0f, -0.4f), 0.5f, PointSource::kOutlier});
      extra.push_back({Eigen::Vector3f(x, -0.7f, -1.4f), 0.5f, PointSource::kOutlier});
      extra.push_back({Eigen::Vector3f(0.3f, 0.7f, 0.2f - 0.1f * static_cast<float>(i)), 0.5f, PointSource::kOutlier});
    }
    for (const Eigen::Vector3f& p : {Eigen::Vector3f(nan, 0.0f, -0.5f), Eigen::Vector3f(0.0f, inf, -0.5f),
                                     Eigen::Vector3f(-inf, 0.0f, -0.5f), Eigen::Vector3f(0.0f, 0.0f, nan),
                                     Eigen::Vector3f(1e30f, -1e30f, 0.0f), Eigen::Vector3f(0.0f, 0.0f, 0.0f)}) {
      extra.push_back({p, 0.25f, PointSource::kOutlier});
    }
    views = {SensorFrameView{set.lidar, Eigen::Translation3f(0.013f, -0.007f, 0.021f) *
                                            Eigen::AngleAxisf(0.031f, Eigen::Vector3f::UnitY())},
             SensorFrameView{set.front, Eigen::Translation3f(0.1f, 0.0f, 0.2f) *
                                            Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitZ())},
             SensorFrameView{set.rear, Eigen::Translation3f(-0.019f, 0.005f, 0.009f) *
                                           Eigen::AngleAxisf(-0.6f, Eigen::Vector3f(0.6f, 0.0f, 0.8f))},
             SensorFrameView{extra, Eigen::Isometry3f::Identity()}};
  }
};

// fusion the obvious way: the definition fuse_to_base must match
std::vector<Point> reference_fuse(std::span<const SensorFrameView> frames, const BoxB& torso_B) {
  std::vector<Point> out;
  for (const SensorFrameView& f : frames) {
    const Eigen::Matrix3f R = f.T_BS.linear();
    const Eigen::Vector3f t = f.T_BS.translation();
    for (const Point& pt : f.points_S) {
      const Eigen::Vector3f p_B = R * pt.p + t;
      if (!torso_B.contains(p_B)) out.push_back(Point{p_B, pt.time_s, pt.source});
    }
  }
  return out;
}

// voxel means the obvious way: cell -> (sum, count) in point order
struct ReferenceGrid {
  std::map<std::int64_t, std::pair<Eigen::Vector3f, std::uint32_t>> cells;

  ReferenceGrid(const std::vector<Point>& cloud_B, const BoxB& crop_B, float voxel_m) {
    const Eigen::Vector3i dims = (crop_B.extent() / voxel_m).array().round().cast<int>();
    const float inv = 1.0f / voxel_m;
    for (const Point& pt : cloud_B) {
      const Eigen::Array3f u = (pt.p - crop_B.min_B).array() * inv;
      if (!((u >= 0.0f).all() && (u < dims.cast<float>().array()).all())) continue;
      const std::int64_t c = (static_cast<std::int64_t>(static_cast<int>(u.z())) * dims.y() +
                              static_cast<int>(u.y())) * dims.x() + static_cast<int>(u.x());
      auto& [sum, n] = cells.try_emplace(c, Eigen::Vector3f::Zero(), 0u).first->second;
      sum += pt.p;
      ++n;
    }
  }
};

bool same_bits(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::memcmp(a.data(), b.data(), sizeof(float) * 3) == 0;
}

void expect_grid_is_reference(const VoxelGrid& grid, const ReferenceGrid& ref) {
  const auto occupied = grid.occupied();
  ASSERT_EQ(occupied.size(), ref.cells.size());
  std::size_t i = 0;
  for (const auto& [c, cell] : ref.cells) {
    ASSERT_EQ(occupied[i], static_cast<std::uint32_t>(c)) << "occupied list, entry " << i;
    EXPECT_EQ(grid.count(occupied[i]), cell.second) << "cell " << c;
    const Eigen::Vector3f mean = cell.first / static_cast<float>(cell.second);
    EXPECT_TRUE(same_bits(grid.mean_B(occupied[i]), mean))
        << "cell " << c << ": " << grid.mean_B(occupied[i]).transpose() << " vs " << mean.transpose();
    ++i;
  }
}

TEST(PointPipeline, FusionAndGridMatchTheObviousImplementationBitForBit) {
  const Scene scene;
  const std::vector<Point> ref_cloud = reference_fuse(scene.views, scene.set.torso_B);
  PointCloud cloud_B;
  cloud_B.points.push_back(Point{Eigen::Vector3f(9.0f, 9.0f, 9.0f), 1.0f, PointSource::kLidar});  // appended to
  const std::size_t dropped = fuse_to_base(scene.views, scene.set.torso_B, &cloud_B);
  std::size_t total = 0;
  for (const SensorFrameView& v : scene.views) total += v.points_S.size();
  EXPECT_EQ(dropped, total - ref_cloud.size());
  ASSERT_EQ(cloud_B.size(), ref_cloud.size() + 1);
  for (std::size_t i = 0; i < ref_cloud.size(); ++i) {
    const Point& a = cloud_B.points[i + 1];
    const Point& b = ref_cloud[i];
    ASSERT_TRUE(same_bits(a.p, b.p) || (!a.p.allFinite() && !b.p.allFinite())) << "point " << i;
    ASSERT_EQ(a.time_s, b.time_s);
    ASSERT_EQ(a.source, b.source);
  }
  cloud_B.points.erase(cloud_B.points.begin());

  for (const float voxel_m : {0.05f, 0.1f, 0.2f}) {
    SCOPED_TRACE(voxel_m);
    PointPipelineConfig cfg;
    cfg.voxel_m = voxel_m;
    const ReferenceGrid ref(ref_cloud, cfg.crop_B, voxel_m);
    ASSERT_GT(ref.cells.size(), 80u);
    auto rng = make_stream(5, 0, 0, StreamPurpose::kVoxelSampling);
    // the three ways in: a cloud, point by point (the sensor rig), frames fused straight in
    PointPipeline a(cfg), b(cfg), c(cfg);
    a.push_frame(cloud_B, rng);
    expect_grid_is_reference(a.grid(), ref);
    b.begin_frame();
    for (const Point& p : cloud_B.points) b.add_point_B(p.p);
    b.end_frame(rng);
    expect_grid_is_reference(b.grid(), ref);
    c.push_frames(scene.views, scene.set.torso_B, rng);
    expect_grid_is_reference(c.grid(), ref);
    // and again after a clear, with the grid's leftovers from a different frame
    c.push_frames(std::span<const SensorFrameView>(scene.views).first(1), scene.set.torso_B, rng);
    c.push_frames(scene.views, scene.set.torso_B, rng);
    expect_grid_is_reference(c.grid(), ref);
  }
}

std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  return h;
}

// Tokens and masks of 7 frames (of a moving scene) at the three voxel sizes, through push_frame and
// push_frames, hashed. The constants are what the pipeline produced at commit 1fd0c97, before the
// SIMD fusion and branch-free grid: the rewrite must not change a single bit (x86-64).
TEST(PointPipeline, TokensAreTheBytesOfThePipelineBeforeItsSimdRewrite) {
  Scene scene;
  std::uint64_t h_cloud = 1469598103934665603ull, h_stream = h_cloud;
  for (const float voxel_m : {0.05f, 0.1f, 0.2f}) {
    PointPipelineConfig cfg;
    cfg.voxel_m = voxel_m;
    PointPipeline a(cfg), b(cfg);
    auto ra = make_stream(11, 2, 3, StreamPurpose::kVoxelSampling), rb = ra;
    std::vector<float> tokens(cfg.token_count() * 4), mask(cfg.token_count());
    for (int frame = 0; frame < 7; ++frame) {
      std::array<SensorFrameView, 4> views = scene.views;
      for (SensorFrameView& v : views) {
        v.T_BS = Eigen::Translation3f(0.01f * static_cast<float>(frame), 0.0f, 0.0f) *
                 Eigen::AngleAxisf(0.05f * static_cast<float>(frame), Eigen::Vector3f::UnitZ()) * v.T_BS;
      }
      PointCloud cloud_B;
      fuse_to_base(views, scene.set.torso_B, &cloud_B);
      a.push_frame(cloud_B, ra);
      b.push_frames(views, scene.set.torso_B, rb);
      a.write_tokens(tokens.data(), mask.data());
      h_cloud = fnv1a(tokens.data(), tokens.size() * sizeof(float), h_cloud);
      h_cloud = fnv1a(mask.data(), mask.size() * sizeof(float), h_cloud);
      b.write_tokens(tokens.data(), mask.data());
      h_stream = fnv1a(tokens.data(), tokens.size() * sizeof(float), h_stream);
      h_stream = fnv1a(mask.data(), mask.size() * sizeof(float), h_stream);
    }
  }
  EXPECT_EQ(h_cloud, h_stream);
  EXPECT_EQ(h_cloud, 0x608abae69c32491dull) << std::hex << h_cloud;
}

}  // namespace
}  // namespace unipoint
