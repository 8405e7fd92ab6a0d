#include "benchmarks/success_stats.h"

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

}  // namespace unipoint
