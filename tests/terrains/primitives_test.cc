#include "terrains/primitives.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace unipoint {
namespace {

Eigen::Vector3f normal_of(const TerrainMesh& m, std::size_t t) {
  const Eigen::Vector3f a = m.vertex(m.indices[3 * t]), b = m.vertex(m.indices[3 * t + 1]),
                        c = m.vertex(m.indices[3 * t + 2]);
  return (b - a).cross(c - a).normalized();
}

TEST(Primitives, BoxHasTenTrianglesWithoutBottomAndTwelveWithIt) {
  Block b = make_box(0, 1, 0, 2, 0, 0.5);
  EXPECT_EQ(mesh_from_blocks(std::span(&b, 1), "box").num_triangles(), 10u);
  b.bottom_face = true;
  const TerrainMesh m = mesh_from_blocks(std::span(&b, 1), "box");
  EXPECT_EQ(m.num_triangles(), 12u);
  EXPECT_EQ(m.num_vertices(), 8u);
  EXPECT_EQ(m.surface.size(), 12u);
}

TEST(Primitives, FacesPointOutward) {
  Block b = make_box(-1, 1, -2, 2, -0.5, 0.5);
  b.bottom_face = true;
  const TerrainMesh m = mesh_from_blocks(std::span(&b, 1), "box");
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    const Eigen::Vector3f a = m.vertex(m.indices[3 * t]), bb = m.vertex(m.indices[3 * t + 1]),
                          c = m.vertex(m.indices[3 * t + 2]);
    const Eigen::Vector3f centroid = (a + bb + c) / 3.0f;
    // the box is centred on the origin: outward normals point away from it
    EXPECT_GT(normal_of(m, t).dot(centroid), 0.0f) << "triangle " << t;
  }
}

TEST(Primitives, RampWithZeroHeightEndDropsDegenerateFaces) {
  const Block r = make_ramp(0, 2, -1, 1, 0.0, 0.0, 1.0);
  const TerrainMesh m = mesh_from_blocks(std::span(&r, 1), "ramp");
  // top 2 + side triangles 1 + 1 + the +x end 2 (the -x end has zero height)
  EXPECT_EQ(m.num_triangles(), 6u);
  EXPECT_NO_THROW(validate_mesh(m, "ramp"));
  // the top rises at 0.5 in x
  const Eigen::Vector3f n = normal_of(m, 0);
  EXPECT_NEAR(-n.x() / n.z(), 0.5f, 1e-6f);
}

TEST(Primitives, PlateIsTwoTriangles) {
  const Block p = make_plate(0, 3, -2, 2, -2.0, SurfaceKind::kPitFloor);
  const TerrainMesh m = mesh_from_blocks(std::span(&p, 1), "plate");
  ASSERT_EQ(m.num_triangles(), 2u);
  EXPECT_EQ(m.surface[0], SurfaceKind::kPitFloor);
  EXPECT_NEAR(normal_of(m, 0).z(), 1.0f, 1e-6f);
}

TEST(Primitives, BadBlocksAreRejectedWithTheirIndex) {
  const Block blocks[] = {make_box(0, 1, 0, 1, 0, 1), make_box(1, 1, 0, 1, 0, 1)};
  try {
    mesh_from_blocks(blocks, "course.yaml");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "course.yaml: primitive 1: primitive has an empty footprint; expected x0 < x1 "
                 "and y0 < y1 (x [1, 1], y [0, 1], z_bottom 0, top 1 .. 1)");
  }
  const Block upside_down = make_box(0, 1, 0, 1, 1, 0);
  EXPECT_THROW(mesh_from_blocks(std::span(&upside_down, 1), "x"), std::runtime_error);
  const Block nan_box = make_box(0, std::nan(""), 0, 1, 0, 1);
  EXPECT_THROW(mesh_from_blocks(std::span(&nan_box, 1), "x"), std::runtime_error);
}

}  // namespace
}  // namespace unipoint
