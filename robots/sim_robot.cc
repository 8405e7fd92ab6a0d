#include "robots/sim_robot.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>
#include <string>

namespace unipoint {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btQuaternion bt_quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
btTransform bt(const Eigen::Isometry3d& X) {
  return btTransform(bt_quat(X.linear()), bt(X.translation()));
}
Eigen::Isometry3d eig(const btTransform& X) {
  const btQuaternion q = X.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = eig(X.getOrigin());
  return out;
}

// A link collider whose self-collision follows a per-pair table instead of Bullet's parent flags.
class FilteredLinkCollider : public btMultiBodyLinkCollider {
 public:
  FilteredLinkCollider(btMultiBody* mb, int link, const std::vector<char>* allowed, int bodies)
      : btMultiBodyLinkCollider(mb, link), allowed_(allowed), bodies_(bodies) {}
  bool checkCollideWithOverride(const btCollisionObject* co) const override {
    const btMultiBodyLinkCollider* other = btMultiBodyLinkCollider::upcast(co);
    if (other == nullptr || other->m_multiBody != m_multiBody) return true;
    if (!m_multiBody->hasSelfCollision() || allowed_->empty()) return false;
    return (*allowed_)[(m_link + 1) * bodies_ + (other->m_link + 1)] != 0;
  }

 private:
  const std::vector<char>* allowed_;
  int bodies_;
};

struct TouchCallback : public btCollisionWorld::ContactResultCallback {
  bool touching = false;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    if (cp.getDistance() < 0.005) touching = true;
    return 0;
  }
};

}  // namespace

struct SimRobot::Impl {
  btMultiBodyDynamicsWorld* world = nullptr;
  std::unique_ptr<btMultiBody> multibody;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<FilteredLinkCollider>> colliders;  // by body, null if none
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<char> allowed;                  // bodies x bodies self-collision table
  std::vector<Eigen::Isometry3d> X_BC;        // built CoM (principal) frame in each body frame
  std::vector<double> mass;                   // built masses
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;

  void update_colliders() {
    multibody->forwardKinematics(scratch_q, scratch_m);
    multibody->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
  }
};

SimRobot::SimRobot(std::shared_ptr<const RobotModel> model, btMultiBodyDynamicsWorld* world,
                   const BuildOptions& options)
    : model_(std::move(model)), impl_(std::make_unique<Impl>()) {
  const RobotModel& m = *model_;
  const int nb = static_cast<int>(m.bodies().size());
  const int ndof = m.num_dofs();
  auto check_size = [&](const Eigen::VectorXd& v, int n, const char* what) {
    if (v.size() != 0 && v.size() != n)
      throw std::runtime_error(std::string("BuildOptions.") + what + ": expected " +
                               std::to_string(n) + " values for " + m.source() + ", got " +
                               std::to_string(v.size()));
  };
  check_size(options.q, ndof, "q");
  check_size(options.armature, ndof, "armature");
  check_size(options.body_mass_scale, nb, "body_mass_scale");
  impl_->world = world;

  // inertials as built: scaled, with payload, CoM offset and armature, in principal axes
  std::vector<Eigen::Vector3d> principal(nb);
  impl_->X_BC.resize(nb);
  impl_->mass.resize(nb);
  for (int b = 0; b < nb; ++b) {
    const BodyInfo& body = m.bodies()[b];
    const double scale = options.body_mass_scale.size() ? options.body_mass_scale[b] : 1.0;
    if (!(scale > 0)) throw std::runtime_error("BuildOptions.body_mass_scale must be positive");
    double mass = body.mass * scale;
    Eigen::Vector3d com = body.com_B;
    Eigen::Matrix3d I = body.I_com_B * scale;
    if (b == 0) {
      com += options.base_com_offset_B;
      if (options.payload_kg != 0) {
        // a point mass at the (offset) CoM: the CoM stays, the rotational inertia does not change
        mass += options.payload_kg;
        if (!(mass > 0)) throw std::runtime_error("BuildOptions.payload_kg leaves no base mass");
      }
    }
    if (b > 0 && options.armature.size()) {
      const Eigen::Vector3d u = body.axis_J;
      I += options.armature[b - 1] * u * u.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (I + I.transpose()));
    Eigen::Matrix3d R = es.eigenvectors();
    if (R.determinant() < 0) R.col(2) = -R.col(2);
    principal[b] = es.eigenvalues();
    impl_->X_BC[b] = Eigen::Isometry3d::Identity();
    impl_->X_BC[b].linear() = R;
    impl_->X_BC[b].translation() = com;
    impl_->mass[b] = mass;
  }

  // the multibody: Bullet's link frames are our bodies' CoM frames
  impl_->multibody = std::make_unique<btMultiBody>(nb - 1, impl_->mass[0], bt(principal[0]),
                                                   options.fixed_base, /*canSleep=*/false);
  btMultiBody* mb = impl_->multibody.get();
  multibody_ = mb;
  for (int b = 1; b < nb; ++b) {
    const BodyInfo& body = m.bodies()[b];
    const Eigen::Isometry3d& X_PC = impl_->X_BC[body.parent_body];
    const Eigen::Isometry3d& X_BC = impl_->X_BC[b];
    const Eigen::Isometry3d X_CpJ = X_PC.inverse() * body.X_PJ;  // joint frame in parent CoM frame
    const Eigen::Matrix3d R_CpC = X_CpJ.linear() * X_BC.linear();
    mb->setupRevolute(b - 1, impl_->mass[b], bt(principal[b]), body.parent_body - 1,
                      bt_quat(R_CpC.transpose()), bt(X_BC.linear().transpose() * body.axis_J),
                      bt(X_CpJ.translation()), bt(X_BC.linear().transpose() * X_BC.translation()),
                      /*disableParentCollision=*/true);
  }
  mb->finalizeMultiDof();
  mb->setCanSleep(false);
  mb->setHasSelfCollision(options.self_collision);
  mb->setLinearDamping(0);
  mb->setAngularDamping(0);
  mb->setUseGyroTerm(true);
  world->addMultiBody(mb, options.collision_group, options.collision_mask);

  // colliders: one per body with shapes, a compound when offset or several
  impl_->colliders.resize(nb);
  for (int b = 0; b < nb; ++b) {
    const BodyInfo& body = m.bodies()[b];
    if (body.collisions.empty()) continue;
    std::vector<std::pair<btCollisionShape*, Eigen::Isometry3d>> parts;
    for (const Shape& s : body.collisions) {
      std::unique_ptr<btCollisionShape> shape;
      switch (s.kind) {
        case Shape::Kind::kBox: shape = std::make_unique<btBoxShape>(bt(0.5 * s.box_size)); break;
        case Shape::Kind::kSphere: shape = std::make_unique<btSphereShape>(s.radius); break;
        case Shape::Kind::kCylinder:
          shape = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, 0.5 * s.length));
          break;
        case Shape::Kind::kMesh: {
          auto hull = std::make_unique<btConvexHullShape>();
          for (const Eigen::Vector3d& v : s.mesh->vertices)
            hull->addPoint(bt(v.cwiseProduct(s.mesh_scale)), false);
          hull->recalcLocalAabb();
          hull->optimizeConvexHull();
          shape = std::move(hull);
          break;
        }
      }
      if (s.kind != Shape::Kind::kSphere) shape->setMargin(options.collision_margin);
      parts.emplace_back(shape.get(), impl_->X_BC[b].inverse() * s.X_LS);
      impl_->shapes.push_back(std::move(shape));
    }
    btCollisionShape* root_shape = parts.front().first;
    if (parts.size() > 1 || !parts.front().second.isApprox(Eigen::Isometry3d::Identity(), 1e-12)) {
      auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
      for (const auto& [shape, X_CS] : parts) compound->addChildShape(bt(X_CS), shape);
      root_shape = compound.get();
      impl_->shapes.push_back(std::move(compound));
    }
    auto collider = std::make_unique<FilteredLinkCollider>(mb, b - 1, &impl_->allowed, nb);
    collider->setCollisionShape(root_shape);
    collider->setFriction(options.friction);
    collider->setRestitution(0);
    collider->setActivationState(DISABLE_DEACTIVATION);
    if (b == 0)
      mb->setBaseCollider(collider.get());
    else
      mb->getLink(b - 1).m_collider = collider.get();
    impl_->colliders[b] = std::move(collider);
  }

  // self-collision table: no pair of adjacent bodies, no pair that touches at the zero pose or the
  // build pose (those would be in contact for ever: housings nested in each other)
  impl_->allowed.assign(static_cast<size_t>(nb) * nb, 1);
  for (int b = 0; b < nb; ++b) {
    impl_->allowed[b * nb + b] = 0;
    const int p = m.bodies()[b].parent_body;
    if (p >= 0) impl_->allowed[b * nb + p] = impl_->allowed[p * nb + b] = 0;
  }
  mb->setBaseWorldTransform(bt(options.X_WB * impl_->X_BC[0]));
  for (int d = 0; d < ndof; ++d) mb->setJointPos(d, 0);
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1)
      for (int d = 0; d < ndof; ++d) mb->setJointPos(d, options.q.size() ? options.q[d] : 0.0);
    impl_->update_colliders();
    for (int a = 0; a < nb; ++a)
      for (int b = a + 1; b < nb; ++b) {
        if (!impl_->colliders[a] || !impl_->colliders[b] || !impl_->allowed[a * nb + b]) continue;
        TouchCallback touch;
        world->contactPairTest(impl_->colliders[a].get(), impl_->colliders[b].get(), touch);
        if (touch.touching) impl_->allowed[a * nb + b] = impl_->allowed[b * nb + a] = 0;
      }
  }
  for (int b = 0; b < nb; ++b)
    if (impl_->colliders[b])
      world->addCollisionObject(impl_->colliders[b].get(), options.collision_group,
                                options.collision_mask);
  // the pair tests ran before the colliders joined the world (Bullet tests them directly)

  // joint limits
  for (int d = 0; d < ndof; ++d) {
    const JointInfo& j = m.dof_joint(d);
    if (options.joint_limits && j.kind == JointInfo::Kind::kRevolute) {
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(mb, d, j.lower, j.upper);
      world->addMultiBodyConstraint(limit.get());
      impl_->constraints.push_back(std::move(limit));
    }
  }
  impl_->update_colliders();
}

SimRobot::~SimRobot() {
  btMultiBodyDynamicsWorld* w = impl_->world;
  for (auto& c : impl_->constraints) w->removeMultiBodyConstraint(c.get());
  for (auto& c : impl_->colliders)
    if (c) w->removeCollisionObject(c.get());
  w->removeMultiBody(impl_->multibody.get());
}

double SimRobot::joint_position(int dof) const { return multibody_->getJointPos(dof); }
double SimRobot::joint_velocity(int dof) const { return multibody_->getJointVel(dof); }

Eigen::VectorXd SimRobot::joint_positions() const {
  Eigen::VectorXd q(num_dofs());
  for (int d = 0; d < num_dofs(); ++d) q[d] = multibody_->getJointPos(d);
  return q;
}

Eigen::VectorXd SimRobot::joint_velocities() const {
  Eigen::VectorXd qd(num_dofs());
  for (int d = 0; d < num_dofs(); ++d) qd[d] = multibody_->getJointVel(d);
  return qd;
}

void SimRobot::set_joint_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  if (q.size() != num_dofs() || (qd.size() != 0 && qd.size() != num_dofs()))
    throw std::runtime_error("set_joint_state: expected " + std::to_string(num_dofs()) + " values");
  for (int d = 0; d < num_dofs(); ++d) {
    multibody_->setJointPos(d, q[d]);
    multibody_->setJointVel(d, qd.size() ? qd[d] : 0.0);
  }
  impl_->update_colliders();
}

void SimRobot::add_joint_torque(int dof, double tau) { multibody_->addJointTorque(dof, tau); }

Eigen::Isometry3d SimRobot::base_pose() const {
  return eig(multibody_->getBaseWorldTransform()) * impl_->X_BC[0].inverse();
}

Eigen::Vector3d SimRobot::base_angular_velocity_W() const { return eig(multibody_->getBaseOmega()); }

Eigen::Vector3d SimRobot::base_linear_velocity_W() const {
  const Eigen::Vector3d p_com = eig(multibody_->getBasePos());
  const Eigen::Vector3d p_origin = base_pose().translation();
  return eig(multibody_->getBaseVel()) + base_angular_velocity_W().cross(p_origin - p_com);
}

void SimRobot::set_base_state(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& v_W,
                              const Eigen::Vector3d& w_W) {
  const Eigen::Isometry3d X_WC = X_WB * impl_->X_BC[0];
  multibody_->setBaseWorldTransform(bt(X_WC));
  multibody_->setBaseVel(bt(v_W + w_W.cross(X_WC.translation() - X_WB.translation())));
  multibody_->setBaseOmega(bt(w_W));
  impl_->update_colliders();
}

std::vector<Eigen::Isometry3d> SimRobot::body_poses() const {
  return model_->forward_kinematics(joint_positions(), base_pose());
}

Eigen::Isometry3d SimRobot::link_pose(int link) const {
  return model_->link_pose(body_poses(), link);
}

double SimRobot::kinetic_energy() const {
  const int n = multibody_->getNumLinks();
  btAlignedObjectArray<btVector3> omega, vel;
  omega.resize(n + 1);
  vel.resize(n + 1);
  multibody_->compTreeLinkVelocities(&omega[0], &vel[0]);
  auto body_ke = [](double m, const btVector3& I, const btVector3& w, const btVector3& v) {
    return 0.5 * m * v.length2() +
           0.5 * (I.x() * w.x() * w.x() + I.y() * w.y() * w.y() + I.z() * w.z() * w.z());
  };
  double ke = body_ke(multibody_->getBaseMass(), multibody_->getBaseInertia(), omega[0], vel[0]);
  for (int i = 0; i < n; ++i)
    ke += body_ke(multibody_->getLinkMass(i), multibody_->getLinkInertia(i), omega[i + 1],
                  vel[i + 1]);
  return ke;
}

double SimRobot::gravitational_energy(const Eigen::Vector3d& gravity_W) const {
  const std::vector<Eigen::Isometry3d> X = body_poses();
  double pe = 0;
  for (size_t b = 0; b < X.size(); ++b)
    pe -= impl_->mass[b] * gravity_W.dot(X[b] * impl_->X_BC[b].translation());
  return pe;
}

double SimRobot::mass() const {
  double total = 0;
  for (double m : impl_->mass) total += m;
  return total;
}

void SimRobot::set_friction(double friction) {
  for (auto& c : impl_->colliders)
    if (c) c->setFriction(friction);
}

int SimRobot::body_of(const btCollisionObject* object) const {
  const btMultiBodyLinkCollider* c = btMultiBodyLinkCollider::upcast(object);
  if (c == nullptr || c->m_multiBody != multibody_) return -1;
  return c->m_link + 1;
}

bool SimRobot::collides(int a, int b) const {
  const int nb = static_cast<int>(model_->bodies().size());
  return multibody_->hasSelfCollision() && impl_->allowed[a * nb + b] != 0;
}

}  // namespace unipoint
