// The height map's degradation against the numbers it is configured with: the lost fraction and
// what a lost sample reads, the outliers' count and range, and streams that repeat themselves.

#include "sensors/height_map_degradation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace unipoint {
namespace {

constexpr float kMissing_m = -4.0f, kOutlierMin_m = -1.4f, kOutlierMax_m = 0.2f;
constexpr float kGround_m = -0.9f;  // flat ground under a standing base
constexpr std::size_t kSamples = 100000;

DegradationConfig only(float dropout, float outliers) {
  DegradationConfig c;
  c.dropout = dropout;
  c.outlier_fraction = outliers;
  return c;
}

std::vector<float> degraded(const DegradationConfig& c, std::uint64_t step_key,
                            HeightMapDegradationCounts* counts = nullptr) {
  std::vector<float> h(kSamples, kGround_m);
  HeightMapStreams rng = HeightMapStreams::make(3, 1, step_key);
  const HeightMapDegradationCounts n =
      degrade_height_map(c, kMissing_m, kOutlierMin_m, kOutlierMax_m, &rng, h.data(), h.size());
  if (counts) *counts = n;
  return h;
}

TEST(HeightMapDegradation, DropoutLosesItsFractionOfSamplesWhichReadAsMissedRays) {
  HeightMapDegradationCounts n;
  const std::vector<float> h = degraded(only(0.25f, 0.0f), 7, &n);
  const auto missing = static_cast<std::size_t>(std::count(h.begin(), h.end(), kMissing_m));
  const auto intact = static_cast<std::size_t>(std::count(h.begin(), h.end(), kGround_m));
  EXPECT_EQ(missing, n.lost);
  EXPECT_EQ(missing + intact, kSamples);  // nothing else is touched
  // binomial(1e5, 0.25): sd 137; 4.5 sd
  EXPECT_NEAR(static_cast<double>(missing), 0.25 * kSamples, 620.0);
  EXPECT_EQ(n.outliers, 0u);
}

TEST(HeightMapDegradation, OutliersAreTheirFractionOfTheSamplesLeftAndSpanTheCropBoxHeight) {
  HeightMapDegradationCounts n;
  const std::vector<float> h = degraded(only(0.5f, 0.1f), 8, &n);
  EXPECT_EQ(n.outliers, static_cast<std::size_t>(std::lround(0.1 * static_cast<double>(kSamples - n.lost))));
  double sum = 0, lo = 1e9, hi = -1e9;
  std::size_t changed = 0;
  for (float v : h) {
    if (v == kGround_m || v == kMissing_m) continue;
    ++changed;
    sum += v;
    lo = std::min(lo, static_cast<double>(v));
    hi = std::max(hi, static_cast<double>(v));
  }
  // drawn with replacement over 1e5 samples: ~n^2 / 2e5 = 125 of ~5,000 draws land twice
  EXPECT_LE(changed, n.outliers);
  EXPECT_GT(changed, n.outliers - 300);
  EXPECT_GE(lo, kOutlierMin_m);
  EXPECT_LE(hi, kOutlierMax_m);
  EXPECT_LT(lo, kOutlierMin_m + 0.01);
  EXPECT_GT(hi, kOutlierMax_m - 0.01);
  // uniform on [-1.4, 0.2]: mean -0.6, sd of the mean 0.46 / sqrt(5000) = 0.0065
  EXPECT_NEAR(sum / static_cast<double>(changed), 0.5 * (kOutlierMin_m + kOutlierMax_m), 0.03);
}

TEST(HeightMapDegradation, NoRatesLeaveTheMapAndTheStreamsRepeatThemselves) {
  const std::vector<float> clean = degraded(only(0.0f, 0.0f), 9);
  EXPECT_EQ(std::count(clean.begin(), clean.end(), kGround_m), static_cast<long>(kSamples));
  EXPECT_EQ(degraded(only(0.04f, 0.04f), 9), degraded(only(0.04f, 0.04f), 9));
  EXPECT_NE(degraded(only(0.04f, 0.04f), 9), degraded(only(0.04f, 0.04f), 10));
  // common random numbers: one uniform per sample, so a higher dropout loses a superset
  const std::vector<float> low = degraded(only(0.1f, 0.0f), 11), high = degraded(only(0.3f, 0.0f), 11);
  for (std::size_t k = 0; k < kSamples; ++k) {
    if (low[k] == kMissing_m) {
      ASSERT_EQ(high[k], kMissing_m) << k;
    }
  }
}

}  // namespace
}  // namespace unipoint
