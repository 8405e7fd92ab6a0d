#pragma once
// Stepping stones: square stones of the level's size on a square grid with the level's spacing
// (edge-to-edge gap) over a pit as deep as the tile floor; tops level with the ground; a stone
// column runs along the track axis. Size and spacing move together (0.60 -> 0.35 m and
// 0.10 -> 0.50 m).
#include "terrains/track_layout.h"

namespace unipoint {

struct StonesParams {
  double stone_size_m = 0.60;     // edge of a stone's square top (difficulty parameter)
  double stone_spacing_m = 0.10;  // gap between neighbouring stones (difficulty parameter)
  double min_section_length_m = 4.0;  // rows are added until the stone field is this long
};

TrackSection build_stones(const StonesParams& p, const TrackLayout& layout, double x0);

}  // namespace unipoint
