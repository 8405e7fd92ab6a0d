#pragma once
// Success rates with honest uncertainty: the Wilson score interval, which stays inside [0, 1] and
// behaves at rates near 0 or 1 and at small n, where the normal approximation does not.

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

}  // namespace unipoint
