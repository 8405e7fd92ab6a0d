#pragma once
// Slope: a ramp up, a flat top, a ramp down, each ramp of the level's rise over run.
#include "terrains/track_layout.h"

namespace unipoint {

struct SlopeParams {
  double rise_over_run = 0.20;  // the paper's difficulty parameter (0.20..0.60 = 11..31 deg)
  double ramp_run_m = 2.5;      // horizontal length of each ramp: ~4 strides on the incline
  double top_length_m = 1.0;    // flat top between the ramps
};

TrackSection build_slope(const SlopeParams& p, const TrackLayout& layout, double x0);

}  // namespace unipoint
