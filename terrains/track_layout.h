#pragma once
// The straight track every generated tile shares: flat start ground, the obstacle section, flat
// goal ground, walked along +x, with the tile's floor (= the floor of every pit) at base_z_m.
// The reasoning behind each number is in terrains/README.md ("Track layout").

#include <string_view>
#include <vector>

#include "terrains/primitives.h"
#include "terrains/terrain_mesh.h"

namespace unipoint {

struct TrackLayout {
  double width_m = 4.0;               // track width (y from -width/2 to +width/2)
  double start_length_m = 3.0;        // flat ground before the obstacle section
  double goal_length_m = 3.0;         // flat ground after it
  double start_x_m = 1.5;             // spawn point, measured from the tile's -x end
  double goal_past_obstacle_m = 1.0;  // goal line this far past the end of the obstacle section
  double base_z_m = -2.0;             // tile floor and pit floor (ground top is z = 0)
  double reference_speed_mps = 0.5;   // time limit = ceil(start-to-goal distance / this speed)
};

// The obstacle section of one tile as a generator builds it: blocks whose x runs from x0 (the end
// of the start ground) to x0 + length_m, and the generator's geometry choices for the metadata.
struct TrackSection {
  std::vector<Block> blocks;
  double length_m = 0.0;
  std::vector<NamedValue> geometry;
  bool has_pit = false;  // the section has pits whose floor is layout.base_z_m
};

// A full-width column of the track from the tile floor up to top_z over [x0, x1].
Block track_column(const TrackLayout& layout, double x0, double x1, double top_z,
                   SurfaceKind kind = SurfaceKind::kObstacle);
// A full-width pit floor (a plate at the tile floor) over [x0, x1].
Block pit_floor(const TrackLayout& layout, double x0, double x1);

// Start ground + section + goal ground merged into one mesh, with the metadata every tile has:
// start pose, goal line, time limit, track bounds, pit floor, the layout's numbers followed by
// the section's geometry. Type, level, seed and difficulty are left for the caller.
TerrainMesh assemble_track(const TrackLayout& layout, const TrackSection& section,
                           std::string_view what);

// The same track walked the other way (backward under a -v_x command): the spawn and the goal
// line are mirrored about the middle of the tile's x extent, the heading stays +x, and
// meta.direction becomes -1. The triangles are unchanged; on a symmetric section (stairs up and
// down) the backward walk meets the same obstacle as the forward one. Both ends are ground at
// z = 0, so the spawn height stays valid.
void reverse_track_direction(TerrainMesh* mesh);

// Throws std::runtime_error "<what>: <name> = <value>; expected a positive value" unless
// value > 0 and finite.
void require_positive(std::string_view what, std::string_view name, double value);

}  // namespace unipoint
