#pragma once
// Sampling K occupied voxels uniformly at random without replacement. The same rule runs in
// training and inference: fewer than K occupied -> all of them, the rest padded and masked.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/random_stream.h"
#include "sensors/voxel_grid.h"

namespace unipoint {

// One frame's K sampled voxel means, base frame.
struct SampledFrame {
  std::vector<Eigen::Vector3f> points_B;  // K slots; the first `valid` are real
  std::size_t valid = 0;
};

// Picks min(K, occupied) distinct cells with a partial Fisher-Yates shuffle over the grid's
// canonical occupied list (so the result depends only on the cloud and the stream), writes their
// means into `out` and zero-pads the rest. `scratch` avoids allocation across calls.
void sample_voxels(const VoxelGrid& grid, std::size_t k, RandomEngine& rng, SampledFrame* out,
                   std::vector<std::uint32_t>* scratch);

}  // namespace unipoint
