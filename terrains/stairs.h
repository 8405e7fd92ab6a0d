#pragma once
// Stairs: `risers` steps up to a landing, the same number down. Difficulty: step height.
#include "terrains/track_layout.h"

namespace unipoint {

struct StairsParams {
  double step_height_m = 0.10;  // riser height (the paper's difficulty parameter)
  double tread_m = 0.30;        // tread depth: building-code stairs are 0.28-0.30 m
  int risers = 6;               // risers up, and as many down
  double landing_m = 1.2;       // flat top between the flights: two strides of a humanoid
};

TrackSection build_stairs(const StairsParams& p, const TrackLayout& layout, double x0);

}  // namespace unipoint
