#include "terrains/stones.h"

#include <cmath>
#include <stdexcept>

namespace unipoint {

TrackSection build_stones(const StonesParams& p, const TrackLayout& layout, double x0) {
  require_positive("stones", "stone_size", p.stone_size_m);
  require_positive("stones", "stone_spacing", p.stone_spacing_m);
  require_positive("stones", "min_section_length", p.min_section_length_m);
  if (p.stone_size_m > layout.width_m) {
    throw std::runtime_error("stones: stone_size exceeds the track width");
  }
  const double s_m = p.stone_size_m;
  const double pitch = s_m + p.stone_spacing_m;
  const int rows = std::max(1, static_cast<int>(std::ceil(p.min_section_length_m / pitch)));
  // columns at y = k * pitch, |k| <= K, every stone inside the track width
  const int k_max = static_cast<int>(std::floor((0.5 * layout.width_m - 0.5 * s_m) / pitch));
  TrackSection s;
  s.has_pit = true;
  // the first row starts one spacing after the start ground, the last ends one before the goal
  s.length_m = rows * pitch + p.stone_spacing_m;
  s.blocks.push_back(pit_floor(layout, x0, x0 + s.length_m));
  for (int r = 0; r < rows; ++r) {
    const double xs = x0 + p.stone_spacing_m + r * pitch;
    for (int k = -k_max; k <= k_max; ++k) {
      const double yc = k * pitch;
      s.blocks.push_back(
          make_box(xs, xs + s_m, yc - 0.5 * s_m, yc + 0.5 * s_m, layout.base_z_m, 0.0));
    }
  }
  s.geometry = {{"stone_rows", static_cast<double>(rows)},
                {"stone_columns", static_cast<double>(2 * k_max + 1)},
                {"stone_pitch", pitch},
                {"pit_depth", -layout.base_z_m}};
  return s;
}

}  // namespace unipoint
