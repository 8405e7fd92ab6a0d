#include "terrains/terrain_grid.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <utility>

namespace unipoint {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TerrainTile make_terrain_tile(TerrainMesh mesh, const std::string& what) {
  TerrainTile t;
  t.mesh = std::make_shared<const TerrainMesh>(std::move(mesh));
  t.bullet = std::make_shared<const BulletTerrain>(*t.mesh, what);
  t.embree = std::make_shared<const EmbreeScene>(EmbreeDevice::shared(), *t.mesh, what);
  return t;
}

TerrainGrid::TerrainGrid(const TerrainGridOptions& options) : options_(options) {
  check_level_zero_values(options_.level0_values);  // an unknown name fails before any tile is made
  if (options_.build_embree && !options_.device) options_.device = EmbreeDevice::shared();
  const std::int64_t embree_before =
      options_.build_embree ? options_.device->allocated_bytes() : 0;
  const auto t_grid = std::chrono::steady_clock::now();
  stats_.min_triangles = std::numeric_limits<std::size_t>::max();
  for (TerrainType type : kAllTerrainTypes) {
    for (int level = 0; level < kNumLevels; ++level) {
      TerrainTile& t = tiles_[terrain_index(type) * kNumLevels + level];
      const std::string name =
          std::string(terrain_type_name(type)) + " level " + std::to_string(level);
      auto t0 = std::chrono::steady_clock::now();
      t.mesh = std::make_shared<const TerrainMesh>(
          generate_level_tile(type, level, options_.seed, options_.layout, options_.level0_values));
      t.generate_s = seconds_since(t0);
      if (options_.build_bullet) {
        t0 = std::chrono::steady_clock::now();
        t.bullet = std::make_shared<const BulletTerrain>(*t.mesh, name);
        t.bullet_s = seconds_since(t0);
        stats_.bullet_bytes += t.bullet->memory_bytes();
      }
      if (options_.build_embree) {
        t0 = std::chrono::steady_clock::now();
        t.embree = std::make_shared<const EmbreeScene>(options_.device, *t.mesh, name);
        t.embree_s = seconds_since(t0);
      }
      const std::size_t n = t.mesh->num_triangles();
      stats_.triangles += n;
      stats_.min_triangles = std::min(stats_.min_triangles, n);
      stats_.max_triangles = std::max(stats_.max_triangles, n);
      stats_.mesh_bytes += t.mesh->memory_bytes();
    }
  }
  stats_.total_s = seconds_since(t_grid);
  if (options_.build_embree) stats_.embree_bytes = options_.device->allocated_bytes() - embree_before;
}

const TerrainTile& TerrainGrid::tile(TerrainType type, int level) const {
  check_level(level);
  return tiles_[terrain_index(type) * kNumLevels + level];
}

}  // namespace unipoint
