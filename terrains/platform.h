#pragma once
// High platform: a block to climb onto, walk across and step down from. Difficulty: its height.
#include "terrains/track_layout.h"

namespace unipoint {

struct PlatformParams {
  double platform_height_m = 0.25;  // the paper's difficulty parameter
  double platform_length_m = 2.0;   // long enough for the robot to stand on it fully (~3 strides)
};

TrackSection build_platform(const PlatformParams& p, const TrackLayout& layout, double x0);

}  // namespace unipoint
