#pragma once
// The Bullet side of a TerrainMesh: a btBvhTriangleMeshShape over a btTriangleIndexVertexArray
// that views arrays owned here. Build it once per tile and share it read-only across every
// world that uses the tile (a static collision object per world may point at the same shape;
// Bullet only reads a static shape during collision detection and ray tests).
//
// Internal-edge information (btTriangleInfoMap) is generated too; an engine that wants smooth
// contacts across triangle edges enables it with btAdjustInternalEdgeContacts in its
// contact-added callback.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "terrains/terrain_mesh.h"

class btBvhTriangleMeshShape;
class btTriangleIndexVertexArray;
struct btTriangleInfoMap;

namespace unipoint {

class BulletTerrain {
 public:
  // Validates the mesh first (validate_mesh); `what` names it in error messages.
  explicit BulletTerrain(const TerrainMesh& mesh, const std::string& what = "terrain");
  ~BulletTerrain();
  BulletTerrain(const BulletTerrain&) = delete;
  BulletTerrain& operator=(const BulletTerrain&) = delete;

  // The shared shape (the caller must not modify it: no setLocalScaling, no refit).
  btBvhTriangleMeshShape* shape() const { return shape_.get(); }
  std::size_t num_triangles() const { return indices_.size() / 3; }
  // Vertex/index copies, the BVH and the edge map, approximately.
  std::size_t memory_bytes() const;

 private:
  std::vector<float> vertices_;  // (N x 3), world frame, m
  std::vector<int> indices_;     // (T x 3): Bullet reads PHY_INTEGER indices
  std::unique_ptr<btTriangleIndexVertexArray> arrays_;
  std::unique_ptr<btBvhTriangleMeshShape> shape_;
  std::unique_ptr<btTriangleInfoMap> edge_info_;
};

}  // namespace unipoint
