#include "terrains/platform.h"

namespace unipoint {

TrackSection build_platform(const PlatformParams& p, const TrackLayout& layout, double x0) {
  require_positive("platform", "platform_height", p.platform_height_m);
  require_positive("platform", "platform_length", p.platform_length_m);
  TrackSection s;
  s.blocks.push_back(track_column(layout, x0, x0 + p.platform_length_m, p.platform_height_m));
  s.length_m = p.platform_length_m;
  s.geometry = {{"platform_length", p.platform_length_m}};
  return s;
}

}  // namespace unipoint
