#pragma once
// The robot's left-right mirror: reflecting a state in the base's sagittal (x-z) plane maps each
// driven joint onto its partner (left_* <-> right_*, a centre joint onto itself) with a sign. A
// joint angle is a rotation about the joint's axis, a pseudovector, and a reflection y -> -y maps
// a pseudovector (ax, ay, az) to (-ax, ay, -az): so a pitch joint (axis along y) keeps its
// sign, a roll or yaw joint (axis along x or z) flips it. The map is derived from the model, not
// written per robot, and the model is checked to be mirror-symmetric where the map relies on it.
// Used by the trainer's symmetry loss (policies/, ppo.symmetry_loss_weight) and its tests.

#include <string>
#include <vector>

#include "robots/robot.h"

namespace unipoint {

struct JointMirror {
  std::vector<int> partner;   // action index of each driven joint's mirror image   (na)
  std::vector<float> sign;    // +1 or -1: mirrored angle = sign * partner's angle  (na)
  std::vector<std::string> names;  // driven joint names, action order, for messages

  // mirrored[i] = sign[i] * v[partner[i]] for a vector v in action order (angles, velocities,
  // actions, all relative to a mirror-symmetric default stance); engine/observation_mirror.h
  // applies it
  int size() const { return static_cast<int>(partner.size()); }
};

// The partner of a joint name: "left_" and "right_" swapped where the name starts with one or
// holds "_left_"/"_right_"; the name itself otherwise.
std::string mirror_joint_name(const std::string& name);

// Builds the map for the asset's driven joints. Throws std::runtime_error naming the URDF and
// the joint when the robot is not mirror-symmetric: a partner that is missing or not driven, a
// partner whose axis (in the base frame at q = 0) or origin is not the mirror image, or whose
// default angle, limits, gains or peak torque differ from the mirrored ones.
JointMirror sagittal_mirror(const RobotAsset& asset);

}  // namespace unipoint
