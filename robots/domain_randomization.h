#pragma once
// Physics domain randomization of the paper: PD gains x0.8-1.2, motor strength, link masses
// x0.9-1.1, a payload, a CoM offset and friction 0.3-1.1. One sample per episode, drawn from a
// kDomainRandomization stream (core/random_stream.h) in a fixed order, so the same seed gives the
// same robot. Gains and strength act in the actuators; masses, payload and CoM offset at build
// (BuildOptions), friction on the colliders.

#include <Eigen/Core>

#include <array>

#include "core/random_stream.h"

namespace unipoint {

struct Range {
  double lo = 0, hi = 0;
};

struct RandomizationRanges {
  bool enabled = true;
  Range kp_scale{0.8, 1.2};
  Range kd_scale{0.8, 1.2};
  Range motor_strength{0.9, 1.1};
  Range link_mass_scale{0.9, 1.1};
  Range payload_kg{-1.0, 3.0};                           // on the base body; negative removes mass
  Eigen::Vector3d com_offset_max_B{0.03, 0.03, 0.03};    // m, +- per axis, base body CoM
  Range friction{0.3, 1.1};
};

struct RandomizationSample {
  Eigen::VectorXd kp_scale;         // per driven joint
  Eigen::VectorXd kd_scale;         // per driven joint
  Eigen::VectorXd motor_strength;   // per driven joint
  Eigen::VectorXd body_mass_scale;  // per body (RobotModel::bodies())
  double payload_kg = 0;
  Eigen::Vector3d com_offset_B = Eigen::Vector3d::Zero();
  double friction = 1.0;
};

// All scales one, no payload or offset, friction `nominal_friction`.
RandomizationSample nominal_sample(int driven_joints, int bodies, double nominal_friction = 1.0);

// Draws kp (each joint), kd (each joint), strength (each joint), mass scale (each body),
// payload, CoM offset (x, y, z), friction — in that order. Disabled ranges give nominal_sample.
RandomizationSample draw_randomization(const RandomizationRanges& ranges, int driven_joints,
                                       int bodies, RandomEngine& rng);

}  // namespace unipoint
