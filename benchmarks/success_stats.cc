#include "benchmarks/success_stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace unipoint {

RateEstimate wilson_interval(std::size_t successes, std::size_t n, double z) {
  if (successes > n) throw std::invalid_argument("wilson_interval: successes > n");
  RateEstimate e;
  e.successes = successes;
  e.n = n;
  if (n == 0) {
    e.low = 0.0;
    e.high = 1.0;  // no information
    return e;
  }
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denom;
  e.rate = p;
  e.low = std::max(0.0, centre - half);
  e.high = std::min(1.0, centre + half);
  return e;
}

double mcnemar_exact_p(std::size_t lost, std::size_t gained) {
  const std::size_t n = lost + gained;
  const std::size_t k = std::min(lost, gained);
  // sum of C(n, i) / 2^n for i <= k, in logs: n reaches thousands in a full degradation sweep
  double tail = 0.0;
  for (std::size_t i = 0; i <= k; ++i) {
    const double log_term = std::lgamma(static_cast<double>(n) + 1.0) -
                            std::lgamma(static_cast<double>(i) + 1.0) -
                            std::lgamma(static_cast<double>(n - i) + 1.0) -
                            static_cast<double>(n) * std::log(2.0);
    tail += std::exp(log_term);
  }
  return std::min(1.0, 2.0 * tail);
}

}  // namespace unipoint
