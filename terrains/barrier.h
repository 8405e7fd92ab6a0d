#pragma once
// Thin barriers: rigid upright plates a few centimetres thick standing on the ground across the
// whole track width, to be stepped over. Difficulty: barrier height.
#include "terrains/track_layout.h"

namespace unipoint {

struct BarrierParams {
  double barrier_height_m = 0.25;  // the paper's difficulty parameter
  double thickness_m = 0.04;       // far below a foot length (~0.22 m), as in the paper
  int barriers = 2;                // two crossings per episode
  double spacing_m = 2.0;          // between barriers: room to recover and set up the next step
  double lead_m = 1.0;             // ground before the first and after the last barrier
};

TrackSection build_barrier(const BarrierParams& p, const TrackLayout& layout, double x0);

}  // namespace unipoint
