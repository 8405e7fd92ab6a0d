// The depth-CNN images' degradation against the numbers it is configured with: the dropped
// fraction, the noise's sigma, the outliers' count and range, a failed camera, and streams that
// stay independent of each other.

#include "sensors/depth_image_degradation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unipoint {
namespace {

constexpr float kMinDepth_m = 0.18f, kMaxDepth_m = 3.0f;

// 88 x 64 at 1.5 m, with the D435i's left invalid band: the first 9 columns read 0.
DepthImage test_image() {
  DepthImage img;
  img.width = 88;
  img.height = 64;
  img.depth_m.assign(88 * 64, 1.5f);
  for (int v = 0; v < 64; ++v)
    for (int u = 0; u < 9; ++u) img.depth_m[static_cast<std::size_t>(v * 88 + u)] = 0.0f;
  return img;
}

std::size_t valid_pixels(const DepthImage& img) {
  std::size_t n = 0;
  for (float z : img.depth_m) n += z > 0.0f;
  return n;
}

DegradationConfig only(float noise, float dropout, float outliers) {
  DegradationConfig c;
  c.noise_sigma_m = noise;
  c.dropout = dropout;
  c.outlier_fraction = outliers;
  return c;
}

DepthImage degraded(const DegradationConfig& c, bool off = false, std::uint64_t episode = 3) {
  DepthImage img = test_image();
  DegradationStreams rng = make_depth_image_streams(1, 2, episode);
  degrade_depth_image(c, off, kMinDepth_m, kMaxDepth_m, &rng, &img);
  return img;
}

TEST(DepthImageDegradation, OperatorsOffLeaveTheImageAsFormed) {
  EXPECT_EQ(degraded(only(0, 0, 0)).depth_m, test_image().depth_m);
}

TEST(DepthImageDegradation, FailedCameraLeavesNoValidPixel) {
  EXPECT_EQ(valid_pixels(degraded(only(0.02f, 0.04f, 0.04f), /*off=*/true)), 0u);
}

TEST(DepthImageDegradation, DropoutRemovesItsFractionOfTheValidPixels) {
  const DepthImage in = test_image(), out = degraded(only(0, 0.25f, 0));
  std::size_t dropped = 0;
  for (std::size_t k = 0; k < in.depth_m.size(); ++k) {
    if (in.depth_m[k] == 0.0f) {
      EXPECT_EQ(out.depth_m[k], 0.0f) << "an invalid pixel stays invalid";
    } else if (out.depth_m[k] == 0.0f) {
      ++dropped;
    } else {
      EXPECT_EQ(out.depth_m[k], in.depth_m[k]) << "a kept pixel is untouched without noise";
    }
  }
  // 5,056 valid pixels: the binomial's standard deviation is 0.6 %
  const double fraction = static_cast<double>(dropped) / static_cast<double>(valid_pixels(in));
  EXPECT_NEAR(fraction, 0.25, 0.02);
}

TEST(DepthImageDegradation, NoiseHasTheConfiguredSigmaAlongTheOpticalAxis) {
  const DepthImage in = test_image(), out = degraded(only(0.02f, 0, 0));
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < in.depth_m.size(); ++k) {
    if (in.depth_m[k] == 0.0f) continue;
    const double e = out.depth_m[k] - in.depth_m[k];
    sum += e;
    sum2 += e * e;
    ++n;
  }
  ASSERT_EQ(n, valid_pixels(in)) << "noise drops no pixel";
  const double mean = sum / static_cast<double>(n);
  const double sigma = std::sqrt(sum2 / static_cast<double>(n) - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.0015);    // 4.5 standard errors of the mean
  EXPECT_NEAR(sigma, 0.02, 0.001);   // 5 standard errors of the sigma
}

TEST(DepthImageDegradation, OutliersAreTheirFractionOfValidPixelsWithinTheEncodersRange) {
  const DepthImage in = test_image(), out = degraded(only(0, 0, 0.1f));
  const auto expected = static_cast<std::size_t>(std::lround(0.1 * static_cast<double>(valid_pixels(in))));
  std::size_t changed = 0;
  for (std::size_t k = 0; k < in.depth_m.size(); ++k) {
    if (out.depth_m[k] == in.depth_m[k]) continue;
    ++changed;
    EXPECT_GE(out.depth_m[k], kMinDepth_m);
    EXPECT_LE(out.depth_m[k], kMaxDepth_m);
  }
  // pixels are drawn with replacement: ~22 of 506 land twice on one pixel
  EXPECT_LE(changed, expected);
  EXPECT_GE(changed, expected * 9 / 10);
}

TEST(DepthImageDegradation, EachOperatorDrawsFromItsOwnStream) {
  // adding outliers changes only the outliers' pixels: the noise on every other pixel is the same
  const DepthImage noisy = degraded(only(0.02f, 0, 0)), both = degraded(only(0.02f, 0, 0.1f));
  std::size_t differ = 0;
  for (std::size_t k = 0; k < noisy.depth_m.size(); ++k) differ += noisy.depth_m[k] != both.depth_m[k];
  EXPECT_GT(differ, 400u);
  EXPECT_LE(differ, 506u);
  // the same episode gives the same image, another episode another one
  EXPECT_EQ(degraded(only(0.02f, 0.04f, 0.04f)).depth_m, degraded(only(0.02f, 0.04f, 0.04f)).depth_m);
  EXPECT_NE(degraded(only(0.02f, 0.04f, 0.04f), false, 4).depth_m,
            degraded(only(0.02f, 0.04f, 0.04f)).depth_m);
}

}  // namespace
}  // namespace unipoint
