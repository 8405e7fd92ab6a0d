// The Embree wrapper: analytic distances on a box, batched casts equal single casts, bad rays
// rejected before Embree, bad meshes rejected before the scene is built.

#include "terrains/embree_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random_stream.h"
#include "terrains/primitives.h"
#include "terrains/terrain_generator.h"

namespace unipoint {
namespace {

TerrainMesh unit_box() {
  Block b = make_box(-1, 1, -1, 1, -1, 1);
  b.bottom_face = true;
  return mesh_from_blocks(std::span(&b, 1), "box");
}

TEST(EmbreeScene, DistancesToABoxAreAnalytic) {
  const EmbreeScene s(EmbreeDevice::shared(), unit_box());
  // from outside: 5 m to the centre, the face is 1 m before it
  RayHit h = s.intersect(Ray{{5, 0.3f, -0.2f}, {-1, 0, 0}, 100});
  ASSERT_EQ(h.status, RayStatus::kHit);
  EXPECT_NEAR(h.distance, 4.0f, 1e-6f);
  // from inside, the back face is hit (no culling, as in Bullet)
  h = s.intersect(Ray{{0, 0, 0}, {0, 0, 1}, 100});
  ASSERT_EQ(h.status, RayStatus::kHit);
  EXPECT_NEAR(h.distance, 1.0f, 1e-6f);
  // a diagonal onto the top face
  const Eigen::Vector3f d = Eigen::Vector3f(1, 0, -1).normalized();
  h = s.intersect(Ray{{-2, 0, 2}, d, 100});
  ASSERT_EQ(h.status, RayStatus::kHit);
  EXPECT_NEAR(h.distance, std::sqrt(2.0f), 1e-6f);
  // tmax short of the box, and a ray pointing away: misses
  EXPECT_EQ(s.intersect(Ray{{5, 0, 0}, {-1, 0, 0}, 3.9f}).status, RayStatus::kMiss);
  EXPECT_EQ(s.intersect(Ray{{5, 0, 0}, {1, 0, 0}, 100}).status, RayStatus::kMiss);
  EXPECT_TRUE(std::isinf(s.intersect(Ray{{5, 0, 0}, {1, 0, 0}, 100}).distance));
}

TEST(EmbreeScene, TheTriangleIdIsTheMeshTriangle) {
  const TerrainMesh m = unit_box();
  const EmbreeScene s(EmbreeDevice::shared(), m);
  const RayHit h = s.intersect(Ray{{0.2f, 0.1f, 5}, {0, 0, -1}, 100});
  ASSERT_EQ(h.status, RayStatus::kHit);
  ASSERT_LT(h.triangle, m.num_triangles());
  // the top face: every corner of the triangle at z = 1
  for (int k = 0; k < 3; ++k) EXPECT_EQ(m.vertex(m.indices[3 * h.triangle + k]).z(), 1.0f);
}

TEST(EmbreeScene, BatchesEqualSingleRaysAndBadRaysAreRejected) {
  const TerrainMesh tile = generate_level_tile(TerrainType::kStones, 5, 0);
  const EmbreeScene s(EmbreeDevice::shared(), tile);
  RandomEngine rng = make_stream(3, 0, 0, StreamPurpose::kGeneric);
  std::vector<Ray> rays;
  for (int i = 0; i < 1000; ++i) {
    Eigen::Vector3f d(float(standard_normal(rng)), float(standard_normal(rng)),
                      float(standard_normal(rng) - 1.0));
    rays.push_back(Ray{{float(uniform(rng, 0, 12)), float(uniform(rng, -2, 2)), 1.5f},
                       d.normalized(), 20.0f});
  }
  // poison a few, spread over packets
  rays[3].origin_W.x() = std::nanf("");
  rays[64].dir_W = {0, 0, -2};  // not unit
  rays[65].dir_W.y() = INFINITY;
  rays[500].tmax = -1.0f;
  rays[999].tmax = std::nanf("");
  std::vector<RayHit> hits(rays.size());
  EXPECT_EQ(s.intersect(rays, hits), 5u);
  for (std::size_t i : {3, 64, 65, 500, 999}) EXPECT_EQ(hits[i].status, RayStatus::kRejected) << i;
  int hit_count = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (hits[i].status == RayStatus::kRejected) continue;
    const RayHit one = s.intersect(rays[i]);
    EXPECT_EQ(one.status, hits[i].status) << i;
    EXPECT_EQ(one.distance, hits[i].distance) << i;
    EXPECT_EQ(one.triangle, hits[i].triangle) << i;
    hit_count += one.status == RayStatus::kHit;
  }
  EXPECT_GT(hit_count, 300);
  std::vector<RayHit> too_few(3);
  EXPECT_THROW(s.intersect(rays, too_few), std::invalid_argument);
}

TEST(EmbreeScene, RefusesMeshesEmbreeWouldSilentlyDrop) {
  TerrainMesh m = unit_box();
  m.vertices[2] = std::nanf("");
  EXPECT_THROW(EmbreeScene(EmbreeDevice::shared(), m, "nan box"), std::runtime_error);
  m = unit_box();
  m.vertices[0] = 1e9f;
  EXPECT_THROW(EmbreeScene(EmbreeDevice::shared(), m, "huge box"), std::runtime_error);
}

TEST(EmbreeDevice, BadConfigurationIsAnErrorAndMemoryIsCounted) {
  // Embree reports an unknown configuration token through the error callback or the return
  EXPECT_THROW(
      {
        EmbreeDevice d("threads=notanumber,no_such_option=1");
        d.throw_if_error("device");
      },
      std::runtime_error);
  auto device = std::make_shared<EmbreeDevice>();
  const std::int64_t before = device->allocated_bytes();
  {
    const EmbreeScene s(device, generate_level_tile(TerrainType::kDiscrete, 0, 0));
    EXPECT_GT(device->allocated_bytes(), before);
  }
}

}  // namespace
}  // namespace unipoint
