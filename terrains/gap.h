#pragma once
// Gaps: `gaps` full-width pits of the level's width, separated by islands of ground, over a pit
// as deep as the tile floor. Difficulty: gap width.
#include "terrains/track_layout.h"

namespace unipoint {

struct GapParams {
  double gap_width_m = 0.20;     // the paper's difficulty parameter
  int gaps = 2;                  // two crossings per episode
  double island_length_m = 2.0;  // ground between gaps: room to land and set up the next stride
};

TrackSection build_gap(const GapParams& p, const TrackLayout& layout, double x0);

}  // namespace unipoint
