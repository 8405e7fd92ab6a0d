#include "sensors/point_fusion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sensors/point_pipeline.h"
#include "sensors/synthetic_cloud.h"

namespace unipoint {
namespace {

TEST(PointFusion, EachSourceUsesItsOwnPoseAndTorsoPointsAreDropped) {
  // LiDAR 0.6 m above the base, pitched 30 deg down (rotation about y); camera 0.2 m ahead
  Eigen::Isometry3f T_BL = Eigen::Isometry3f::Identity();
  T_BL.translate(Eigen::Vector3f(0.0f, 0.0f, 0.6f));
  T_BL.rotate(Eigen::AngleAxisf(static_cast<float>(M_PI / 6), Eigen::Vector3f::UnitY()));
  Eigen::Isometry3f T_BC = Eigen::Isometry3f::Identity();
  T_BC.translate(Eigen::Vector3f(0.2f, 0.0f, 0.0f));

  std::vector<Point> lidar_S = {{Eigen::Vector3f(1.0f, 0.0f, 0.0f), 0.01f, PointSource::kLidar}};
  std::vector<Point> cam_S = {{Eigen::Vector3f(0.5f, 0.1f, -0.3f), 0.02f, PointSource::kCameraFront},
                              {Eigen::Vector3f(-0.2f, 0.0f, 0.1f), 0.02f, PointSource::kCameraFront}};
  const SensorFrameView frames[] = {{lidar_S, T_BL}, {cam_S, T_BC}};
  const BoxB torso_B{Eigen::Vector3f(-0.15f, -0.2f, -0.1f), Eigen::Vector3f(0.15f, 0.2f, 0.5f)};
  PointCloud cloud_B;
  const std::size_t dropped = fuse_to_base(frames, torso_B, &cloud_B);

  ASSERT_EQ(cloud_B.size(), 2u);
  EXPECT_EQ(dropped, 1u);  // the camera point at (0, 0, 0.1) is inside the torso
  // a unit ray along the LiDAR's x, pitched down 30 deg: (cos30, 0, 0.6 - sin30)
  EXPECT_TRUE(cloud_B.points[0].p.isApprox(Eigen::Vector3f(std::cos(M_PI / 6), 0.0f, 0.1f), 1e-5f));
  EXPECT_EQ(cloud_B.points[0].source, PointSource::kLidar);
  EXPECT_FLOAT_EQ(cloud_B.points[0].time_s, 0.01f);
  EXPECT_TRUE(cloud_B.points[1].p.isApprox(Eigen::Vector3f(0.7f, 0.1f, -0.3f), 1e-6f));
}

TEST(PointPipeline, CloudToTokensEndToEnd) {
  PointPipeline pipeline(PointPipelineConfig{});
  PointCloud cloud_B;
  // a flat floor 0.9 m below the base, 1 cm spacing: fills one z layer of the crop box
  for (float x = -1.095f; x < 1.3f; x += 0.01f)
    for (float y = -0.695f; y < 0.7f; y += 0.01f)
      cloud_B.points.push_back({Eigen::Vector3f(x, y, -0.9f), 0.0f, PointSource::kLidar});
  auto rng = make_stream(3, 0, 0, StreamPurpose::kVoxelSampling);
  EXPECT_EQ(pipeline.push_frame(cloud_B, rng), 24u * 14u);
  std::vector<float> tokens(400 * 4), mask(400);
  pipeline.write_tokens(tokens.data(), mask.data());
  int valid = 0;
  for (int t = 0; t < 400; ++t) {
    if (mask[t] == 0.0f) continue;
    ++valid;
    EXPECT_NEAR(tokens[4 * t + 2], -0.9f, 1e-5f);
    EXPECT_FLOAT_EQ(tokens[4 * t + 3], 1.0f);  // newest frame
  }
  EXPECT_EQ(valid, 80);  // one frame so far: 80 valid of 400
}

TEST(PointPipeline, ConfigErrorsNameTheKey) {
  const auto bad_voxel = ConfigNode::parse("voxel_m: 0.3\n", "pipe.yaml");
  try {
    read_point_pipeline_config(bad_voxel);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("does not divide the crop box"), std::string::npos)
        << e.what();
  }
  const auto unknown = ConfigNode::parse("crop_box: {ahead: 1.3, sideways: 0.7}\n", "pipe.yaml");
  EXPECT_THROW(read_point_pipeline_config(unknown), ConfigError);
  const auto ablation = ConfigNode::parse("voxel_m: 0.05\n", "pipe.yaml");
  EXPECT_EQ(PointPipeline(read_point_pipeline_config(ablation)).grid().dims(),
            Eigen::Vector3i(48, 28, 32));
}

}  // namespace
}  // namespace unipoint

namespace unipoint {
namespace {

// Fusing straight into the grid (push_frames) gives the tokens of fuse_to_base + push_frame.
TEST(PointPipeline, StreamingFusionGivesTheSameTokens) {
  const SyntheticSensorSet set = synthetic_sensor_set(8000, 3000);
  std::array<SensorFrameView, 3> views = set.views();
  views[1].T_BS = Eigen::Translation3f(0.1f, 0.0f, 0.2f) * Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitZ());
  PointPipeline a(PointPipelineConfig{}), b(PointPipelineConfig{});
  auto ra = make_stream(5, 0, 0, StreamPurpose::kVoxelSampling), rb = ra;
  std::vector<float> ta(400 * 4), ma(400), tb(400 * 4), mb(400);
  for (int frame = 0; frame < 6; ++frame) {
    PointCloud cloud_B;
    fuse_to_base(views, set.torso_B, &cloud_B);
    const std::size_t occ_a = a.push_frame(cloud_B, ra);
    const std::size_t occ_b = b.push_frames(views, set.torso_B, rb);
    ASSERT_EQ(occ_a, occ_b);
    ASSERT_GT(occ_a, 80u);
  }
  a.write_tokens(ta.data(), ma.data());
  b.write_tokens(tb.data(), mb.data());
  EXPECT_EQ(ta, tb);
  EXPECT_EQ(ma, mb);
}

}  // namespace
}  // namespace unipoint
