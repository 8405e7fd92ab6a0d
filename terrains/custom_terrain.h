#pragma once
// Custom tiles: a YAML file of obstacle primitives, or any mesh file assimp reads (PLY, OBJ, STL,
// glTF/GLB, ...), loaded as a TerrainMesh with the same metadata keys as a generated tile.
//
// YAML (every key but `primitives` optional; lengths in m, angles in rad):
//   start: {x: 1.5, y: 0.0, yaw: 0.0}      # z is found by a ray cast onto the terrain
//   goal_x: 8.0
//   time_limit_s: 20
//   track_bounds: {x_min: 0, x_max: 10, y_min: -2, y_max: 2}
//   pit_floor_z: -2.0
//   difficulty: {step_height: 0.2}          # free-form named values, stored as given
//   primitives:
//     - box:   {min: [x, y, z], max: [x, y, z], surface: obstacle, bottom: false}
//     - box:   {center: [x, y, z], size: [sx, sy, sz]}
//     - ramp:  {min: [x0, y0, z_bottom], max: [x1, y1], top_z: [z_at_x0, z_at_x1]}
//     - plate: {min: [x0, y0], max: [x1, y1], z: -2.0, surface: pit_floor}
// surface is ground, obstacle (default) or pit_floor; `bottom: true` adds a bottom face (for a
// block that floats). Unknown keys are errors.
//
// Defaults for what a file leaves out (TrackLayout's numbers): track bounds = the mesh's xy
// bounds; start 1.5 m inside the -x end on the bounds' centre line, facing +x; goal line 2 m
// inside the +x end; time limit = ceil(start-to-goal distance / 0.5 m/s) (the generated tiles'
// rule, terrains/README.md).

#include <filesystem>
#include <memory>
#include <string_view>

#include "terrains/embree_scene.h"
#include "terrains/terrain_mesh.h"

namespace unipoint {

// Parses YAML text; `source` names it in errors ("file:line:col: key '...': ...").
TerrainMesh parse_custom_terrain_yaml(std::string_view text, const std::string& source);
// Reads a YAML file of primitives.
TerrainMesh load_custom_terrain_yaml(const std::filesystem::path& path);

// Reads a mesh file through assimp. Node transforms are applied; all meshes are merged; glTF
// (y up by its specification) is turned z up. FILE.json beside the file (as written by
// export_terrain) supplies the metadata; without it the defaults above apply. Throws
// std::runtime_error naming the file for an unreadable, empty, non-triangle or invalid mesh
// (NaN, huge coordinates, degenerate triangles).
TerrainMesh load_mesh_terrain(const std::filesystem::path& path);

// Either of the two by extension (.yaml/.yml -> primitives, anything else -> mesh).
TerrainMesh load_custom_terrain(const std::filesystem::path& path);

// Fills the metadata a custom file left out (see above) and validates the mesh; start.z from a
// downward ray cast. Exposed for tests.
void complete_custom_metadata(TerrainMesh* mesh, bool has_start, bool has_goal,
                              bool has_time_limit, bool has_bounds, const std::string& source);

}  // namespace unipoint
