// Physics and sensors see the same world: 10,000 random rays hit the same point in Bullet's
// rayTest on the BulletTerrain shape and in the EmbreeScene (+-1 mm), or miss in both.

#include "terrains/bullet_terrain.h"

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <limits>
#include <memory>

#include "core/random_stream.h"
#include "terrains/embree_scene.h"
#include "terrains/terrain_generator.h"

namespace unipoint {
namespace {

// Distance from p to the nearest edge of any triangle of the mesh.
double distance_to_nearest_edge(const TerrainMesh& m, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = m.vertex(m.indices[3 * t + k]).cast<double>();
      const Eigen::Vector3d b = m.vertex(m.indices[3 * t + (k + 1) % 3]).cast<double>();
      const double u = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + u * (b - a) - p).norm());
    }
  }
  return best;
}

// A minimal collision world holding one static object that uses the shared terrain shape.
class RayWorld {
 public:
  explicit RayWorld(const BulletTerrain& terrain)
      : dispatcher_(&config_), world_(&dispatcher_, &broadphase_, &config_) {
    object_.setCollisionShape(terrain.shape());
    world_.addCollisionObject(&object_);
    world_.updateAabbs();
  }
  ~RayWorld() { world_.removeCollisionObject(&object_); }

  // hit distance along a unit ray, or -1 on a miss
  double cast(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float tmax) {
    const btVector3 from(o.x(), o.y(), o.z());
    const btVector3 to = from + btVector3(d.x(), d.y(), d.z()) * tmax;
    btCollisionWorld::ClosestRayResultCallback cb(from, to);
    world_.rayTest(from, to, cb);
    return cb.hasHit() ? double(cb.m_closestHitFraction) * tmax : -1.0;
  }

 private:
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btCollisionWorld world_;
  btCollisionObject object_;
};

TEST(BulletTerrain, TenThousandRandomRaysHitTheSamePointAsEmbree) {
  RandomEngine rng = make_stream(2026, 0, 0, StreamPurpose::kGeneric);
  int rays = 0, hits = 0, mismatches = 0, edge_grazes = 0;
  double worst_m = 0.0;
  for (TerrainType type : kAllTerrainTypes) {
    for (int level : {2, 9}) {
      const TerrainMesh mesh = generate_level_tile(type, level, 5);
      const BulletTerrain bullet(mesh);
      const EmbreeScene embree(EmbreeDevice::shared(), mesh);
      RayWorld world(bullet);
      const auto& b = mesh.meta.bounds;
      for (int i = 0; i < 625; ++i, ++rays) {
        // origins over and around the tile, directions from the sphere tilted downward so that
        // most rays hit (the rest check that both miss)
        const Eigen::Vector3f o(float(uniform(rng, b.x_min - 0.5, b.x_max + 0.5)),
                                float(uniform(rng, b.y_min - 0.5, b.y_max + 0.5)),
                                float(uniform(rng, 0.05, 3.0)));
        Eigen::Vector3f d(float(standard_normal(rng)), float(standard_normal(rng)),
                          float(standard_normal(rng) - 2.0));
        d.normalize();
        const float tmax = 30.0f;
        const RayHit e = embree.intersect(Ray{o, d, tmax});
        const double tb = world.cast(o, d, tmax);
        const bool eh = e.status == RayStatus::kHit, bh = tb >= 0.0;
        if (eh != bh) {
          // Bullet accepts hits a hair outside a triangle (btTriangleRaycastCallback's edge
          // tolerance, 1e-4 of the triangle's normal length: <= 0.4 mm on these tiles) where
          // Embree's watertight test misses: allowed within 1 mm of an edge, and counted
          const Eigen::Vector3d p = (o + d * float(bh ? tb : double(e.distance))).cast<double>();
          if (distance_to_nearest_edge(mesh, p) <= 1e-3) {
            ++edge_grazes;
            continue;
          }
          ++mismatches;
          ADD_FAILURE() << mesh.meta.type << " ray " << i << ": Embree " << (eh ? "hit" : "miss")
                        << ", Bullet " << (bh ? "hit" : "miss") << " at "
                        << (o + d * float(std::max(tb, 0.0))).transpose() << " from "
                        << o.transpose() << " dir " << d.transpose();
          continue;
        }
        if (!eh) continue;
        ++hits;
        const double err = std::abs(double(e.distance) - tb);  // unit direction: = point distance
        worst_m = std::max(worst_m, err);
        if (err > 1e-3) {
          ++mismatches;
          ADD_FAILURE() << mesh.meta.type << " ray " << i << ": Embree " << e.distance
                        << " m, Bullet " << tb << " m";
        }
      }
    }
  }
  EXPECT_EQ(rays, 10000);
  EXPECT_GT(hits, 6000);  // the comparison is about hits (rays also leave the 4 m wide tile)
  EXPECT_EQ(mismatches, 0);
  EXPECT_LE(edge_grazes, 10);

  std::cout << rays << " rays, " << hits << " hits in both, " << edge_grazes
            << " edge grazes, worst distance difference " << worst_m * 1e3 << " mm\n";
}

TEST(BulletTerrain, OneShapeServesSeveralWorlds) {
  const TerrainMesh mesh = generate_level_tile(TerrainType::kStairs, 9, 0);
  const BulletTerrain bullet(mesh);
  RayWorld a(bullet), b(bullet);
  const Eigen::Vector3f down(0, 0, -1);
  // the landing of level-9 stairs is 6 x 0.30 = 1.8 m high
  const Eigen::Vector3f over_landing(3.0f + 5 * 0.30f + 0.6f, 0.0f, 5.0f);
  EXPECT_NEAR(a.cast(over_landing, down, 10.0f), 5.0 - 1.8, 1e-5);
  EXPECT_NEAR(b.cast(over_landing, down, 10.0f), 5.0 - 1.8, 1e-5);
  EXPECT_EQ(bullet.num_triangles(), mesh.num_triangles());
  EXPECT_GT(bullet.memory_bytes(), mesh.num_triangles() * 12);
}

TEST(BulletTerrain, RejectsAnInvalidMesh) {
  TerrainMesh mesh = generate_level_tile(TerrainType::kPlatform, 0, 0);
  mesh.vertices[4] = std::nanf("");
  EXPECT_THROW(BulletTerrain(mesh, "bad tile"), std::runtime_error);
}

}  // namespace
}  // namespace unipoint
