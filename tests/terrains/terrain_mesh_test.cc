// validate_mesh: each kind of bad mesh is a clear error naming the culprit.

#include "terrains/terrain_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unipoint {
namespace {

TerrainMesh two_triangles() {
  TerrainMesh m;
  m.vertices = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

std::string error_of(const TerrainMesh& m) {
  try {
    validate_mesh(m, "tile");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ValidateMesh, AcceptsAGoodMesh) { EXPECT_EQ(error_of(two_triangles()), "(no error)"); }

TEST(ValidateMesh, EachDefectIsNamed) {
  TerrainMesh m = two_triangles();
  m.vertices[7] = std::nanf("");
  EXPECT_EQ(error_of(m),
            "tile: vertex 2 has a non-finite coordinate (y = nan); expected finite numbers");

  m = two_triangles();
  m.vertices[3] = INFINITY;
  EXPECT_EQ(error_of(m),
            "tile: vertex 1 has a non-finite coordinate (x = inf); expected finite numbers");

  m = two_triangles();
  m.vertices[11] = 5e4f;
  EXPECT_EQ(error_of(m),
            "tile: vertex 3 has a huge coordinate (z = 50000 m); expected |coordinate| <= 10000 m");

  m = two_triangles();
  m.indices[4] = 9;
  EXPECT_EQ(error_of(m), "tile: triangle 1 refers to vertex 9; expected an index below 4");

  m = two_triangles();
  m.indices[5] = m.indices[4];
  EXPECT_EQ(error_of(m), "tile: triangle 1 (vertices 0, 2, 2) is degenerate (smallest altitude 0 "
                         "m); expected at least 1e-06 m");

  m = two_triangles();
  m.vertices[7] = 0.0f;  // vertex 2 onto the line through 0 and 1: collinear
  EXPECT_EQ(error_of(m), "tile: triangle 0 (vertices 0, 1, 2) is degenerate (smallest altitude 0 "
                         "m); expected at least 1e-06 m");

  m = TerrainMesh{};
  EXPECT_EQ(error_of(m), "tile: mesh is empty (0 vertices, 0 triangles); expected at least one "
                         "triangle");

  m = two_triangles();
  m.indices.pop_back();
  EXPECT_EQ(error_of(m), "tile: index array has 5 entries; expected a multiple of 3 (three per "
                         "triangle)");

  m = two_triangles();
  m.surface = {SurfaceKind::kGround};
  EXPECT_EQ(error_of(m), "tile: surface kinds given for 1 triangles; expected one per triangle (2)");
}

TEST(TerrainMesh, AabbAndMemory) {
  const TerrainMesh m = two_triangles();
  const auto [lo, hi] = m.aabb();
  EXPECT_EQ(lo, Eigen::Vector3f(0, 0, 0));
  EXPECT_EQ(hi, Eigen::Vector3f(1, 1, 0));
  EXPECT_GE(m.memory_bytes(), 12 * sizeof(float) + 6 * sizeof(std::uint32_t));
}

}  // namespace
}  // namespace unipoint
