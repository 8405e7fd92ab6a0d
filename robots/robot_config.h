#pragma once
// robot.yaml: everything robot-specific that a URDF does not say — which joints the policy drives
// (in action order) and which are locked, the default stance, PD gains, armature, torque–speed
// curves, illegal-contact links, feet, sensor frames, the torso box of the point pipeline and the
// domain-randomization ranges. Read with MapReader: unknown keys are errors.

#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "robots/actuator.h"
#include "robots/domain_randomization.h"

namespace unipoint {

class ConfigNode;

// One actuator type (shared by, e.g., both knees).
struct ActuatorType {
  double kp = 0;              // N m/rad
  double kd = 0;              // N m s/rad
  double armature = 0;        // kg m^2, reflected rotor inertia added about the joint axis
  TorqueSpeedCurve torque_speed;
};

struct JointEntry {
  std::string name;           // URDF joint
  std::string actuator;       // key of actuator_types
  double default_position = 0;  // rad, default stance (locked joints: 0)
};

struct RobotConfig {
  std::filesystem::path source;               // the YAML file
  std::filesystem::path urdf;                 // resolved against the YAML's directory
  std::vector<std::filesystem::path> package_path;  // mesh search path, resolved likewise
  double base_height = 0;                     // m, base-height target of the default stance
  double action_scale = 0.25;
  double physics_dt = 0.005;                  // s, the step the gains and armature were checked at
  bool self_collision = true;
  std::map<std::string, ActuatorType> actuator_types;
  std::vector<JointEntry> driven_joints;      // policy action order
  std::vector<JointEntry> locked_joints;      // held at zero
  std::vector<std::string> illegal_contact_links;
  std::vector<std::string> feet;              // foot links (soles: their lowest box collider)
  std::vector<std::string> sensor_frames;     // URDF links used as sensor mounts
  Eigen::Vector3d torso_box_min_B = Eigen::Vector3d::Zero();  // base frame, m
  Eigen::Vector3d torso_box_max_B = Eigen::Vector3d::Zero();
  RandomizationRanges randomization;

  const ActuatorType& actuator_of(const JointEntry& j) const { return actuator_types.at(j.actuator); }
};

// Reads and checks robot.yaml (not the URDF: see load_robot in robots/robot.h).
RobotConfig load_robot_config(const std::filesystem::path& path);
RobotConfig parse_robot_config(const ConfigNode& root, const std::filesystem::path& base_dir);

}  // namespace unipoint
