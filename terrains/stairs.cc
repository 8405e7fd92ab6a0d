#include "terrains/stairs.h"

#include <stdexcept>

namespace unipoint {

TrackSection build_stairs(const StairsParams& p, const TrackLayout& layout, double x0) {
  require_positive("stairs", "step_height", p.step_height_m);
  require_positive("stairs", "tread", p.tread_m);
  require_positive("stairs", "landing", p.landing_m);
  if (p.risers < 1) throw std::runtime_error("stairs: risers must be at least 1");
  TrackSection s;
  // flight up: treads at 1h .. (n-1)h, the landing at n h, flight down: (n-1)h .. 1h
  double x = x0;
  for (int i = 1; i < p.risers; ++i, x += p.tread_m) {
    s.blocks.push_back(track_column(layout, x, x + p.tread_m, i * p.step_height_m));
  }
  s.blocks.push_back(track_column(layout, x, x + p.landing_m, p.risers * p.step_height_m));
  x += p.landing_m;
  for (int i = p.risers - 1; i >= 1; --i, x += p.tread_m) {
    s.blocks.push_back(track_column(layout, x, x + p.tread_m, i * p.step_height_m));
  }
  s.length_m = x - x0;
  s.geometry = {{"tread", p.tread_m},
                {"risers", static_cast<double>(p.risers)},
                {"landing_length", p.landing_m},
                {"stairs_height", p.risers * p.step_height_m}};
  return s;
}

}  // namespace unipoint
