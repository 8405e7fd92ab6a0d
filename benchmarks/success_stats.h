#pragma once
// Success rates with honest uncertainty: the Wilson score interval, which stays inside [0, 1] and
// behaves at rates near 0 or 1 and at small n, where the normal approximation does not; and the
// exact McNemar test of paired outcomes (a condition's episodes against their nominal twins).

#include <cstddef>

namespace unipoint {

struct RateEstimate {
  std::size_t successes = 0;
  std::size_t n = 0;
  double rate = 0.0;  // successes / n (0 when n = 0)
  double low = 0.0;   // Wilson interval at `z` (1.96: 95%)
  double high = 0.0;
};

RateEstimate wilson_interval(std::size_t successes, std::size_t n, double z = 1.959963984540054);

// Two-sided exact McNemar p-value for paired successes: of the pairs whose outcomes differ,
// `lost` succeeded only in the first arm and `gained` only in the second. Under "no effect" each
// discordant pair goes either way with odds 1/2, so p = min(1, 2 P[Binomial(lost + gained, 1/2)
// <= min(lost, gained)]); 1 when no pair differs. Concordant pairs carry no information.
double mcnemar_exact_p(std::size_t lost, std::size_t gained);

}  // namespace unipoint
