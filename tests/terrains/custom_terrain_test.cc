// Custom terrain: YAML primitives and mesh files, good ones measured, bad ones each a clear error.

#include "terrains/custom_terrain.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "ray_probe.h"

// assimp 5.2's STL importer leaks its half-built mesh (~2.4 KB) when it throws on a truncated
// ASCII STL (bad_meshes/truncated.stl). That is assimp's bug, not ours: tell LeakSanitizer (in
// sanitizer builds; elsewhere this hook is never called) to ignore leaks from inside assimp only.
extern "C" const char* __lsan_default_suppressions() { return "leak:libassimp.so"; }

namespace unipoint {
namespace {

const std::filesystem::path kData = UNIPOINT_TESTDATA_DIR;

std::string error_of(const std::filesystem::path& path) {
  try {
    load_custom_terrain(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

// the message with the testdata folder cut off, so expectations read like the user sees them
std::string relative_error(const std::string& file) {
  std::string m = error_of(kData / file);
  const std::string prefix = (kData / "").string();
  for (std::size_t at; (at = m.find(prefix)) != std::string::npos;) m.erase(at, prefix.size());
  return m;
}

TEST(CustomTerrain, ACourseFromYamlPrimitives) {
  const TerrainMesh m = load_custom_terrain(kData / "good/course.yaml");
  EXPECT_EQ(m.meta.type, "custom");
  EXPECT_EQ(m.meta.level, -1);
  EXPECT_EQ(m.meta.terrain_flag, -1);
  EXPECT_DOUBLE_EQ(m.meta.start.x, 1.0);
  EXPECT_DOUBLE_EQ(m.meta.start.z, 0.0);
  EXPECT_DOUBLE_EQ(m.meta.goal_x, 9.0);
  EXPECT_DOUBLE_EQ(m.meta.time_limit_s, 25.0);
  EXPECT_DOUBLE_EQ(m.meta.bounds.y_max, 1.5);
  EXPECT_DOUBLE_EQ(*m.meta.pit_floor_z, -1.5);
  EXPECT_DOUBLE_EQ(m.meta.difficulty_value("ramp_height"), 0.4);
  // measured: the ramp rises 0.4 m over 2 m, the plank is 0.4 m wide over a 1.9 m deep pit
  const EmbreeScene s(EmbreeDevice::shared(), m);
  EXPECT_NEAR(testing::height_at(s, 4.0, 0.0), 0.2, 1e-5);
  EXPECT_NEAR(testing::height_at(s, 6.5, 0.0), 0.4, 1e-5);
  EXPECT_NEAR(testing::height_at(s, 6.5, 1.0), -1.5, 1e-5);
  const auto c = testing::crossings(s, {6.5f, 3.0f, 0.3f}, {0, -1, 0}, 6.0);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[1] - c[0], 0.4, 1e-5);
  // surface kinds follow the primitives
  int pit = 0;
  for (SurfaceKind k : m.surface) pit += k == SurfaceKind::kPitFloor;
  EXPECT_EQ(pit, 2);
}

TEST(CustomTerrain, DefaultsForWhatTheFileLeavesOut) {
  const TerrainMesh m = load_custom_terrain(kData / "good/minimal.yaml");
  EXPECT_DOUBLE_EQ(m.meta.bounds.x_min, 0.0);
  EXPECT_DOUBLE_EQ(m.meta.bounds.x_max, 6.0);
  EXPECT_DOUBLE_EQ(m.meta.start.x, 1.5);
  EXPECT_DOUBLE_EQ(m.meta.start.y, 0.0);
  EXPECT_NEAR(m.meta.start.z, 0.25, 1e-6);  // found by a ray cast onto the box
  EXPECT_DOUBLE_EQ(m.meta.goal_x, 4.0);
  EXPECT_DOUBLE_EQ(m.meta.time_limit_s, 5.0);  // 2.5 m at 0.5 m/s
}

struct BadFile {
  const char* file;
  const char* message;
};

class BadCustomFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadCustomFile, IsAClearError) {
  EXPECT_EQ(relative_error(GetParam().file), GetParam().message);
}

const BadFile kBadFiles[] = {
    {"bad_yaml/unknown_key.yaml",
     "bad_yaml/unknown_key.yaml:3:1: key 'goal': unknown key (expected one of: "
     "primitives, start, goal_x, time_limit_s, track_bounds, pit_floor_z, difficulty)"},
    {"bad_yaml/no_primitives.yaml",
     "bad_yaml/no_primitives.yaml:1:1: document: required key 'primitives' is missing "
     "(expected a list of box, ramp or plate)"},
    {"bad_yaml/empty_primitives.yaml",
     "bad_yaml/empty_primitives.yaml:1:13: key 'primitives': expected a non-empty list of "
     "primitives (box, ramp or plate)"},
    {"bad_yaml/unknown_primitive.yaml",
     "bad_yaml/unknown_primitive.yaml:2:5: key 'primitives[0]': unknown primitive "
     "'sphere' (expected box, ramp or plate)"},
    {"bad_yaml/short_vector.yaml",
     "bad_yaml/short_vector.yaml:2:32: key 'primitives[0].box.max': expected 3 numbers, "
     "got 2"},
    {"bad_yaml/inverted_box.yaml",
     "bad_yaml/inverted_box.yaml:2:10: key 'primitives[0].box': expected max > min along "
     "x, y and z"},
    {"bad_yaml/nan_coordinate.yaml",
     "bad_yaml/nan_coordinate.yaml:2:39: key 'primitives[0].box.max[2]': expected a "
     "finite number, got '.nan'"},
    {"bad_yaml/bad_surface.yaml",
     "bad_yaml/bad_surface.yaml:2:52: key 'primitives[0].box.surface': expected ground, "
     "obstacle or pit_floor, got 'lava'"},
    {"bad_yaml/unknown_box_key.yaml",
     "bad_yaml/unknown_box_key.yaml:2:43: key 'primitives[0].box.colour': unknown key "
     "(expected one of: min, max, surface, bottom)"},
    {"bad_yaml/ramp_below_bottom.yaml",
     "bad_yaml/ramp_below_bottom.yaml:2:11: key 'primitives[0].ramp': expected top_z >= "
     "the bottom height min[2]"},
    {"bad_yaml/track_too_short.yaml",
     "bad_yaml/track_too_short.yaml: the goal line (x = 0 m) does not lie ahead of the "
     "start (x = 1.5 m); expected a track at least 3.5 m long along +x, or explicit start "
     "and goal_x"},
    {"bad_yaml/two_keys_in_one_primitive.yaml",
     "bad_yaml/two_keys_in_one_primitive.yaml:2:5: key 'primitives[0]': expected a map "
     "with one key: box, ramp or plate"},
    {"bad_yaml/syntax_error.yaml",
     "bad_yaml/syntax_error.yaml:3:1: malformed YAML: end of map flow not found"},
    {"bad_yaml/start_off_terrain.yaml",
     "bad_yaml/start_off_terrain.yaml: no terrain under the start point (x = 1 m, y = 30 "
     "m); expected the start on the terrain"},
    {"bad_yaml/negative_time_limit.yaml",
     "bad_yaml/negative_time_limit.yaml:3:15: key 'time_limit_s': expected a positive "
     "number of seconds"},
    {"bad_yaml/huge_box.yaml",
     "bad_yaml/huge_box.yaml: vertex 1 has a huge coordinate (x = 2e+07 m); expected "
     "|coordinate| <= 10000 m"},
    {"bad_yaml/does_not_exist.yaml",
     "bad_yaml/does_not_exist.yaml: cannot open for reading"},
    {"bad_meshes/nan_vertex.obj",
     "bad_meshes/nan_vertex.obj: vertex 3 has a non-finite coordinate (x = nan); expected "
     "finite numbers"},
    {"bad_meshes/collinear_triangle.obj",
     "bad_meshes/collinear_triangle.obj: triangle 1 (vertices 0, 1, 3) is degenerate "
     "(smallest altitude 0 m); expected at least 1e-06 m"},
    {"bad_meshes/repeated_vertex.obj",
     "bad_meshes/repeated_vertex.obj: triangle 1 (vertices 0, 0, 1) is degenerate "
     "(smallest altitude 0 m); expected at least 1e-06 m"},
    {"bad_meshes/index_out_of_range.obj",
     "bad_meshes/index_out_of_range.obj: cannot read mesh: OBJ: vertex index out of range"},
    {"bad_meshes/huge_coordinate.obj",
     "bad_meshes/huge_coordinate.obj: vertex 3 has a huge coordinate (x = 2e+07 m); "
     "expected |coordinate| <= 10000 m"},
    {"bad_meshes/empty.obj",
     "bad_meshes/empty.obj: cannot read mesh: the file is empty"},
    {"bad_meshes/garbage.ply",
     "bad_meshes/garbage.ply: cannot read mesh: Invalid .ply file: Incorrect magic number "
     "(expected 'ply' or 'PLY')."},
    {"bad_meshes/no_faces.obj",
     "bad_meshes/no_faces.obj: cannot read mesh: Validation failed: Mesh  contains no "
     "faces"},
    {"bad_meshes/lines_only.obj",
     "bad_meshes/lines_only.obj: mesh 0 face 0 has 2 vertices; expected triangles (points "
     "and lines are no terrain)"},
    {"bad_meshes/truncated.stl",
     "bad_meshes/truncated.stl: cannot read mesh: STL: Invalid number of vertices"},
    {"bad_meshes/does_not_exist.obj",
     "bad_meshes/does_not_exist.obj: cannot read mesh: no such file"},
};

INSTANTIATE_TEST_SUITE_P(Corpus, BadCustomFile, ::testing::ValuesIn(kBadFiles),
                         [](const ::testing::TestParamInfo<BadFile>& info) {
                           std::string n = info.param.file;
                           for (char& c : n) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace unipoint
