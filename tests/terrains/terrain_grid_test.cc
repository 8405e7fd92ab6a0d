// The 8 x 10 grid: every tile made once, equal to a freshly generated tile, shared read-only.

#include "terrains/terrain_grid.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "terrains/difficulty_table.h"

namespace unipoint {
namespace {

TEST(TerrainGrid, HoldsEveryTypeAtEveryLevel) {
  TerrainGridOptions options;
  options.seed = 5;
  const TerrainGrid grid(options);
  for (TerrainType t : kAllTerrainTypes) {
    for (int level = 0; level < kNumLevels; ++level) {
      const TerrainTile& tile = grid.tile(t, level);
      ASSERT_TRUE(tile.mesh && tile.bullet && tile.embree);
      EXPECT_EQ(tile.mesh->meta.type, terrain_type_name(t));
      EXPECT_EQ(tile.mesh->meta.level, level);
      EXPECT_DOUBLE_EQ(tile.mesh->meta.difficulty[0].value,
                       level_value(difficulty_ranges(t)[0], level));
      EXPECT_EQ(tile.bullet->num_triangles(), tile.mesh->num_triangles());
      EXPECT_EQ(tile.embree->num_triangles(), tile.mesh->num_triangles());
    }
  }
  // the cached tile is the tile the generator makes for the grid's seed
  const TerrainMesh fresh = generate_level_tile(TerrainType::kDiscrete, 7, 5);
  EXPECT_EQ(grid.tile(TerrainType::kDiscrete, 7).mesh->vertices, fresh.vertices);
  EXPECT_EQ(grid.tile(TerrainType::kDiscrete, 7).mesh->indices, fresh.indices);
  // the same object every time: shared, not regenerated
  EXPECT_EQ(&grid.tile(TerrainType::kGap, 3), &grid.tile(TerrainType::kGap, 3));
  EXPECT_THROW(grid.tile(TerrainType::kGap, 10), std::runtime_error);
}

TEST(TerrainGrid, StatsAddUp) {
  const TerrainGrid grid;
  const TerrainGridStats& s = grid.stats();
  std::size_t triangles = 0;
  for (TerrainType t : kAllTerrainTypes) {
    for (int l = 0; l < kNumLevels; ++l) triangles += grid.tile(t, l).mesh->num_triangles();
  }
  EXPECT_EQ(s.triangles, triangles);
  EXPECT_LE(s.min_triangles, s.max_triangles);
  EXPECT_GT(s.mesh_bytes, triangles * 3 * sizeof(std::uint32_t));
  EXPECT_GT(s.bullet_bytes, 0u);
  EXPECT_GT(s.embree_bytes, 0);
  EXPECT_GT(s.total_s, 0.0);
}

TEST(TerrainGrid, CanSkipBulletAndEmbree) {
  TerrainGridOptions options;
  options.build_bullet = false;
  options.build_embree = false;
  const TerrainGrid grid(options);
  EXPECT_TRUE(grid.tile(TerrainType::kStairs, 0).mesh);
  EXPECT_FALSE(grid.tile(TerrainType::kStairs, 0).bullet);
  EXPECT_FALSE(grid.tile(TerrainType::kStairs, 0).embree);
}

// A grid with its own level 0 for the step height: the stairs tiles are built to it (the first
// step's top 3 cm over the run-up at level 0, the paper's 30 cm steps at level 9), every other
// type is the paper's, and an unknown parameter fails before any tile is made.
TEST(TerrainGrid, LevelZeroValuesBuildTheirOwnLevels) {
  TerrainGridOptions options;
  options.seed = 5;
  options.build_bullet = options.build_embree = false;
  options.level0_values = {{"step_height", 0.03}};
  const TerrainGrid grid(options);
  const auto lowest_rise = [](const TerrainMesh& m) {  // smallest vertex height above the run-up
    double lowest = 1e9;
    for (std::size_t i = 2; i < m.vertices.size(); i += 3) {
      const double rise = m.vertices[i] - m.meta.start.z;
      if (rise > 1e-6) lowest = std::min(lowest, rise);
    }
    return lowest;
  };
  const TerrainMesh& stairs0 = *grid.tile(TerrainType::kStairs, 0).mesh;
  EXPECT_NEAR(stairs0.meta.difficulty_value("step_height"), 0.03, 1e-12);
  EXPECT_NEAR(lowest_rise(stairs0), 0.03, 1e-5);
  EXPECT_NEAR(grid.tile(TerrainType::kStairs, 9).mesh->meta.difficulty_value("step_height"), 0.30, 1e-12);
  const TerrainMesh paper0 = generate_level_tile(TerrainType::kStairs, 0, 5);
  EXPECT_NEAR(lowest_rise(paper0), 0.10, 1e-5);
  // the other types: the paper's tiles, vertex for vertex
  EXPECT_EQ(grid.tile(TerrainType::kPlatform, 0).mesh->vertices,
            generate_level_tile(TerrainType::kPlatform, 0, 5).vertices);
  options.level0_values = {{"stair_height", 0.03}};
  EXPECT_THROW(TerrainGrid{options}, std::invalid_argument);
}

}  // namespace
}  // namespace unipoint
