#include "robots/physics_world.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <algorithm>
#include <vector>

namespace unipoint {

struct PhysicsWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
};

PhysicsWorld::PhysicsWorld(const PhysicsSettings& settings)
    : settings_(settings), impl_(std::make_unique<Impl>()) {
  btMultiBodyDynamicsWorld& w = impl_->world;
  // contact points from 2 cm apart (not Bullet's default of 2 % of the smaller shape's size, 3 mm
  // for a foot): a foot landing at 2.4 m/s moves 1.2 cm per 5 ms step, and a point seen early is a
  // speculative contact that stops it at the surface instead of 2 cm inside
  impl_->dispatcher.setDispatcherFlags(impl_->dispatcher.getDispatcherFlags() &
                                       ~btCollisionDispatcher::CD_USE_RELATIVE_CONTACT_BREAKING_THRESHOLD);
  w.setGravity(btVector3(settings.gravity_W.x(), settings.gravity_W.y(), settings.gravity_W.z()));
  btContactSolverInfo& info = w.getSolverInfo();
  info.m_numIterations = settings.solver_iterations;
  info.m_erp2 = settings.contact_erp;
  info.m_timeStep = settings.dt;
  // no random constraint order: the same inputs give the same impulses
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
  // keep Bullet's island splitting on: with setSplitIslands(false) Bullet 3.24 passes the count of
  // rigid-body constraints for the multibody ones and silently drops every joint limit and motor
}

PhysicsWorld::~PhysicsWorld() {
  for (auto& o : impl_->objects) impl_->world.removeCollisionObject(o.get());
}

btMultiBodyDynamicsWorld* PhysicsWorld::world() { return &impl_->world; }

const btCollisionObject* PhysicsWorld::add_ground_plane(double height, double friction) {
  auto shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), height);
  auto object = std::make_unique<btCollisionObject>();
  object->setCollisionShape(shape.get());
  object->setFriction(friction);
  object->setRestitution(0);
  impl_->world.addCollisionObject(object.get(), btBroadphaseProxy::StaticFilter,
                                  btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  impl_->shapes.push_back(std::move(shape));
  impl_->objects.push_back(std::move(object));
  return impl_->objects.back().get();
}

void PhysicsWorld::step() {
  // maxSubSteps = 0: one step of exactly dt, no clock accumulator
  impl_->world.stepSimulation(settings_.dt, 0, settings_.dt);
}

ContactStats PhysicsWorld::contact_stats() const {
  ContactStats stats;
  btDispatcher* d = impl_->world.getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = d->getManifoldByIndexInternal(m);
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const double dist = manifold->getContactPoint(p).getDistance();
      ++stats.manifold_points;
      if (dist > 0) continue;
      ++stats.points;
      stats.deepest_penetration = std::max(stats.deepest_penetration, -dist);
    }
  }
  return stats;
}

}  // namespace unipoint
