#pragma once
// One robot in one Bullet world: the builder (RobotModel -> btMultiBody with link colliders,
// collision filtering and joint limits) and the state access the engine needs,
// all in Eigen. Bullet types stay behind this header except for the world the caller owns and
// an escape hatch to the multibody.
//
// Frames: the "base" is the root link's URDF frame (not its centre of mass); joint i is degree of
// freedom i of RobotModel (bodies()[i + 1]).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string_view>
#include <vector>

#include "robots/robot_model.h"

class btMultiBody;
class btMultiBodyDynamicsWorld;
class btCollisionObject;

namespace unipoint {

struct BuildOptions {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // initial base pose
  Eigen::VectorXd q;                  // initial joint positions (empty: zeros)      (ndof)
  Eigen::VectorXd armature;           // kg m^2 added about each joint axis (empty: none) (ndof)
  bool fixed_base = false;
  bool self_collision = true;         // between non-adjacent bodies that do not touch at build
  bool joint_limits = true;           // URDF position limits as unilateral constraints
  double friction = 1.0;              // of every collider (Bullet multiplies it with the ground's)
  double collision_margin = 0.002;    // m, Bullet's convex margin (boxes keep their size)
  int collision_group = 1;            // Bullet broadphase filter group and mask
  int collision_mask = -1;
  // build-time domain randomization (nominal by default)
  Eigen::VectorXd body_mass_scale;    // per body, scales mass and inertia (empty: ones)
  double payload_kg = 0;              // point mass added at the base body's CoM
  Eigen::Vector3d base_com_offset_B = Eigen::Vector3d::Zero();  // shifts the base body's CoM
};

class SimRobot {
 public:
  // Builds the robot into `world` (which must outlive it). Throws std::runtime_error on options
  // that do not fit the model.
  SimRobot(std::shared_ptr<const RobotModel> model, btMultiBodyDynamicsWorld* world,
           const BuildOptions& options);
  ~SimRobot();  // removes everything it added from the world
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  const RobotModel& model() const { return *model_; }
  int num_dofs() const { return model_->num_dofs(); }

  // The dof of a moving URDF joint by name (throws naming it when absent or fixed).
  int dof(std::string_view joint_name) const { return model_->dof_of(joint_name, "SimRobot"); }

  // joint state (rad, rad/s)
  double joint_position(int dof) const;
  double joint_velocity(int dof) const;
  Eigen::VectorXd joint_positions() const;
  Eigen::VectorXd joint_velocities() const;
  // Teleports joints (velocities may be empty: zero) and updates the colliders.
  void set_joint_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd = {});
  // Adds a joint torque for the next physics step (Bullet clears it after each step).
  void add_joint_torque(int dof, double tau);

  // base state: pose of the root link frame, velocity of its origin and angular velocity (world)
  Eigen::Isometry3d base_pose() const;
  Eigen::Vector3d base_linear_velocity_W() const;
  Eigen::Vector3d base_angular_velocity_W() const;
  void set_base_state(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& v_W = {0, 0, 0},
                      const Eigen::Vector3d& w_W = {0, 0, 0});

  // Body frames in the world (RobotModel::bodies() order) and any link frame (sensor mounts).
  std::vector<Eigen::Isometry3d> body_poses() const;
  Eigen::Isometry3d link_pose(int link) const;

  // Mechanical energy of the simulated system (masses, inertias and armature as built).
  double kinetic_energy() const;
  double gravitational_energy(const Eigen::Vector3d& gravity_W) const;  // zero at z = 0
  double mass() const;  // as built (with scales and payload)

  void set_friction(double friction);
  // The body a collision object belongs to, or -1 if it is not one of this robot's.
  int body_of(const btCollisionObject* object) const;
  // Whether self-collision between two bodies is enabled after filtering.
  bool collides(int body_a, int body_b) const;

  btMultiBody* multibody() { return multibody_; }

 private:
  struct Impl;
  std::shared_ptr<const RobotModel> model_;
  btMultiBody* multibody_ = nullptr;
  std::unique_ptr<Impl> impl_;
};

}  // namespace unipoint
