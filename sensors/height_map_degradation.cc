#include "sensors/height_map_degradation.h"

#include <cmath>

namespace unipoint {

HeightMapStreams HeightMapStreams::make(std::uint64_t run_seed, std::uint64_t env, std::uint64_t step_key) {
  return {make_stream(run_seed, env, step_key, StreamPurpose::kHeightMapDropout),
          make_stream(run_seed, env, step_key, StreamPurpose::kHeightMapOutliers)};
}

HeightMapDegradationCounts degrade_height_map(const DegradationConfig& c, float missing_m,
                                              float outlier_min_m, float outlier_max_m,
                                              HeightMapStreams* rng, float* h, std::size_t n) {
  HeightMapDegradationCounts counts;
  if (c.dropout > 0.0f) {
    for (std::size_t k = 0; k < n; ++k) {
      if (bernoulli(rng->dropout, c.dropout)) {
        h[k] = missing_m;
        ++counts.lost;
      }
    }
  }
  if (c.outlier_fraction <= 0.0f || n == 0) return counts;
  counts.outliers = static_cast<std::size_t>(
      std::lround(c.outlier_fraction * static_cast<double>(n - counts.lost)));
  for (std::size_t i = 0; i < counts.outliers; ++i) {
    const std::size_t k = uniform_index(rng->outliers, n);
    h[k] = static_cast<float>(uniform(rng->outliers, outlier_min_m, outlier_max_m));
  }
  return counts;
}

}  // namespace unipoint
