// Two-level scenes: instance indices in hits, poses that move instances exactly, commits
// enforced, and the ray checks (NaN, inf, tmin) that keep bad rays away from Embree.

#include "terrains/embree_instances.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "terrains/primitives.h"

namespace unipoint {
namespace {

std::shared_ptr<const EmbreeScene> box_scene(double half) {
  Block b = make_box(-half, half, -half, half, -half, half);
  b.bottom_face = true;
  return std::make_shared<const EmbreeScene>(EmbreeDevice::shared(),
                                             mesh_from_blocks(std::span(&b, 1), "box"));
}

Eigen::Isometry3f at(float x, float y, float z) {
  Eigen::Isometry3f X = Eigen::Isometry3f::Identity();
  X.translation() = Eigen::Vector3f(x, y, z);
  return X;
}

TEST(EmbreeInstanceScene, HitsNameTheInstanceAndFollowItsPose) {
  EmbreeInstanceScene s(EmbreeDevice::shared());
  const auto unit = box_scene(0.5);
  EXPECT_EQ(s.add(unit), 0u);
  EXPECT_EQ(s.add(unit), 1u);  // one BVH, two placements
  s.set_pose(1, at(3, 0, 0));
  s.commit();
  // along +x from x = -5: the first box's face at -0.5, 4.5 m away
  RayHit h = s.intersect(Ray{{-5, 0.1f, 0.2f}, {1, 0, 0}, 100});
  ASSERT_EQ(h.status, RayStatus::kHit);
  EXPECT_EQ(h.instance, 0u);
  EXPECT_NEAR(h.distance, 4.5f, 1e-5f);
  // from between the boxes toward the second: its face at 2.5
  h = s.intersect(Ray{{1, 0.1f, 0.2f}, {1, 0, 0}, 100});
  ASSERT_EQ(h.status, RayStatus::kHit);
  EXPECT_EQ(h.instance, 1u);
  EXPECT_NEAR(h.distance, 1.5f, 1e-5f);
  // moved and rotated 90 deg about z: a 0.5 half-width still, now centred at (1.75, 0, 0)
  Eigen::Isometry3f X = at(1.75f, 0, 0);
  X.rotate(Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitZ()));
  s.set_pose(1, X);
  EXPECT_THROW(s.intersect(Ray{{1, 0, 0}, {1, 0, 0}, 100}), std::logic_error);
  s.commit();
  h = s.intersect(Ray{{1, 0.1f, 0.2f}, {1, 0, 0}, 100});
  ASSERT_EQ(h.status, RayStatus::kHit);
  EXPECT_EQ(h.instance, 1u);
  EXPECT_NEAR(h.distance, 0.25f, 1e-5f);
}

TEST(EmbreeInstanceScene, AnotherSceneBehindTheSameInstance) {
  EmbreeInstanceScene s(EmbreeDevice::shared());
  s.add(box_scene(0.5));
  s.commit();
  EXPECT_NEAR(s.intersect(Ray{{0, 0, 5}, {0, 0, -1}, 100}).distance, 4.5f, 1e-5f);
  s.set_scene(0, box_scene(1.0));
  s.commit();
  EXPECT_NEAR(s.intersect(Ray{{0, 0, 5}, {0, 0, -1}, 100}).distance, 4.0f, 1e-5f);
  EXPECT_THROW(s.set_pose(1, at(0, 0, 0)), std::out_of_range);
}

TEST(EmbreeInstanceScene, TminSkipsNearSurfacesAndBadRaysNeverReachEmbree) {
  EmbreeInstanceScene s(EmbreeDevice::shared());
  s.add(box_scene(0.5));
  s.add(box_scene(0.5));
  s.set_pose(1, at(2, 0, 0));
  s.commit();
  // from the first box's centre: its own wall at 0.5 is skipped with tmin 0.6
  Ray r{{0, 0, 0}, {1, 0, 0}, 100};
  EXPECT_NEAR(s.intersect(r).distance, 0.5f, 1e-5f);
  r.tmin = 0.6f;
  const RayHit h = s.intersect(r);
  EXPECT_EQ(h.instance, 1u);
  EXPECT_NEAR(h.distance, 1.5f, 1e-5f);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  const Ray bad[] = {
      Ray{{nan, 0, 0}, {1, 0, 0}, 100},       Ray{{inf, 0, 0}, {1, 0, 0}, 100},
      Ray{{0, 0, 0}, {nan, 0, 0}, 100},       Ray{{0, 0, 0}, {inf, 0, 0}, 100},
      Ray{{0, 0, 0}, {1, 0, 0}, nan},         Ray{{0, 0, 0}, {1, 0, 0}, -1},
      Ray{{0, 0, 0}, {1, 0, 0}, 100, nan},    Ray{{0, 0, 0}, {1, 0, 0}, 100, inf},
      Ray{{0, 0, 0}, {1, 0, 0}, 100, -0.1f},  Ray{{0, 0, 0}, {1, 0, 0}, 1, 2},
      Ray{{0, 0, 0}, {2, 0, 0}, 100},
  };
  std::vector<RayHit> hits(std::size(bad));
  EXPECT_EQ(s.intersect(bad, hits), std::size(bad));
  for (const RayHit& b : hits) {
    EXPECT_EQ(b.status, RayStatus::kRejected);
    EXPECT_TRUE(std::isinf(b.distance));
  }
  // an infinite tmax is a valid "search to infinity"
  EXPECT_EQ(s.intersect(Ray{{-5, 0, 0}, {1, 0, 0}, inf}).status, RayStatus::kHit);
}

}  // namespace
}  // namespace unipoint
