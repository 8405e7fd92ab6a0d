#pragma once
// The 8 x 10 grid of tiles (type x level), generated once and shared read-only by every
// environment: each tile holds its TerrainMesh, its Bullet shape and its Embree scene. Tile
// (type, level) of a grid with seed S equals generate_level_tile(type, level, S).

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "terrains/bullet_terrain.h"
#include "terrains/embree_scene.h"
#include "terrains/terrain_generator.h"

namespace unipoint {

struct TerrainTile {
  std::shared_ptr<const TerrainMesh> mesh;
  std::shared_ptr<const BulletTerrain> bullet;  // null when the grid was built without Bullet
  std::shared_ptr<const EmbreeScene> embree;    // null when the grid was built without Embree
  double generate_s = 0.0;  // time to generate and validate the mesh
  double bullet_s = 0.0;    // time to build the Bullet BVH shape
  double embree_s = 0.0;    // time to build and commit the Embree scene
};

// One tile outside a grid (an exact setting of a protocol, a test's own tile): the mesh with
// its Bullet shape and its Embree scene on the shared device; `what` names it in their errors.
TerrainTile make_terrain_tile(TerrainMesh mesh, const std::string& what = "terrain");

struct TerrainGridOptions {
  std::uint64_t seed = 0;
  TrackLayout layout;
  // a training grid's own level 0 for some difficulty parameters (difficulty_table.h); empty:
  // the paper's levels, as every evaluation uses
  LevelZeroValues level0_values;
  bool build_bullet = true;
  bool build_embree = true;
  std::shared_ptr<EmbreeDevice> device;  // null: EmbreeDevice::shared()
};

struct TerrainGridStats {
  double total_s = 0.0;              // wall time of the whole grid
  std::size_t triangles = 0;         // over all tiles
  std::size_t min_triangles = 0;     // per tile
  std::size_t max_triangles = 0;     // per tile
  std::size_t mesh_bytes = 0;        // TerrainMesh arrays
  std::size_t bullet_bytes = 0;      // Bullet copies, BVH, edge map
  std::int64_t embree_bytes = 0;     // Embree's own allocations for the grid's scenes
};

class TerrainGrid {
 public:
  explicit TerrainGrid(const TerrainGridOptions& options = {});

  const TerrainTile& tile(TerrainType type, int level) const;
  const TerrainGridOptions& options() const { return options_; }
  const TerrainGridStats& stats() const { return stats_; }

 private:
  TerrainGridOptions options_;
  std::array<TerrainTile, kNumTerrainTypes * kNumLevels> tiles_;
  TerrainGridStats stats_;
};

}  // namespace unipoint
