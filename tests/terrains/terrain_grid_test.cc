// The 8 x 10 grid: every tile made once, equal to a freshly generated tile, shared read-only.

#include "terrains/terrain_grid.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace unipoint
