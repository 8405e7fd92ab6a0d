#pragma once
// The one geometry of a terrain tile: an indexed triangle mesh in the tile's world frame (z up,
// the robot walks +x) plus everything an environment needs to run an episode on it. The same
// TerrainMesh builds the Bullet collision shape (terrains/bullet_terrain.h) and the Embree scene
// (terrains/embree_scene.h), so physics and sensors see exactly the same triangles.
//
// A tile is immutable once built and shared read-only by every environment that uses it.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace unipoint {

// What a triangle's surface is, so the engine can tell a foothold from the floor of a pit.
enum class SurfaceKind : std::uint8_t {
  kGround = 0,    // flat start and goal ground, the walkable track floor
  kObstacle = 1,  // any part of the obstacle: steps, ramps, platforms, beams, stones, barriers
  kPitFloor = 2,  // bottom of a pit; standing here means the robot fell
};
std::string_view surface_kind_name(SurfaceKind kind);
// Parses "ground", "obstacle" or "pit_floor"; throws std::runtime_error naming `where`.
SurfaceKind parse_surface_kind(std::string_view name, std::string_view where);

// A named value in SI units (m, rad, s, or dimensionless).
struct NamedValue {
  std::string name;
  double value = 0.0;
};

// Where the robot starts: base position over the ground (z = ground height under the start point;
// the engine adds the robot's standing height) and heading about +z.
struct StartPose {
  double x = 0.0;    // m, world
  double y = 0.0;    // m, world
  double z = 0.0;    // m, world: height of the terrain surface under (x, y)
  double yaw = 0.0;  // rad, 0 = facing +x
};

// The walkable rectangle of the track in the world xy plane; leaving it ends an episode.
struct TrackBounds {
  double x_min = 0.0, x_max = 0.0;  // m, world
  double y_min = 0.0, y_max = 0.0;  // m, world
};

// Everything about a tile except its triangles. Every length is in metres, every angle in radians.
struct TerrainMetadata {
  std::string type;                   // "stairs", ..., "barrier", or "custom"
  int level = -1;                     // 0..9; -1 when built from exact parameters or a file
  bool exact_parameters = false;      // difficulty values set directly (between or beyond the
                                      // levels, e.g. a real-world setting), not a level's
  int direction = +1;                 // +1: walked in +x from the -x end; -1: walked backward
                                      // in -x from the +x end (reverse_track_direction)
  int terrain_flag = -1;              // the critic's terrain-type flag: type index 0..7, -1 custom
  std::uint64_t seed = 0;             // seed of the random layout (used by `discrete`)
  std::vector<NamedValue> difficulty; // the paper's difficulty parameter(s) of the type
  std::vector<NamedValue> geometry;   // every other layout choice of the generator
  StartPose start;                    // spawn pose
  double goal_x = 0.0;                // m: success = base x crosses this line within the limit
  double time_limit_s = 0.0;          // s: episode time limit on this tile
  TrackBounds bounds;                 // walkable track region
  std::optional<double> pit_floor_z;  // m: floor height of the tile's pits, when it has any
  std::string source;                 // file the tile came from ("" for generated tiles)

  // The track midpoint of the curriculum rule: halfway from the start to the goal line.
  double midpoint_x() const { return 0.5 * (start.x + goal_x); }
  // Value of a difficulty parameter by name; throws std::out_of_range when absent.
  double difficulty_value(std::string_view name) const;
};

// An indexed triangle mesh with its metadata. Triangles are counter-clockwise seen from outside.
struct TerrainMesh {
  std::vector<float> vertices;           // vertex positions, world frame, m      (num_vertices x 3)
  std::vector<std::uint32_t> indices;    // vertex indices of each triangle       (num_triangles x 3)
  std::vector<SurfaceKind> surface;      // surface kind of each triangle         (num_triangles)
  TerrainMetadata meta;

  std::size_t num_vertices() const { return vertices.size() / 3; }
  std::size_t num_triangles() const { return indices.size() / 3; }
  Eigen::Vector3f vertex(std::size_t i) const {
    return {vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]};
  }
  // Axis-aligned bounds of the vertices (min, max); both zero for an empty mesh.
  std::pair<Eigen::Vector3f, Eigen::Vector3f> aabb() const;
  // Bytes held by the arrays (capacity, not size) and the metadata strings, approximately.
  std::size_t memory_bytes() const;
};

// Limits of validate_mesh(). A coordinate beyond max_abs_coordinate_m is "huge" (Embree drops
// such primitives silently; Bullet's quantized BVH loses precision); a triangle whose smallest
// altitude is below min_altitude_m is degenerate (zero area, collinear or repeated vertices).
struct MeshLimits {
  double max_abs_coordinate_m = 1.0e4;
  double min_altitude_m = 1.0e-6;
  std::size_t max_triangles = 1u << 26;
};

// Checks a mesh before it reaches Bullet or Embree: non-empty, arrays of matching sizes, finite
// and bounded coordinates, indices in range, no degenerate triangle. Throws std::runtime_error
// whose message starts with `what` (a file name or a tile name) and names the first bad
// vertex/triangle and what was expected.
void validate_mesh(const TerrainMesh& mesh, std::string_view what, const MeshLimits& limits = {});

}  // namespace unipoint
