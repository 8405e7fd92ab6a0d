#pragma once
// Discrete obstacles: boxes of the level's height scattered over flat ground with a seeded
// layout. The ground of the section is divided into cells; each cell holds a box with probability
// fill_probability, of random footprint, at a random place inside its cell (so boxes never overlap).
#include "core/random_stream.h"
#include "terrains/track_layout.h"

namespace unipoint {

struct DiscreteParams {
  double obstacle_height_m = 0.10;  // the paper's difficulty parameter; every box has it
  double section_length_m = 5.0;
  double cell_m = 1.0;              // cell edge: at most one box per cell
  double min_size_m = 0.4;          // box footprint edges are uniform in [min_size, max_size]:
  double max_size_m = 0.8;          //   from about two foot lengths to a stride
  double fill_probability = 0.7;
};

// Draws from `rng` in a fixed order (cells by x then y; presence, size x, size y, offset x,
// offset y), so the same seed gives the same layout.
TrackSection build_discrete(const DiscreteParams& p, const TrackLayout& layout, double x0,
                            RandomEngine& rng);

}  // namespace unipoint
