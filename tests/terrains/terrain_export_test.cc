// Export: every format by extension through assimp, FILE.json beside it, byte-identical for the
// same seed, and loadable again as the same tile.

#include "terrains/terrain_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "terrains/custom_terrain.h"
#include "terrains/terrain_generator.h"

namespace unipoint {
namespace {

namespace fs = std::filesystem;

class TerrainExport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("unipoint_export_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(TerrainExport, SameSeedGivesByteIdenticalFilesInEveryFormat) {
  for (const ExportFormat& f : export_formats()) {
    SCOPED_TRACE(f.extension);
    const TerrainMesh a = generate_level_tile(TerrainType::kDiscrete, 6, 42);
    const TerrainMesh b = generate_level_tile(TerrainType::kDiscrete, 6, 42);
    const TerrainMesh c = generate_level_tile(TerrainType::kDiscrete, 6, 43);
    fs::create_directories(dir_ / "a");
    fs::create_directories(dir_ / "b");
    fs::create_directories(dir_ / "c");
    const auto wa = export_terrain(a, dir_ / "a" / ("tile" + f.extension));
    const auto wb = export_terrain(b, dir_ / "b" / ("tile" + f.extension));
    const auto wc = export_terrain(c, dir_ / "c" / ("tile" + f.extension));
    ASSERT_EQ(wa.size(), wb.size());
    for (std::size_t i = 0; i < wa.size(); ++i) {
      EXPECT_EQ(wa[i].filename(), wb[i].filename());
      EXPECT_EQ(read_file(wa[i]), read_file(wb[i])) << wa[i];
    }
    // another seed is another layout: the mesh file differs
    EXPECT_NE(read_file(wa[0]), read_file(wc[0]));
  }
  // nothing temporary is left behind
  for (const auto& e : fs::recursive_directory_iterator(dir_)) {
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
  }
}

TEST_F(TerrainExport, TheJsonHoldsEveryMetadataField) {
  const TerrainMesh m = generate_level_tile(TerrainType::kStones, 9, 0);
  export_terrain(m, dir_ / "stones.obj");
  const auto j = nlohmann::json::parse(read_file(dir_ / "stones.obj.json"));
  EXPECT_EQ(j["type"], "stones");
  EXPECT_EQ(j["level"], 9);
  EXPECT_EQ(j["terrain_flag"], 6);
  EXPECT_DOUBLE_EQ(j["difficulty"]["stone_size"].get<double>(), 0.35);
  EXPECT_DOUBLE_EQ(j["difficulty"]["stone_spacing"].get<double>(), 0.50);
  EXPECT_DOUBLE_EQ(j["start_pose"]["x"].get<double>(), m.meta.start.x);
  EXPECT_DOUBLE_EQ(j["goal_x"].get<double>(), m.meta.goal_x);
  EXPECT_DOUBLE_EQ(j["midpoint_x"].get<double>(), m.meta.midpoint_x());
  EXPECT_DOUBLE_EQ(j["time_limit_s"].get<double>(), m.meta.time_limit_s);
  EXPECT_DOUBLE_EQ(j["track_bounds"]["x_max"].get<double>(), m.meta.bounds.x_max);
  EXPECT_DOUBLE_EQ(j["pit_floor_z"].get<double>(), -2.0);
  EXPECT_EQ(j["mesh"]["triangles"], m.num_triangles());
  EXPECT_EQ(j["geometry"].size(), m.meta.geometry.size());
}

TEST_F(TerrainExport, EveryFormatLoadsBackAsTheSameTile) {
  const TerrainMesh m = generate_level_tile(TerrainType::kStairs, 3, 0);
  for (const ExportFormat& f : export_formats()) {
    SCOPED_TRACE(f.extension);
    const fs::path path = dir_ / ("stairs" + f.extension);
    export_terrain(m, path);
    const TerrainMesh back = load_mesh_terrain(path);
    EXPECT_EQ(back.meta.type, "stairs");
    EXPECT_EQ(back.meta.level, 3);
    EXPECT_DOUBLE_EQ(back.meta.goal_x, m.meta.goal_x);
    EXPECT_EQ(back.meta.difficulty.size(), 1u);
    ASSERT_EQ(back.num_triangles(), m.num_triangles());
    EXPECT_EQ(back.surface, m.surface);
    // same triangles, same corners (float32 survives every format; glTF comes back z up)
    for (std::size_t t = 0; t < m.num_triangles(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3f a = m.vertex(m.indices[3 * t + k]);
        const Eigen::Vector3f b = back.vertex(back.indices[3 * t + k]);
        ASSERT_LT((a - b).norm(), 1e-6f) << "triangle " << t << " corner " << k;
      }
    }
  }
}

TEST_F(TerrainExport, UnknownExtensionAndBadMeshAreErrors) {
  const TerrainMesh m = generate_level_tile(TerrainType::kGap, 0, 0);
  try {
    export_terrain(m, dir_ / "tile.xyz");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (dir_ / "tile.xyz").string() +
                                         ": unknown mesh format '.xyz' (expected .obj, .ply, "
                                         ".stl, .gltf, .glb)");
  }
  TerrainMesh bad = m;
  bad.indices[5] = bad.indices[4];
  EXPECT_THROW(export_terrain(bad, dir_ / "bad.obj"), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir_ / "bad.obj"));
  EXPECT_FALSE(fs::exists(dir_ / "bad.obj.json"));
}

}  // namespace
}  // namespace unipoint
