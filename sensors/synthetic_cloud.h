#pragma once
// A terrain-like synthetic sensor frame for benchmarks of the point pipeline: points on a stepped
// floor 0.9 m below the base plus vertical faces, 30% of them beyond the crop box (the shape of a
// crop-aware JT128 frame or a D435i frame), in the base frame.

#include <cstdint>
#include <vector>

#include "sensors/point_cloud.h"

namespace unipoint {

std::vector<Point> synthetic_terrain_frame(std::size_t n, PointSource source, std::uint64_t seed);

}  // namespace unipoint
