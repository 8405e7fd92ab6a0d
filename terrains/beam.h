#pragma once
// Balance beam: one beam of the level's width, its top level with the ground, spanning a pit as
// deep as the tile floor. Difficulty: beam width.
#include "terrains/track_layout.h"

namespace unipoint {

struct BeamParams {
  double beam_width_m = 0.50;   // the paper's difficulty parameter (0.50 -> 0.30)
  double beam_length_m = 3.0;   // ~5 strides on the beam
};

TrackSection build_beam(const BeamParams& p, const TrackLayout& layout, double x0);

}  // namespace unipoint
