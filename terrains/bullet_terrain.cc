#include "terrains/bullet_terrain.h"

#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>
#include <BulletCollision/CollisionShapes/btTriangleInfoMap.h>

namespace unipoint {

BulletTerrain::BulletTerrain(const TerrainMesh& mesh, const std::string& what) {
  validate_mesh(mesh, what);
  vertices_ = mesh.vertices;
  indices_.assign(mesh.indices.begin(), mesh.indices.end());  // < 2^26 triangles: fits an int

  btIndexedMesh part;
  part.m_numTriangles = static_cast<int>(num_triangles());
  part.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(indices_.data());
  part.m_triangleIndexStride = 3 * sizeof(int);
  part.m_numVertices = static_cast<int>(vertices_.size() / 3);
  part.m_vertexBase = reinterpret_cast<const unsigned char*>(vertices_.data());
  part.m_vertexStride = 3 * sizeof(float);
  part.m_indexType = PHY_INTEGER;
  part.m_vertexType = PHY_FLOAT;
  arrays_ = std::make_unique<btTriangleIndexVertexArray>();
  arrays_->addIndexedMesh(part, PHY_INTEGER);

  // quantized AABB compression: the tile is small, 16-bit quantization over it is sub-mm
  shape_ = std::make_unique<btBvhTriangleMeshShape>(arrays_.get(), true, true);
  edge_info_ = std::make_unique<btTriangleInfoMap>();
  btGenerateInternalEdgeInfo(shape_.get(), edge_info_.get());
}

BulletTerrain::~BulletTerrain() = default;

std::size_t BulletTerrain::memory_bytes() const {
  std::size_t bytes = sizeof(*this) + vertices_.capacity() * sizeof(float) +
                      indices_.capacity() * sizeof(int) + sizeof(btTriangleIndexVertexArray) +
                      sizeof(btBvhTriangleMeshShape);
  if (const btOptimizedBvh* bvh = shape_->getOptimizedBvh()) {
    bytes += bvh->calculateSerializeBufferSize();
  }
  if (edge_info_) bytes += edge_info_->calculateSerializeBufferSize();
  return bytes;
}

}  // namespace unipoint
