#pragma once
// A robot ready to simulate: robot.yaml and its URDF read and cross-checked, plus the two things
// every user of it does — build it standing in its default stance, and drive it with PD torques.

#include <Eigen/Core>

#include <filesystem>
#include <memory>
#include <vector>

#include "robots/actuator.h"
#include "robots/domain_randomization.h"
#include "robots/robot_config.h"
#include "robots/robot_model.h"
#include "robots/sim_robot.h"

namespace unipoint {

struct RobotAsset {
  RobotConfig config;
  std::shared_ptr<const RobotModel> model;
  std::vector<int> driven_dofs;          // model dof of each action index          (na)
  std::vector<int> locked_dofs;          // model dofs held at zero
  Eigen::VectorXd default_q;             // default stance, rad                      (ndof)
  Eigen::VectorXd default_action_q;      // default stance of the driven joints      (na)
  Eigen::VectorXd armature;              // kg m^2                                   (ndof)
  PdActuatorSet actuators;               // gains and envelopes of the driven joints (na)
  PdActuatorSet locked_actuators;        // the same for the locked joints, held at zero
  std::vector<int> illegal_contact_bodies;
  std::vector<int> foot_links;           // URDF links
  std::vector<int> foot_bodies;
  std::vector<int> sensor_frame_links;   // URDF links, config.sensor_frames order
  double standing_base_height = 0;       // m: base z with the lowest collider on z = 0 (stance)

  int num_actions() const { return static_cast<int>(driven_dofs.size()); }
};

// Reads robot.yaml and its URDF. Throws std::runtime_error naming the file and the element:
// a joint of the YAML missing from the URDF, a moving URDF joint neither driven nor locked, a
// peak torque above the URDF effort limit, a default stance outside the joint limits, ...
RobotAsset load_robot(const std::filesystem::path& robot_yaml);

// Options that build the robot in its default stance with the lowest collider on z = ground_z,
// armature from the asset, and the build-time part of `sample` (may be null).
BuildOptions standing_build_options(const RobotAsset& asset, double physics_dt,
                                    const RandomizationSample* sample = nullptr,
                                    double ground_z = 0.0);

// Computes the PD torques of the driven joints for targets q_target (na), and of the locked
// joints towards zero, and adds them to the robot for the next step; returns the driven ones
// (N m, action order).
Eigen::VectorXd apply_pd(const RobotAsset& asset, const ActuatorScales& scales,
                         const Eigen::VectorXd& q_target, SimRobot* robot);

}  // namespace unipoint
