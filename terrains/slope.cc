#include "terrains/slope.h"

#include <cmath>

namespace unipoint {

TrackSection build_slope(const SlopeParams& p, const TrackLayout& layout, double x0) {
  require_positive("slope", "incline_rise_over_run", p.rise_over_run);
  require_positive("slope", "ramp_run", p.ramp_run_m);
  require_positive("slope", "top_length", p.top_length_m);
  const double half = 0.5 * layout.width_m;
  const double h = p.rise_over_run * p.ramp_run_m;
  const double xa = x0, xb = xa + p.ramp_run_m, xc = xb + p.top_length_m, xd = xc + p.ramp_run_m;
  TrackSection s;
  s.blocks.push_back(make_ramp(xa, xb, -half, half, layout.base_z_m, 0.0, h));
  s.blocks.push_back(track_column(layout, xb, xc, h));
  s.blocks.push_back(make_ramp(xc, xd, -half, half, layout.base_z_m, h, 0.0));
  s.length_m = xd - x0;
  s.geometry = {{"incline_angle", std::atan(p.rise_over_run)},
                {"ramp_run", p.ramp_run_m},
                {"top_length", p.top_length_m},
                {"slope_height", h}};
  return s;
}

}  // namespace unipoint
