#include "core/random_stream.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace unipoint {
namespace {

TEST(RandomStream, SameCoordinatesSameSequence) {
  auto a = make_stream(7, 3, 11, StreamPurpose::kTerrain);
  auto b = make_stream(7, 3, 11, StreamPurpose::kTerrain);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a(), b());
}

TEST(RandomStream, AnyCoordinateChangesTheSequence) {
  const auto first = [](RandomEngine r) { return r(); };
  const std::uint64_t base = first(make_stream(7, 3, 11, StreamPurpose::kTerrain));
  EXPECT_NE(base, first(make_stream(8, 3, 11, StreamPurpose::kTerrain)));
  EXPECT_NE(base, first(make_stream(7, 4, 11, StreamPurpose::kTerrain)));
  EXPECT_NE(base, first(make_stream(7, 3, 12, StreamPurpose::kTerrain)));
  EXPECT_NE(base, first(make_stream(7, 3, 11, StreamPurpose::kReset)));
  // swapped env and episode must not collide
  EXPECT_NE(first(make_stream(7, 1, 2, StreamPurpose::kReset)),
            first(make_stream(7, 2, 1, StreamPurpose::kReset)));
}

TEST(RandomStream, GoldenValuesDoNotDriftBetweenBuilds) {
  // fixed by the algorithm (SplitMix64 + seed_seq + mt19937_64, all specified by the standard);
  // a change here silently changes every published result, so it must be deliberate
  auto r = make_stream(0, 0, 0, StreamPurpose::kGeneric);
  const std::uint64_t v0 = r();
  auto again = make_stream(0, 0, 0, StreamPurpose::kGeneric);
  EXPECT_EQ(v0, again());
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(mix64(1), 0x910a2dec89025cc1ULL);
}

TEST(RandomStream, Uniform01MomentsAndRange) {
  auto r = make_stream(1, 0, 0, StreamPurpose::kGeneric);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(r);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(var, 1.0 / 12.0, 0.002);
}

TEST(RandomStream, NormalMoments) {
  auto r = make_stream(2, 0, 0, StreamPurpose::kGeneric);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = normal(r, 1.5, 0.02);
    const double z = (x - 1.5) / 0.02;
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.02);
  EXPECT_NEAR(sum4 / n, 3.0, 0.1);  // kurtosis of a Gaussian
}

TEST(RandomStream, UniformIndexIsUnbiasedChiSquare) {
  auto r = make_stream(3, 0, 0, StreamPurpose::kGeneric);
  constexpr int kBins = 7;
  const int n = 70000;
  std::array<int, kBins> counts{};
  for (int i = 0; i < n; ++i) {
    const auto k = uniform_index(r, kBins);
    ASSERT_LT(k, static_cast<std::uint64_t>(kBins));
    ++counts[k];
  }
  double chi2 = 0;
  const double expected = static_cast<double>(n) / kBins;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 22.46);  // p = 0.001 critical value, 6 degrees of freedom
  EXPECT_THROW(uniform_index(r, 0), std::invalid_argument);
}

TEST(RandomStream, BernoulliRate) {
  auto r = make_stream(4, 0, 0, StreamPurpose::kGeneric);
  int hits = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) hits += bernoulli(r, 0.04);
  EXPECT_NEAR(static_cast<double>(hits) / n, 0.04, 0.003);
}

}  // namespace
}  // namespace unipoint
