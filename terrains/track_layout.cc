#include "terrains/track_layout.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace unipoint {

Block track_column(const TrackLayout& layout, double x0, double x1, double top_z,
                   SurfaceKind kind) {
  const double half = 0.5 * layout.width_m;
  return make_box(x0, x1, -half, half, layout.base_z_m, top_z, kind);
}

Block pit_floor(const TrackLayout& layout, double x0, double x1) {
  const double half = 0.5 * layout.width_m;
  return make_plate(x0, x1, -half, half, layout.base_z_m, SurfaceKind::kPitFloor);
}

void reverse_track_direction(TerrainMesh* mesh) {
  TerrainMetadata& m = mesh->meta;
  const double mirror = m.bounds.x_min + m.bounds.x_max;  // x -> mirror - x
  m.start.x = mirror - m.start.x;
  m.goal_x = mirror - m.goal_x;
  m.direction = -m.direction;
}

void require_positive(std::string_view what, std::string_view name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream s;
    s << what << ": " << name << " = " << value << "; expected a positive value";
    throw std::runtime_error(s.str());
  }
}

TerrainMesh assemble_track(const TrackLayout& layout, const TrackSection& section,
                           std::string_view what) {
  require_positive(what, "track width_m", layout.width_m);
  require_positive(what, "start_length_m", layout.start_length_m);
  require_positive(what, "goal_length_m", layout.goal_length_m);
  require_positive(what, "reference_speed_mps", layout.reference_speed_mps);
  require_positive(what, "section length_m", section.length_m);
  if (!(layout.start_x_m > 0.0 && layout.start_x_m < layout.start_length_m)) {
    throw std::runtime_error(std::string(what) + ": start_x_m must lie on the start ground (0, " +
                             std::to_string(layout.start_length_m) + ")");
  }
  if (!(layout.base_z_m < 0.0)) {
    throw std::runtime_error(std::string(what) + ": base_z_m must be below the ground (z < 0)");
  }
  // start ground, the section, goal ground: every block reaches down to the tile floor or stands
  // on something, so no bottom face is needed
  const double x_section = layout.start_length_m;
  const double x_goal = x_section + section.length_m;
  const double x_end = x_goal + layout.goal_length_m;
  std::vector<Block> blocks;
  blocks.reserve(section.blocks.size() + 2);
  blocks.push_back(track_column(layout, 0.0, x_section, 0.0, SurfaceKind::kGround));
  blocks.insert(blocks.end(), section.blocks.begin(), section.blocks.end());
  blocks.push_back(track_column(layout, x_goal, x_end, 0.0, SurfaceKind::kGround));
  TerrainMesh mesh = mesh_from_blocks(blocks, what);

  TerrainMetadata& m = mesh.meta;
  m.start = StartPose{layout.start_x_m, 0.0, 0.0, 0.0};
  m.goal_x = x_goal + layout.goal_past_obstacle_m;
  m.time_limit_s = std::ceil((m.goal_x - m.start.x) / layout.reference_speed_mps);
  m.bounds = TrackBounds{0.0, x_end, -0.5 * layout.width_m, 0.5 * layout.width_m};
  if (section.has_pit) m.pit_floor_z = layout.base_z_m;
  m.geometry = {
      {"track_width", layout.width_m},
      {"track_length", x_end},
      {"start_length", layout.start_length_m},
      {"obstacle_start_x", x_section},
      {"obstacle_length", section.length_m},
      {"goal_length", layout.goal_length_m},
      {"goal_past_obstacle", layout.goal_past_obstacle_m},
      {"base_z", layout.base_z_m},
      {"reference_speed", layout.reference_speed_mps},
  };
  m.geometry.insert(m.geometry.end(), section.geometry.begin(), section.geometry.end());
  return mesh;
}

}  // namespace unipoint
