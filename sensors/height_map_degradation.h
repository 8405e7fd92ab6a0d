#pragma once
// The training degradation of the points (sensors/degradation.h) applied to the height map the
// height-sampling baseline reads, so that one DegradationConfig degrades every perceptive input:
// a protocol's test-time point loss reaches height sampling as it reaches UniPoint and the depth
// CNN (sensors/depth_image_degradation.h), and training sees the same rates on all three.
//
// The map's samples are the baseline's points. Per map, in degrade_cloud()'s order:
//   dropout  -> each sample lost with probability `dropout` (one draw per sample); a lost sample
//               reads `missing_m`, what the map reads where its ray finds no ground (the scan's
//               deepest value): the policy cannot tell a lost sample from a deep pit, as a
//               missing cell of an elevation map carries no height;
//   outliers -> round(outlier_fraction x samples left after dropout) samples, drawn uniformly
//               over the map, set to a height uniform in [outlier_min_m, outlier_max_m] (the
//               points' outliers are uniform in the crop box; its z range is the map's
//               counterpart).
// Not applied: the noise (the map's matched noise is env.obs_noise.height_map_sigma_m, 0.02 m as
// the points'), the frame lag and the modality failures. The map is cast from the terrain, not
// built from one sensor's points, so a failed LiDAR or camera has nothing of it to take away.

#include <cstddef>
#include <cstdint>

#include "sensors/degradation.h"

namespace unipoint {

// The streams of one control step's map degradation, one per operator: keyed on the step, so
// writing the same step's observation twice degrades it alike.
struct HeightMapStreams {
  RandomEngine dropout, outliers;
  static HeightMapStreams make(std::uint64_t run_seed, std::uint64_t env, std::uint64_t step_key);
};

struct HeightMapDegradationCounts {
  std::size_t lost = 0;      // samples set to missing_m by dropout
  std::size_t outliers = 0;  // outlier draws (a sample drawn twice counts twice)
};

// Degrades the `n` heights (m, relative to the base) in place as above.
HeightMapDegradationCounts degrade_height_map(const DegradationConfig& config, float missing_m,
                                              float outlier_min_m, float outlier_max_m,
                                              HeightMapStreams* rng, float* heights_m, std::size_t n);

}  // namespace unipoint
