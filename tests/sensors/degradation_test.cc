#include "sensors/degradation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unipoint {
namespace {

PointCloud cloud_of(std::size_t lidar, std::size_t front, std::size_t rear) {
  PointCloud c;
  auto add = [&](std::size_t n, PointSource s) {
    for (std::size_t i = 0; i < n; ++i)
      c.points.push_back({Eigen::Vector3f(0.1f * float(i % 10), 0.0f, -0.8f), 0.0f, s});
  };
  add(lidar, PointSource::kLidar);
  add(front, PointSource::kCameraFront);
  add(rear, PointSource::kCameraRear);
  return c;
}

std::size_t count_source(const PointCloud& c, PointSource s) {
  return static_cast<std::size_t>(std::count_if(c.points.begin(), c.points.end(),
                                                [s](const Point& p) { return p.source == s; }));
}

TEST(Degradation, DropoutRateOverManyFrames) {
  auto rng = make_stream(1, 0, 0, StreamPurpose::kPointDropout);
  std::size_t kept = 0, total = 0;
  for (int f = 0; f < 50; ++f) {
    PointCloud c = cloud_of(4000, 0, 0);
    total += c.size();
    apply_dropout(0.04f, rng, &c);
    kept += c.size();
  }
  EXPECT_NEAR(1.0 - double(kept) / double(total), 0.04, 0.002);
}

TEST(Degradation, OutliersPerSourceInsideTheCropBox) {
  auto rng = make_stream(1, 0, 0, StreamPurpose::kPointOutliers);
  PointCloud c = cloud_of(1000, 500, 0);
  const BoxB crop = paper_crop_box_B();
  add_outliers(0.04f, crop, rng, &c);
  EXPECT_EQ(c.size(), 1000u + 500u + 40u + 20u);
  EXPECT_EQ(count_source(c, PointSource::kLidar), 1040u);
  EXPECT_EQ(count_source(c, PointSource::kCameraFront), 520u);
  EXPECT_EQ(count_source(c, PointSource::kCameraRear), 0u);
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  for (std::size_t i = 1500; i < c.size(); ++i) {
    EXPECT_TRUE(crop.contains(c.points[i].p));
    mean += c.points[i].p;
  }
  mean /= 60.0f;
  // uniform in the box: the mean is near the box centre (0.1, 0, -0.6), sd of mean ~0.09 m in x
  EXPECT_NEAR(mean.x(), 0.1f, 0.35f);
  EXPECT_NEAR(mean.z(), -0.6f, 0.25f);
}

TEST(Degradation, NoiseSigmaMeasured) {
  auto rng = make_stream(1, 0, 0, StreamPurpose::kPointNoise);
  PointCloud c = cloud_of(30000, 0, 0);
  const PointCloud clean = c;
  apply_noise(0.02f, rng, &c);
  double sum2 = 0;
  for (std::size_t i = 0; i < c.size(); ++i) sum2 += (c.points[i].p - clean.points[i].p).squaredNorm();
  EXPECT_NEAR(std::sqrt(sum2 / (3.0 * c.size())), 0.02, 0.0005);
}

TEST(Degradation, FailedModalityRemovesExactlyItsOwnPoints) {
  DegradationConfig cfg;
  cfg.lidar_off = true;
  auto streams = DegradationStreams::make(1, 2, 3);
  PointCloud c = cloud_of(1000, 600, 400);
  degrade_cloud(cfg, paper_crop_box_B(), &streams, &c);
  EXPECT_EQ(count_source(c, PointSource::kLidar), 0u) << "a LiDAR outlier survived its failure";
  EXPECT_GT(count_source(c, PointSource::kCameraFront), 550u);
  EXPECT_GT(count_source(c, PointSource::kCameraRear), 360u);
}

TEST(Degradation, StreamsAreIndependent) {
  // turning outliers off must not change which points the dropout removes
  DegradationConfig with, without;
  without.outlier_fraction = 0.0f;
  with.noise_sigma_m = without.noise_sigma_m = 0.0f;
  auto s1 = DegradationStreams::make(5, 0, 0);
  auto s2 = DegradationStreams::make(5, 0, 0);
  PointCloud a = cloud_of(2000, 0, 0), b = cloud_of(2000, 0, 0);
  for (std::size_t i = 0; i < a.size(); ++i) a.points[i].time_s = b.points[i].time_s = float(i);
  degrade_cloud(with, paper_crop_box_B(), &s1, &a);
  degrade_cloud(without, paper_crop_box_B(), &s2, &b);
  ASSERT_EQ(a.size(), b.size() + static_cast<std::size_t>(std::lround(0.04 * b.size())));
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_EQ(a.points[i].time_s, b.points[i].time_s);
}

TEST(Degradation, BlockedSectorRemovesOnlyThatAzimuth) {
  std::vector<Point> pts;
  for (int deg = -180; deg < 180; deg += 10) {
    const float a = float(deg) * float(M_PI / 180.0);
    pts.push_back({Eigen::Vector3f(std::cos(a), std::sin(a), 0.0f), 0.0f, PointSource::kLidar});
  }
  remove_azimuth_sector(180.0f, 60.0f, &pts);  // [150, 210] deg, across the +-180 seam
  EXPECT_EQ(pts.size(), 36u - 7u);
  for (const Point& p : pts) EXPECT_LT(std::abs(std::atan2(p.p.y(), p.p.x())), 150.0 * M_PI / 180.0 - 1e-4);
  remove_azimuth_sector(0.0f, 360.0f, &pts);
  EXPECT_TRUE(pts.empty());
}

TEST(Degradation, FrameLagReturnsThePreviousFrame) {
  FrameLagBuffer buf(1);
  EXPECT_EQ(buf.get(0), nullptr);
  buf.push({{Eigen::Vector3f(1, 0, 0), 0.00f, PointSource::kLidar}});
  EXPECT_EQ(buf.get(1), nullptr) << "no previous frame yet";
  buf.push({{Eigen::Vector3f(2, 0, 0), 0.05f, PointSource::kLidar}});
  buf.push({{Eigen::Vector3f(3, 0, 0), 0.10f, PointSource::kLidar}});
  EXPECT_FLOAT_EQ(buf.get(0)->front().p.x(), 3.0f);
  EXPECT_FLOAT_EQ(buf.get(1)->front().p.x(), 2.0f);
  EXPECT_EQ(buf.get(2), nullptr);
}

TEST(Degradation, ConfigRangesChecked) {
  EXPECT_THROW(read_degradation_config(ConfigNode::parse("dropout: 1.5\n", "d.yaml")), ConfigError);
  EXPECT_THROW(read_degradation_config(ConfigNode::parse("drop_out: 0.1\n", "d.yaml")), ConfigError);
  EXPECT_FLOAT_EQ(read_degradation_config(ConfigNode::parse("dropout: 0.25\n", "d.yaml")).dropout, 0.25f);
}

}  // namespace
}  // namespace unipoint

namespace unipoint {
namespace {

// Streaming the points one by one gives exactly degrade_cloud()'s survivors, noise and outliers.
TEST(Degradation, StreamingEqualsTheWholeCloudChain) {
  PointCloud cloud = cloud_of(3000, 1500, 1200);
  for (std::size_t i = 0; i < cloud.points.size(); ++i) cloud.points[i].time_s = 0.001f * float(i % 37);
  DegradationConfig c;  // noise, dropout and outliers at the paper's values
  c.camera_rear_off = true;
  const BoxB crop = paper_crop_box_B();
  for (int trial = 0; trial < 2; ++trial) {
    if (trial == 1) c = DegradationConfig{};  // all on, nothing off
    auto a = DegradationStreams::make(4, 1, 2), b = DegradationStreams::make(4, 1, 2);
    PointCloud whole = cloud;
    degrade_cloud(c, crop, &a, &whole);
    StreamingDegrader stream(c, crop, &b);
    std::vector<Point> streamed;
    for (Point p : cloud.points) {
      if (stream.apply(&p)) streamed.push_back(p);
    }
    stream.outliers(&streamed);
    ASSERT_EQ(streamed.size(), whole.points.size()) << trial;
    for (std::size_t i = 0; i < streamed.size(); ++i) {
      ASSERT_EQ(streamed[i].p, whole.points[i].p) << trial << " point " << i;
      ASSERT_EQ(streamed[i].time_s, whole.points[i].time_s);
      ASSERT_EQ(streamed[i].source, whole.points[i].source);
    }
  }
}

}  // namespace
}  // namespace unipoint
