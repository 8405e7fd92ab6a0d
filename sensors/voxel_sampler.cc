#include "sensors/voxel_sampler.h"

#include <algorithm>

namespace unipoint {

void sample_voxels(const VoxelGrid& grid, std::size_t k, RandomEngine& rng, SampledFrame* out,
                   std::vector<std::uint32_t>* scratch) {
  const auto occupied = grid.occupied();
  scratch->assign(occupied.begin(), occupied.end());
  const std::size_t n = scratch->size();
  const std::size_t take = std::min(k, n);
  // partial Fisher-Yates: position i receives a uniform pick among the not-yet-chosen [i, n)
  for (std::size_t i = 0; i < take; ++i) {
    const std::size_t j = i + static_cast<std::size_t>(uniform_index(rng, n - i));
    std::swap((*scratch)[i], (*scratch)[j]);
  }
  out->points_B.resize(k);
  for (std::size_t i = 0; i < take; ++i) out->points_B[i] = grid.mean_B((*scratch)[i]);
  for (std::size_t i = take; i < k; ++i) out->points_B[i].setZero();
  out->valid = take;
}

}  // namespace unipoint
