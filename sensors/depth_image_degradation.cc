#include "sensors/depth_image_degradation.h"

#include <algorithm>
#include <cmath>

#include "sensors/fast_normal.h"

namespace unipoint {

DegradationStreams make_depth_image_streams(std::uint64_t run_seed, std::uint64_t env,
                                            std::uint64_t episode) {
  return {make_stream(run_seed, env, episode, StreamPurpose::kDepthImageNoise),
          make_stream(run_seed, env, episode, StreamPurpose::kDepthImageDropout),
          make_stream(run_seed, env, episode, StreamPurpose::kDepthImageOutliers)};
}

void degrade_depth_image(const DegradationConfig& c, bool camera_off, float min_depth_m,
                         float max_depth_m, DegradationStreams* rng, DepthImage* image) {
  std::vector<float>& d = image->depth_m;
  if (camera_off) {
    std::fill(d.begin(), d.end(), 0.0f);
    return;
  }
  std::size_t valid = 0;
  // the noise keeps a measured pixel valid and no nearer than the camera can measure
  const float floor_m = std::max(min_depth_m, 1e-3f);
  for (float& z : d) {
    if (z <= 0.0f) continue;
    if (c.dropout > 0.0f && bernoulli(rng->dropout, c.dropout)) {
      z = 0.0f;
      continue;
    }
    if (c.noise_sigma_m > 0.0f) {
      z = std::max(floor_m, z + static_cast<float>(c.noise_sigma_m * fast_standard_normal(rng->noise)));
    }
    ++valid;
  }
  if (c.outlier_fraction <= 0.0f || d.empty()) return;
  const auto n = static_cast<std::size_t>(std::lround(c.outlier_fraction * static_cast<double>(valid)));
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = uniform_index(rng->outliers, d.size());
    d[k] = static_cast<float>(uniform(rng->outliers, min_depth_m, max_depth_m));
  }
}

}  // namespace unipoint
