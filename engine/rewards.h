#pragma once
// The reward terms of the paper's table (benchmarks/reference/paper_rewards.csv), each computed
// on its own from a RewardInputs snapshot so that every term can be logged and tested by hand.
// total = sum_i weight_i * term_i; the actuator-effort and joint-velocity rows carry their
// coefficient inside the term (weight 1), as in the paper.

#include <Eigen/Core>

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/config_yaml.h"

namespace unipoint {

enum class RewardTerm : int {
  kLinVelXY = 0,
  kLinVelZ,
  kYawRate,
  kFootSoleScan,
  kBaseOrientation,
  kBaseHeight,
  kActuatorEffort,
  kJointVelocity,
  kActionRate,
  kActionSmooth,
  kLimitViolations,
  kFootSlip,
  kFootImpact,
  kIllegalContact,
  // Not in the paper's table (weight 0 by default): a training aid, Isaac Lab's biped air-time
  // form. While exactly one foot is on the ground, min(the stance foot's contact time, the swing
  // foot's air time) capped at feet_air_time_cap_s, under a command of more than 0.1 m/s. It
  // pays for lifting a foot and keeping it up, which a standing policy's small action noise
  // rarely tries (policies/configs/blind_walk_stage.yaml).
  kFeetAirTime,
  // Not in the paper's table either (weight 0 by default): the contact schedule of a gait clock,
  // as legged humanoid work with a clock input does (e.g. Unitree's rl_gym "contact" term). The
  // fraction of the two feet whose contact matches the schedule at the gait phase: foot 0 is
  // meant to be down while phase < gait_stance_fraction, foot 1 half a period later; under a
  // command of at most gait_min_command_mps both are meant to be down. Trains with the clock
  // input (network.gait_clock, policies/configs/blind_gait_clock.yaml).
  kGaitContact,
  // Not in the paper's table (weight 0 by default): the leg joints against a swing reference of
  // the same clock, Humanoid-Gym's (Gu et al., 2024) form exp(-2 |q - q_ref|) over the hip
  // pitch, knee and ankle pitch of both legs (q relative to the default stance). In a leg's swing
  // (the part of the period gait_contact wants its foot up) the reference bends the knee by
  // gait_knee_amplitude_rad x sin(pi x swing progress), and the hip and ankle pitch by minus half
  // that, which keeps the sole level; otherwise, and under a standing command, it is the
  // default stance. Unlike gait_contact it pays for the first degree of knee bend, before a foot
  // is off the ground.
  kGaitJointReference,
  // Not in the paper's table (weight 0 by default; a penalty, so a negative weight): the sum of
  // |q - q_default| (rad) over the driven joints that joint_deviation_joints names, Isaac Lab's
  // joint_deviation_l1 as its humanoid configs put on the waist, arms and hip yaw/roll. Why: no
  // other term asks the upper body to hold its stance, and the session-9 blind_gait policy opened
  // every episode by swinging the waist to a 1.3 rad yaw target in 0.2 s, whose reaction turned
  // the pelvis -0.67 rad.
  kJointDeviation,
  // Not in the paper's table (weight 0 by default; a penalty): legged_gym's feet_stumble. 1 when
  // a foot's contact force is more horizontal than stumble_force_ratio x its vertical part (a
  // toe against a riser or a box's side), else 0. Why: both blind low-start runs of session 20
  // fall at the paper's 10 cm steps the same way: both toes against the first riser, the soles
  // pinned at one x while the base goes on over them; no other term says a foot is blocked.
  kFeetStumble,
  // Not in the paper's table (weight 0 by default; a penalty): the foot-sole scan with a tight
  // band. Summed over the feet in stance, the fraction of a sole's rays whose terrain lies more
  // than sole_flush_tolerance_m above or below the sole plane (a missed ray counts). A sole lying
  // flat on a tread, on level ground or along a slope scores 0 whatever the surface's tilt; one
  // that bridges a tread's front edge toe-up, or overhangs it, does not. Why: on the 3 cm stairs
  // the height low start lands its soles 0.17-0.23 rad toe-up across the tread's edge, where the
  // corner pushes them back down the flight (session 23), and the paper's band (-0.11, +0.02 m)
  // lets that pass: in the worked example of rewards_test the terrain lies 0.2-3.4 cm below the
  // sole plane, well inside the band's 11 cm.
  kSoleFlush,
};
inline constexpr int kNumRewardTerms = 20;
// The paper's names ("lin_vel_xy", ..., "illegal_contact"), then "feet_air_time",
// "gait_contact", "gait_joint_reference", "joint_deviation", "feet_stumble" and "sole_flush":
// the CSV column names of every log.
std::string_view reward_term_name(RewardTerm term);

// Every default is the paper's value.
struct RewardParams {
  std::array<double, kNumRewardTerms> weight = {0.6, 0.3, 0.5, 0.5, -1.0, -1.0, 1.0, 1.0,
                                                -0.04, -0.02, -0.2, -0.2, -0.05, -0.5, 0.0, 0.0, 0.0, 0.0,
                                                0.0, 0.0};
  double sigma_v_mps = 0.63;
  double sigma_w_radps = 0.63;
  // The yaw-rate term compares the command with the base's yaw rate averaged over this window
  // (the control steps of the last window_s, fewer at an episode's start); 0, the paper's form,
  // takes each step's own rate. Why a window: a stepping humanoid's yaw rate swings with every
  // step (the blind_gait policy of session 7: +-1.2 rad/s rms around a 0.9 rad/s mean), and under
  // that swing the instantaneous Gaussian pays nearly the same for walking in circles (0.39 at a
  // zero command) as for walking straight, while averaged over one gait period it pays 0.12 for
  // the circles. Training's gait configs set the gait period, 0.8 s.
  double yaw_rate_window_s = 0.0;
  double sigma_g = 1.0;
  double sigma_h_m = 0.45;
  double base_height_target_m = 0.885;
  double effort_coef = 0.055;          // on torque / torque limit, squared
  double joint_velocity_coef = 0.1;    // on velocity / velocity limit, squared
  double sole_band_low_m = -0.11;      // sole-scan deviation below this overhangs
  double sole_band_high_m = 0.02;      // above this penetrates a protrusion
  double sole_doubling = 2.0;          // factor on gaps and stepping stones
  double impact_threshold_mps2 = 60.0;
  double feet_air_time_cap_s = 0.4;    // the air-time aid's cap (Isaac Lab's biped threshold)
  double feet_air_time_min_command_mps = 0.1;
  double gait_stance_fraction = 0.6;   // of the period each foot is meant to be down (0.5, 1)
  double gait_min_command_mps = 0.1;   // at or below: both feet down (standing)
  double gait_knee_amplitude_rad = 0.5;  // the swing reference's knee bend at mid-swing
  // feet_stumble: a foot stumbles when |F_xy| > ratio x |F_z| of its contact normal force. 2 is
  // a face steeper than 63 degrees, which no walkable surface of the paper's levels is (the
  // steepest slope, rise/run 0.60 at level 9, is 31 degrees). legged_gym takes 5 on the whole
  // contact force, whose horizontal part also holds friction of up to mu |F_z|; ours has none.
  double stumble_force_ratio = 2.0;
  // sole_flush: a ray's terrain within this of the sole plane, above or below, is flush (m). 1.5
  // cm holds a sole pressed into level ground (contact penetration is under 1 cm) and is half
  // the 3 cm riser of the training grid's level 0; it must be under the scan's 0.10 m start.
  double sole_flush_tolerance_m = 0.015;
  // gait_contact and gait_joint_reference are scaled by min(1, episode time / gait_ramp_s), so the
  // schedule asks for its first swing gradually (0: in full from the first step). Why: the clock
  // starts every episode at phase 0, where the right foot's swing begins 0.08 s later (a 0.8 s
  // period, 60 % stance); the session-8 policy met it with a kick that twists the standing robot
  // ~1 rad to the right in 0.4 s (yaw rate down to -6 rad/s), at every start.
  double gait_ramp_s = 0.0;
  // The driven joints of joint_deviation: ECMAScript regular expressions, each matched against
  // the whole joint name (e.g. "waist_.*_joint"); every pattern must match at least one driven
  // joint of the robot (the env checks), and the list may not be empty under a nonzero weight.
  // In YAML a list of patterns (scale 1 each) or a map from pattern to a scale >= 0 that
  // multiplies its joints' deviation ({"waist_yaw_joint": 3, "waist_(roll|pitch)_joint": 1}),
  // so that one term can weigh joint groups differently, as Isaac Lab's several
  // joint_deviation terms do. A joint that two patterns match takes the first one's scale.
  std::vector<std::string> joint_deviation_joints;
  std::vector<double> joint_deviation_scales;  // one per pattern; empty: 1 each
  bool slope_aligned_velocity = true;  // off: the ablation tracks the world-horizontal command
  bool foot_sole_scan = true;          // off: the ablation without the sole term
  // Clip each step's total at zero, as legged_gym's only_positive_rewards. Off by default (the
  // paper's table is a plain sum). Training turns it on: with the plain sum, a flailing robot
  // collects about -23 per step (mostly foot impact) against under +1 of tracking, so the first
  // PPO run learned that falling sooner pays (policies/checkpoints/README.md).
  bool only_positive_total = false;
  // The total is multiplied by this (after the clip); the weighted terms are not. legged_gym,
  // whose weights the paper's table follows, multiplies every weight by the policy step (0.02 s),
  // so its returns are O(1) and PPO's value clip (0.2 per update) can follow them. Training sets
  // 0.02 (policies/configs/unified.yaml); at 1 the returns of a standing robot were ~30 and the
  // clipped critic trailed them by ~150 updates.
  double total_scale = 1.0;
};

// Reads {weights: {lin_vel_xy: ..}, sigma_v_mps, ..., slope_aligned_velocity, foot_sole_scan}.
RewardParams read_reward_params(const ConfigNode& node);

struct FootRewardInputs {
  bool stance = false;               // in contact with the terrain this step
  Eigen::Vector3d velocity_W = Eigen::Vector3d::Zero();  // m/s
  double acceleration_mps2 = 0.0;    // |a| of the foot
  double contact_time_s = 0.0;       // since this stance began (0 in the air)
  double air_time_s = 0.0;           // since this swing began (0 in stance)
  Eigen::Vector3d contact_force_W = Eigen::Vector3d::Zero();  // N, normal forces on the foot
  std::vector<double> sole_deviation_m;  // per sole ray: terrain minus sole plane; NaN = no hit
};

struct RewardInputs {
  Eigen::Vector3d base_velocity_W = Eigen::Vector3d::Zero();
  double base_yaw_rate_radps = 0.0;  // world z angular velocity (averaged: yaw_rate_window_s)
  Eigen::Vector3d command_velocity_W = Eigen::Vector3d::Zero();  // v* (slope-aligned or not)
  double command_speed_mps = 0.0;    // |(v_x, v_y) command|, for v_co
  double command_yaw_rate_radps = 0.0;
  Eigen::Vector3d gravity_B = Eigen::Vector3d(0, 0, -1);  // projected gravity (unit)
  double base_height_m = 0.885;      // above the terrain plane under the base
  Eigen::VectorXd torque_normalized;     // tau / tau_limit         (driven joints)
  Eigen::VectorXd velocity_normalized;   // qd / qd_limit
  Eigen::VectorXd action, prev_action, prev_prev_action;
  int limit_violations = 0;          // joints beyond a position, velocity or torque limit
  std::vector<FootRewardInputs> feet;
  int illegal_contact_bodies = 0;    // bodies of the illegal set touching anything
  bool sole_doubled = false;         // on gaps and stepping stones
  double gait_phase = 0.0;           // gait_phase(episode time), [0, 1) (engine/observation.h)
  double episode_time_s = 0.0;       // time since the episode's start (the gait ramp reads it)
  // hip pitch, knee, ankle pitch of the left then the right leg, minus the default stance (rad);
  // empty when the robot has no joints of those names (the reference term is then 0)
  Eigen::VectorXd leg_pitch_q_rel;
  // the joints of joint_deviation_joints minus their default stance (rad), each times its
  // pattern's scale; empty: the term is 0
  Eigen::VectorXd deviation_q_rel;
};

// The swing reference of gait_joint_reference: (hip pitch, knee, ankle pitch) offsets from the
// default stance for leg `leg` (0 left, 1 right) at `phase`.
Eigen::Vector3d gait_swing_reference(const RewardParams& params, int leg, double phase, double command_speed_mps);

// Whether foot `foot` (0 or 1) is meant to be down at `phase` under the schedule of `params`;
// every foot is, under a command of at most gait_min_command_mps.
bool gait_stance_scheduled(const RewardParams& params, int foot, double phase, double command_speed_mps);

struct RewardBreakdown {
  std::array<double, kNumRewardTerms> term{};      // unweighted values
  std::array<double, kNumRewardTerms> weighted{};  // weight * term
  double total = 0.0;
};

RewardBreakdown compute_rewards(const RewardParams& params, const RewardInputs& in);

// Whether compute_rewards reads FootRewardInputs::sole_deviation_m under `params`: the paper's
// sole term (unless ablated) or a nonzero sole_flush weight. The env casts the scan only then.
bool reads_sole_scan(const RewardParams& params);

// The fraction of a sole's rays outside [low, high] (a missed ray counts as a violation).
double sole_violation_fraction(const std::vector<double>& deviation_m, double low_m, double high_m);

}  // namespace unipoint
