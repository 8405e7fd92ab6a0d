#include "engine/internal_edge_contacts.h"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/NarrowPhaseCollision/btManifoldPoint.h>

#include <mutex>
#include <utility>

namespace unipoint {
namespace {

bool is_triangle(const btCollisionObjectWrapper* w) {
  return w->getCollisionShape()->getShapeType() == TRIANGLE_SHAPE_PROXYTYPE;
}

// The point as seen from the other body: A and B swapped, the normal (on B) reversed.
void swap_sides(btManifoldPoint& cp) {
  std::swap(cp.m_localPointA, cp.m_localPointB);
  std::swap(cp.m_positionWorldOnA, cp.m_positionWorldOnB);
  cp.m_normalWorldOnB = -cp.m_normalWorldOnB;
}

bool adjust_internal_edge_contact(btManifoldPoint& cp, const btCollisionObjectWrapper* wrap0, int part0,
                                  int index0, const btCollisionObjectWrapper* wrap1, int part1, int index1) {
  // btAdjustInternalEdgeContacts reads the mesh as the point's body B (its normal and local point
  // on B); the manifold puts the terrain first or second by broadphase order
  if (is_triangle(wrap1)) {
    btAdjustInternalEdgeContacts(cp, wrap1, wrap0, part1, index1);
  } else if (is_triangle(wrap0)) {
    swap_sides(cp);
    btAdjustInternalEdgeContacts(cp, wrap0, wrap1, part0, index0);
    swap_sides(cp);
  }
  return true;  // Bullet ignores the value
}

}  // namespace

void smooth_internal_edge_contacts(btCollisionObject* terrain) {
  static std::once_flag installed;
  std::call_once(installed, [] { gContactAddedCallback = &adjust_internal_edge_contact; });
  terrain->setCollisionFlags(terrain->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
}

}  // namespace unipoint
