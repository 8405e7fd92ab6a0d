#include "sensors/lidar_jt128.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace unipoint {
namespace {

using ::testing::HasSubstr;

TEST(LidarJt128, ChannelTableHas128ChannelsSpanningTheDome) {
  const auto channels = load_lidar_channels(default_jt128_channel_file());
  ASSERT_EQ(channels.size(), 128u);
  float lo = 90, hi = -90;
  for (const auto& c : channels) {
    lo = std::min(lo, c.elevation_deg);
    hi = std::max(hi, c.elevation_deg);
    EXPECT_GE(c.fire_time_s, 0.0f);
    EXPECT_LT(c.fire_time_s, 1.0f / 9000.0f) << "a channel fires outside its column";
  }
  EXPECT_NEAR(lo, -5.0f, 1.0f);  // the dome's lower edge, about -5 deg
  EXPECT_NEAR(hi, 89.0f, 3.0f);  // and its top, about +89 deg
}

TEST(LidarJt128, PatternCountsAndGeometryMatchTheConfig) {
  const auto channels = load_lidar_channels(default_jt128_channel_file());
  for (double rate : {20.0, 10.0}) {
    Jt128Config cfg;
    cfg.rate_hz = rate;
    const LidarRayPattern p = make_jt128_pattern(cfg, channels);
    const int columns = rate == 20.0 ? 450 : 900;  // 0.8 deg and 0.4 deg columns
    EXPECT_EQ(cfg.columns_per_frame(), columns);
    ASSERT_EQ(p.size(), static_cast<std::size_t>(columns) * 128u);
    EXPECT_TRUE(std::is_sorted(p.time_s.begin(), p.time_s.end()));
    EXPECT_LT(p.time_s.back(), 1.0 / rate) << "rays must fire within their frame";
    for (std::size_t i = 0; i < p.size(); i += 97) {
      const Eigen::Vector3f& d = p.direction_S[i];
      EXPECT_NEAR(d.norm(), 1.0f, 1e-5f);
      const float el = std::asin(d.z()) * 180.0f / static_cast<float>(M_PI);
      EXPECT_NEAR(el, channels[p.channel[i]].elevation_deg, 1e-3f);
      const float az = std::atan2(d.y(), d.x()) * 180.0f / static_cast<float>(M_PI);
      const double expected_az = p.column[i] * (360.0 / columns) + channels[p.channel[i]].azimuth_offset_deg;
      const double diff = std::remainder(az - expected_az, 360.0);
      EXPECT_NEAR(diff, 0.0, 1e-3);
    }
  }
  Jt128Config ten;
  ten.rate_hz = 10.0;
  EXPECT_EQ(make_jt128_pattern(ten, channels).size(), 115200u);  // the datasheet's frame
}

TEST(LidarJt128, SubstepRangesPartitionTheFrame) {
  const auto channels = load_lidar_channels(default_jt128_channel_file());
  const LidarRayPattern p = make_jt128_pattern(Jt128Config{}, channels);
  // 5 ms physics substeps over one 50 ms frame: every ray cast exactly once, azimuth advancing
  std::size_t total = 0, expected_first = 0;
  for (int k = 0; k < 10; ++k) {
    const auto [first, last] = p.rays_between(0.005f * k, 0.005f * (k + 1));
    EXPECT_EQ(first, expected_first);
    expected_first = last;
    total += last - first;
    // a 5 ms substep of a 20 Hz sweep covers 36 deg of azimuth
    if (last > first) {
      for (std::size_t i = first; i < last; ++i) {
        EXPECT_GE(p.time_s[i], 0.005f * k);
        EXPECT_LT(p.time_s[i], 0.005f * (k + 1));
      }
      const int col_span = p.column[last - 1] - p.column[first];
      EXPECT_NEAR(col_span * 0.8, 36.0, 1.6);
    }
  }
  EXPECT_EQ(total, p.size());
}

TEST(LidarJt128, RangeNoiseQuantizationAndLimits) {
  Jt128Config cfg;
  auto rng = make_stream(1, 0, 0, StreamPurpose::kLidarNoise);
  EXPECT_FALSE(measure_lidar_range(cfg, 0.05f, rng).has_value());
  EXPECT_FALSE(measure_lidar_range(cfg, 31.0f, rng).has_value());
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const float r = *measure_lidar_range(cfg, 5.0f, rng);
    const float q = r / cfg.range_quantum_m;
    ASSERT_NEAR(q, std::round(q), 1e-2f) << "not on the 4 mm grid";
    sum += r - 5.0;
    sum2 += (r - 5.0) * (r - 5.0);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.001);
  // quantization adds q^2/12 to the variance
  EXPECT_NEAR(std::sqrt(sum2 / n), std::sqrt(0.01 * 0.01 + 0.004 * 0.004 / 12.0), 0.0005);
}

TEST(LidarJt128, CalibrationJitterStaysWithinBounds) {
  const auto nominal = load_lidar_channels(default_jt128_channel_file());
  auto rng = make_stream(2, 0, 0, StreamPurpose::kLidarNoise);
  const auto jittered = jitter_channels(nominal, 0.2f, rng);
  float max_dev = 0;
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    const float d = std::abs(jittered[i].elevation_deg - nominal[i].elevation_deg);
    EXPECT_LE(d, 0.2f);
    max_dev = std::max(max_dev, d);
  }
  EXPECT_GT(max_dev, 0.1f) << "jitter had no effect";
}

TEST(LidarJt128, BadChannelTableNamesFileLineAndField) {
  const auto path = std::filesystem::temp_directory_path() / "unipoint_bad_channels.csv";
  std::ofstream(path) << "channel,elev_mean_deg,elev_min_deg,elev_max_deg,az_offset_mean_deg,firetime_us\n"
                      << "1,-4.4,-4.9,-3.8,-1.9,95.1\n"
                      << "2,high,-3.7,-3.0,-10.6,23.2\n";
  try {
    load_lidar_channels(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string() + ":3: field 'elev_mean_deg': expected a number, got 'high'"));
  }
  std::filesystem::remove(path);
  EXPECT_THROW(load_lidar_channels("/nonexistent/channels.csv"), std::runtime_error);
}

TEST(LidarJt128, ConfigRejectsUnsupportedRate) {
  const auto node = ConfigNode::parse("rate_hz: 15\n", "lidar.yaml");
  try {
    read_jt128_config(node);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("lidar.yaml:1:10: key 'rate_hz': expected 10 or 20"));
  }
}

}  // namespace
}  // namespace unipoint
