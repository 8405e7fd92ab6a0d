#include "terrains/discrete.h"

#include <cmath>
#include <stdexcept>

namespace unipoint {

TrackSection build_discrete(const DiscreteParams& p, const TrackLayout& layout, double x0,
                            RandomEngine& rng) {
  require_positive("discrete", "obstacle_height", p.obstacle_height_m);
  require_positive("discrete", "section_length", p.section_length_m);
  require_positive("discrete", "cell", p.cell_m);
  require_positive("discrete", "min_size", p.min_size_m);
  if (!(p.max_size_m >= p.min_size_m && p.max_size_m <= p.cell_m)) {
    throw std::runtime_error("discrete: expected min_size <= max_size <= cell");
  }
  if (!(p.fill_probability > 0.0 && p.fill_probability <= 1.0)) {
    throw std::runtime_error("discrete: fill_probability must lie in (0, 1]");
  }
  const int nx = std::max(1, static_cast<int>(std::floor(p.section_length_m / p.cell_m)));
  const int ny = std::max(1, static_cast<int>(std::floor(layout.width_m / p.cell_m)));
  // cells are centred on the section and the track axis
  const double cx0 = x0 + 0.5 * (p.section_length_m - nx * p.cell_m);
  const double cy0 = -0.5 * ny * p.cell_m;

  TrackSection s;
  s.blocks.push_back(track_column(layout, x0, x0 + p.section_length_m, 0.0, SurfaceKind::kGround));
  int boxes = 0;
  for (int ix = 0; ix < nx; ++ix) {
    for (int iy = 0; iy < ny; ++iy) {
      const bool present = bernoulli(rng, p.fill_probability);
      const double sx = uniform(rng, p.min_size_m, p.max_size_m);
      const double sy = uniform(rng, p.min_size_m, p.max_size_m);
      const double ox = uniform(rng, 0.0, p.cell_m - sx);
      const double oy = uniform(rng, 0.0, p.cell_m - sy);
      if (!present) continue;
      const double bx = cx0 + ix * p.cell_m + ox;
      const double by = cy0 + iy * p.cell_m + oy;
      s.blocks.push_back(make_box(bx, bx + sx, by, by + sy, 0.0, p.obstacle_height_m));
      ++boxes;
    }
  }
  // a tile without an obstacle would be flat ground at any level: put one box in the middle
  if (boxes == 0) {
    const double xm = x0 + 0.5 * p.section_length_m;
    s.blocks.push_back(make_box(xm - 0.5 * p.min_size_m, xm + 0.5 * p.min_size_m,
                                -0.5 * p.min_size_m, 0.5 * p.min_size_m, 0.0,
                                p.obstacle_height_m));
    boxes = 1;
  }
  s.length_m = p.section_length_m;
  s.geometry = {{"cell", p.cell_m},
                {"min_size", p.min_size_m},
                {"max_size", p.max_size_m},
                {"fill_probability", p.fill_probability},
                {"obstacles", static_cast<double>(boxes)}};
  return s;
}

}  // namespace unipoint
