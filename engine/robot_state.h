#pragma once
// A read-only snapshot of the simulated robot after a control step, for sensors, rewards,
// renderers and plug-ins. World frame W is z-up; B is the base (root link) frame.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace unipoint {

struct FootState {
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();  // sole frame: centre of the sole, z up
  Eigen::Vector3d velocity_W = Eigen::Vector3d::Zero();    // of the sole centre, m/s
  double acceleration_mps2 = 0.0;  // |mean a| of the sole centre over the control step, m/s^2
  bool contact = false;            // touched the terrain during the control step
  double contact_time_s = 0.0;     // control steps in contact since this stance began, s
  double air_time_s = 0.0;         // control steps without contact since this swing began, s
  double normal_force_n = 0.0;     // mean contact normal force over the control step
  // The same normal forces as a vector on the foot (world frame, N), mean over the control step:
  // vertical on level ground, tilted with the face it presses on (a riser: horizontal). Friction
  // is not in it, so its direction is the geometry's, not the gait's.
  Eigen::Vector3d contact_force_W = Eigen::Vector3d::Zero();
};

struct RobotState {
  double time_s = 0.0;                                    // since the episode start
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // base pose
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();        // base linear velocity, world
  Eigen::Vector3d w_WB_W = Eigen::Vector3d::Zero();        // base angular velocity, world
  Eigen::VectorXd q;          // all joint positions, rad                       (ndof)
  Eigen::VectorXd qd;         // all joint velocities, rad/s                    (ndof)
  Eigen::VectorXd tau_driven;  // PD torques of the driven joints, last substep (na)
  std::vector<Eigen::Isometry3d> X_W_bodies;  // every body frame (RobotModel::bodies())
  std::vector<char> body_contact;  // body touched the terrain during the control step (nbodies)
  std::vector<FootState> feet;     // robot.yaml feet order

  Eigen::Vector3d w_WB_B() const { return X_WB.linear().transpose() * w_WB_W; }
  Eigen::Vector3d v_WB_B() const { return X_WB.linear().transpose() * v_WB_W; }
  // gravity direction in the base frame (unit)
  Eigen::Vector3d projected_gravity_B() const {
    return X_WB.linear().transpose() * Eigen::Vector3d(0, 0, -1);
  }
  double yaw() const;
};

}  // namespace unipoint
