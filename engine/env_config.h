#pragma once
// Configuration of one locomotion environment. Every default is the paper's value (or, where the
// paper is silent, the choice documented beside it); read_env_config() rejects unknown keys.

#include <filesystem>

#include "core/config_yaml.h"
#include "engine/rewards.h"
#include "engine/sensor_rig.h"
#include "engine/termination.h"
#include "robots/domain_randomization.h"

namespace unipoint {

struct CommandRanges {
  Range vx_mps{-1.0, 1.2};
  Range vy_mps{-0.55, 0.55};
  Range yaw_rate_radps{-1.2, 1.2};
  double resample_interval_s = 0.0;  // 0: one command per episode
  // Heading hold: the yaw-rate command becomes gain * (track heading - base yaw), wrapped to
  // (-pi, pi] and clipped to yaw_rate_radps, recomputed every control step, as legged_gym's and
  // Isaac Lab's heading commands do. The track heading is yaw 0, the +x axis along which the
  // track is laid and progress is measured, whatever the start pose's yaw. Why: a velocity
  // command is in the heading frame, so with a fixed zero yaw rate every heading drift turns the
  // walk off the track and the benchmark's distance measures the drift, not the walking.
  double heading_gain_per_s = 0.5;     // legged_gym's and Isaac Lab's stiffness
  bool heading_hold_in_evaluation = true;  // fixed (evaluation) commands hold the track heading
  // share of drawn (training) commands that hold the track heading instead of a drawn yaw rate;
  // 0 is the paper's recipe (every yaw rate drawn), and then no extra number is drawn
  double heading_hold_fraction = 0.0;
};

struct ObservationNoise {
  bool enabled = true;
  // uniform noise half-widths, observation units (paper)
  double ang_vel_radps = 0.07;
  double gravity = 0.035;
  double joint_pos_rad = 0.01;
  double joint_vel_radps = 0.1;
  int max_delay_substeps = 1;  // proprioception is 0 or 1 physics substep old (per episode)
  double height_map_sigma_m = 0.02;  // the height-sampling baseline's matched noise
};

struct EnvConfig {
  std::filesystem::path robot_yaml;  // default: robots/dr02/robot.yaml of the source tree
  double physics_dt_s = 0.005;       // Bullet step; 4 substeps per 50 Hz control step
  int substeps = 4;
  int solver_iterations = 10;
  // Bullet's internal-edge correction on the terrain (engine/internal_edge_contacts.h): a foot on
  // the edge two coplanar triangles share gets the face's normal, not the edge's. Off by default
  // since it changes every trajectory, and with them every committed result (session 22).
  bool smooth_internal_edges = false;
  // legged_gym's clip; the joint limits bound the targets long before it matters
  double action_clip = 100.0;
  double max_action_delay_s = 0.040;  // drawn per episode in whole substeps 0..8
  bool domain_randomization = true;
  RandomizationRanges randomization;
  ObservationNoise obs_noise;
  CommandRanges commands;
  RewardParams rewards;
  TerminationParams termination;
  bool end_at_goal = false;  // evaluation ends an episode at the goal line
  // the LiDAR, cameras and point pipeline cost more than the physics: run them only for
  // policies that read tokens or depth images
  bool simulate_sensors = false;
  SensorRigConfig sensors;

  double control_dt_s() const { return physics_dt_s * substeps; }
};

// The project's robot description (robots/dr02/robot.yaml in the source tree).
std::filesystem::path default_robot_yaml();

// Reads {robot_yaml, physics_dt_s, substeps, solver_iterations, smooth_internal_edges,
// action_clip, max_action_delay_s,
// domain_randomization, observation_noise: {...}, commands: {...}, rewards: {...},
// termination: {...}, end_at_goal}.
EnvConfig read_env_config(const ConfigNode& node);

}  // namespace unipoint
