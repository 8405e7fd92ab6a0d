#include "sensors/degradation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "sensors/fast_normal.h"
#include "sensors/frame_lag_buffer.h"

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

namespace unipoint {
namespace {

// Points far outside the crop box (x = 5 m, beyond the 1.3 m + reach) among those inside.
PointCloud with_far_points(const PointCloud& near, std::size_t far_every) {
  PointCloud c;
  for (std::size_t i = 0; i < near.points.size(); ++i) {
    c.points.push_back(near.points[i]);
    if (i % far_every == 0) {
      Point far = near.points[i];
      far.p.x() = 5.0f + 0.01f * float(i % 7);
      c.points.push_back(far);
    }
  }
  return c;
}

// The outlier rate is per point inside the crop box: points outside it do not add outliers.
TEST(Degradation, OutliersAreAFractionOfThePointsInTheCropBox) {
  const BoxB crop = paper_crop_box_B();
  PointCloud c = with_far_points(cloud_of(1000, 500, 0), 1);  // as many points outside as inside
  ASSERT_EQ(c.size(), 3000u);
  auto rng = make_stream(1, 0, 0, StreamPurpose::kPointOutliers);
  add_outliers(0.04f, crop, rng, &c);
  EXPECT_EQ(count_source(c, PointSource::kLidar), 2000u + 40u);
  EXPECT_EQ(count_source(c, PointSource::kCameraFront), 1000u + 20u);
  // the streaming chain counts the same way, after dropout and noise
  DegradationConfig cfg;
  auto streams = DegradationStreams::make(2, 0, 0);
  StreamingDegrader d(cfg, crop, &streams);
  std::size_t in_box = 0;
  std::vector<Point> kept;
  for (Point p : with_far_points(cloud_of(20000, 0, 0), 1).points) {
    if (!d.apply(&p)) continue;
    in_box += crop.contains(p.p);
    kept.push_back(p);
  }
  const std::size_t before = kept.size();
  d.outliers(&kept);
  EXPECT_EQ(kept.size() - before, static_cast<std::size_t>(std::lround(0.04 * double(in_box))));
  EXPECT_LT(in_box, 20000u) << "dropout removed some";
}

// The operators leave points out of reach of the crop box as measured and draw nothing for them:
// the points in reach get the same dropout and noise with or without far points among them
// (full casting returns those, crop-aware casting does not).
TEST(Degradation, PointsOutOfReachOfTheCropBoxAreLeftAsMeasuredWithNoDraws) {
  const BoxB crop = paper_crop_box_B();
  DegradationConfig cfg;  // the paper's noise, dropout and outliers
  EXPECT_FLOAT_EQ(cfg.reach_m(), 4.0f * cfg.noise_sigma_m);
  const PointCloud near = cloud_of(3000, 1000, 1000);
  const PointCloud mixed = with_far_points(near, 3);
  for (int streaming = 0; streaming < 2; ++streaming) {
    auto sa = DegradationStreams::make(7, 1, 0), sb = DegradationStreams::make(7, 1, 0);
    PointCloud a = near, b = mixed;
    if (streaming) {
      for (auto [cloud, s] : {std::pair{&a, &sa}, {&b, &sb}}) {
        StreamingDegrader d(cfg, crop, s);
        std::vector<Point> out;
        for (Point p : cloud->points) {
          if (d.apply(&p)) out.push_back(p);
        }
        d.outliers(&out);
        cloud->points = std::move(out);
      }
    } else {
      degrade_cloud(cfg, crop, &sa, &a);
      degrade_cloud(cfg, crop, &sb, &b);
    }
    std::vector<Point> b_near;
    std::size_t far = 0;
    for (const Point& p : b.points) {
      if (p.p.x() >= 5.0f) {
        ++far;
        // exactly as measured: x = 5 + 0.01 k, y = 0, z = -0.8
        EXPECT_EQ(p.p.y(), 0.0f);
        EXPECT_EQ(p.p.z(), -0.8f);
      } else {
        b_near.push_back(p);
      }
    }
    EXPECT_EQ(far, mixed.size() - near.size()) << "no far point dropped";
    ASSERT_EQ(b_near.size(), a.points.size()) << streaming;
    for (std::size_t i = 0; i < b_near.size(); ++i) {
      ASSERT_EQ(b_near[i].p, a.points[i].p) << streaming << " point " << i;
      ASSERT_EQ(b_near[i].source, a.points[i].source);
    }
    EXPECT_NE(a.points.front().p.y(), 0.0f) << "noise acted in reach";
  }
}

}  // namespace
}  // namespace unipoint

namespace unipoint {
namespace {

// The sensors' ziggurat draws (seeded stream and counter-based) against the standard normal:
// moments, the mass beyond 1, 2, 3 and 3.6 sigma (the last is in the ziggurat's tail), and a
// histogram of 0.25-sigma bins against the normal's CDF.
void check_standard_normal(const std::function<double()>& draw, const char* what) {
  const int n = 2'000'000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond[4] = {};
  const double limits[4] = {1.0, 2.0, 3.0, 3.6};
  std::vector<int> bins(32, 0);  // [-4, 4) in 0.25 steps
  for (int i = 0; i < n; ++i) {
    const double x = draw();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    for (int k = 0; k < 4; ++k) beyond[k] += std::abs(x) > limits[k];
    const int b = static_cast<int>(std::floor((x + 4.0) / 0.25));
    if (b >= 0 && b < 32) ++bins[static_cast<std::size_t>(b)];
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.003) << what;
  EXPECT_NEAR(var, 1.0, 0.004) << what;
  EXPECT_NEAR(sum4 / n, 3.0, 0.03) << what;  // kurtosis
  for (int k = 0; k < 4; ++k) {
    const double expected = std::erfc(limits[k] / std::sqrt(2.0));
    // 5 binomial standard deviations
    EXPECT_NEAR(double(beyond[k]) / n, expected, 5.0 * std::sqrt(expected / n)) << what << " beyond " << limits[k];
  }
  double chi2 = 0;
  for (int b = 0; b < 32; ++b) {
    const double lo = -4.0 + 0.25 * b, hi = lo + 0.25;
    const double p = 0.5 * (std::erfc(-hi / std::sqrt(2.0)) - std::erfc(-lo / std::sqrt(2.0)));
    const double e = p * n;
    chi2 += (bins[static_cast<std::size_t>(b)] - e) * (bins[static_cast<std::size_t>(b)] - e) / e;
  }
  // 31 degrees of freedom: the 99.9th percentile is 61
  EXPECT_LT(chi2, 61.0) << what;
}

// A benchmark refuses to resume a run whose conditions changed by comparing fingerprints: each
// field of a condition's DegradationConfig must move it, alone.
TEST(Degradation, EveryFieldEntersTheFingerprint) {
  const DegradationConfig base;
  const std::uint64_t h = fold_degradation_fingerprint(7, base);
  EXPECT_EQ(h, fold_degradation_fingerprint(7, base));
  EXPECT_NE(h, fold_degradation_fingerprint(8, base));
  const std::vector<std::pair<const char*, std::function<void(DegradationConfig&)>>> changes = {
      {"noise_sigma_m", [](DegradationConfig& d) { d.noise_sigma_m = 0.03f; }},
      {"dropout", [](DegradationConfig& d) { d.dropout = 0.05f; }},
      {"outlier_fraction", [](DegradationConfig& d) { d.outlier_fraction = 0.05f; }},
      {"max_frame_lag", [](DegradationConfig& d) { d.max_frame_lag = 2; }},
      {"lidar_off", [](DegradationConfig& d) { d.lidar_off = true; }},
      {"camera_front_off", [](DegradationConfig& d) { d.camera_front_off = true; }},
      {"camera_rear_off", [](DegradationConfig& d) { d.camera_rear_off = true; }},
      {"lidar_blocked_center_deg", [](DegradationConfig& d) { d.lidar_blocked_center_deg = 90.0f; }},
      {"lidar_blocked_width_deg", [](DegradationConfig& d) { d.lidar_blocked_width_deg = 30.0f; }},
  };
  std::vector<std::uint64_t> seen{h};
  for (const auto& [name, change] : changes) {
    DegradationConfig d = base;
    change(d);
    const std::uint64_t g = fold_degradation_fingerprint(7, d);
    for (std::uint64_t other : seen) EXPECT_NE(g, other) << name;
    seen.push_back(g);
  }
}

TEST(FastNormal, ZigguratDrawsAreStandardNormal) {
  auto rng = make_stream(3, 0, 0, StreamPurpose::kPointNoise);
  check_standard_normal([&] { return fast_standard_normal(rng); }, "stream");
  std::uint64_t i = 0;
  check_standard_normal([&] { return keyed_standard_normal(draw_key(42, 7, i++)); }, "keyed");
  // keyed draws are pure functions of the key
  EXPECT_EQ(keyed_standard_normal(draw_key(42, 7, 5)), keyed_standard_normal(draw_key(42, 7, 5)));
  EXPECT_NE(keyed_standard_normal(draw_key(42, 7, 5)), keyed_standard_normal(draw_key(42, 8, 5)));
}

}  // namespace
}  // namespace unipoint
