#include "terrains/gap.h"

#include <stdexcept>

namespace unipoint {

TrackSection build_gap(const GapParams& p, const TrackLayout& layout, double x0) {
  require_positive("gap", "gap_width", p.gap_width_m);
  require_positive("gap", "island_length", p.island_length_m);
  if (p.gaps < 1) throw std::runtime_error("gap: gaps must be at least 1");
  TrackSection s;
  s.has_pit = true;
  double x = x0;
  for (int i = 0; i < p.gaps; ++i) {
    s.blocks.push_back(pit_floor(layout, x, x + p.gap_width_m));
    x += p.gap_width_m;
    if (i + 1 < p.gaps) {
      s.blocks.push_back(track_column(layout, x, x + p.island_length_m, 0.0));
      x += p.island_length_m;
    }
  }
  s.length_m = x - x0;
  s.geometry = {{"gaps", static_cast<double>(p.gaps)},
                {"island_length", p.island_length_m},
                {"pit_depth", -layout.base_z_m}};
  return s;
}

}  // namespace unipoint
