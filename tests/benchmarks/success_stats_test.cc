#include "benchmarks/success_stats.h"

#include <gtest/gtest.h>

namespace unipoint {
namespace {

TEST(SuccessStats, WilsonMatchesHandComputedValues) {
  // 8/10: centre (0.8 + z^2/20) / (1 + z^2/10), half-width z sqrt(0.016 + z^2/400) / (1 + z^2/10)
  const RateEstimate a = wilson_interval(8, 10);
  EXPECT_DOUBLE_EQ(a.rate, 0.8);
  EXPECT_NEAR(a.low, 0.4902, 1e-4);
  EXPECT_NEAR(a.high, 0.9433, 1e-4);
  // 0/20: the interval still has width (the normal approximation would give [0, 0])
  const RateEstimate b = wilson_interval(0, 20);
  EXPECT_DOUBLE_EQ(b.low, 0.0);
  EXPECT_NEAR(b.high, 0.1611, 1e-4);
  // 4990/5000, the paper's cell size
  const RateEstimate c = wilson_interval(4990, 5000);
  EXPECT_NEAR(c.low, 0.99632, 1e-4);
  EXPECT_NEAR(c.high, 0.99891, 1e-4);
  const RateEstimate none = wilson_interval(0, 0);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 1.0);
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
}

TEST(SuccessStats, McNemarMatchesTheExactBinomialTail) {
  // hand-computed: 2 * sum_{i <= min} C(n, i) / 2^n
  EXPECT_NEAR(mcnemar_exact_p(0, 5), 2.0 / 32.0, 1e-12);
  EXPECT_NEAR(mcnemar_exact_p(1, 9), 2.0 * 11.0 / 1024.0, 1e-12);
  EXPECT_EQ(mcnemar_exact_p(9, 1), mcnemar_exact_p(1, 9)) << "two-sided: symmetric";
  EXPECT_NEAR(mcnemar_exact_p(2, 8), 2.0 * 56.0 / 1024.0, 1e-12);
  EXPECT_EQ(mcnemar_exact_p(3, 3), 1.0) << "clipped at 1";
  EXPECT_EQ(mcnemar_exact_p(0, 0), 1.0) << "no discordant pair: no evidence";
  // beyond doubles' reach for C(n, i) and 2^n (Python's exact math.comb gave these)
  EXPECT_NEAR(mcnemar_exact_p(400, 500), 0.0009564441369189461, 1e-12);
  EXPECT_NEAR(mcnemar_exact_p(1000, 1100), 0.030720707864242296, 1e-10);
}

}  // namespace
}  // namespace unipoint
