#include "engine/rewards.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

namespace unipoint {
namespace {

double term(const RewardBreakdown& b, RewardTerm t) { return b.term[static_cast<int>(t)]; }

// Every YAML text of `bad` must be refused with an error that names `key` and the file.
void expect_refused_naming(std::initializer_list<const char*> bad, const std::string& key) {
  for (const char* text : bad) {
    try {
      read_reward_params(ConfigNode::parse(text, "r.yaml"));
      ADD_FAILURE() << "expected an error for " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("r.yaml"), std::string::npos) << e.what();
    }
  }
}

RewardInputs standing() {
  RewardInputs in;
  in.torque_normalized = Eigen::VectorXd::Zero(23);
  in.velocity_normalized = Eigen::VectorXd::Zero(23);
  in.action = in.prev_action = in.prev_prev_action = Eigen::VectorXd::Zero(23);
  return in;
}

TEST(Rewards, PerfectTrackingAtRest) {
  const RewardParams p;
  const auto b = compute_rewards(p, standing());
  EXPECT_DOUBLE_EQ(term(b, RewardTerm::kLinVelXY), 1.0);
  EXPECT_DOUBLE_EQ(term(b, RewardTerm::kLinVelZ), 1.0);
  EXPECT_DOUBLE_EQ(term(b, RewardTerm::kYawRate), 1.0);
  EXPECT_DOUBLE_EQ(term(b, RewardTerm::kBaseOrientation), 0.0);
  EXPECT_DOUBLE_EQ(term(b, RewardTerm::kBaseHeight), 0.0);
  EXPECT_DOUBLE_EQ(b.total, 0.6 + 0.3 + 0.5);
}

TEST(Rewards, OnlyPositiveTotalClipsTheSumNotTheTerms) {
  RewardInputs in = standing();
  // a jump from rest at full torque and speed: action-rate, effort and velocity penalties
  in.action = Eigen::VectorXd::Constant(23, 3.0);
  in.torque_normalized = Eigen::VectorXd::Constant(23, 1.0);
  in.velocity_normalized = Eigen::VectorXd::Constant(23, 1.0);
  RewardParams p;
  const auto plain = compute_rewards(p, in);
  ASSERT_LT(plain.total, 0.0);
  p.only_positive_total = true;
  const auto clipped = compute_rewards(p, in);
  EXPECT_EQ(clipped.total, 0.0);
  for (int k = 0; k < kNumRewardTerms; ++k) EXPECT_EQ(clipped.weighted[k], plain.weighted[k]);
  // a positive total passes unchanged
  EXPECT_EQ(compute_rewards(p, standing()).total, compute_rewards(RewardParams{}, standing()).total);
}

TEST(Rewards, TotalScaleMultipliesTheTotalNotTheTerms) {
  RewardParams p;
  const auto plain = compute_rewards(p, standing());
  ASSERT_GT(plain.total, 0.5);
  p.total_scale = 0.02;
  const auto scaled = compute_rewards(p, standing());
  EXPECT_NEAR(scaled.total, 0.02 * plain.total, 1e-12);
  for (int k = 0; k < kNumRewardTerms; ++k) EXPECT_EQ(scaled.weighted[k], plain.weighted[k]);
  EXPECT_THROW(read_reward_params(ConfigNode::parse("total_scale: 0\n", "r.yaml")), ConfigError);
}

TEST(Rewards, TrackingKernelsByHand) {
  RewardInputs in = standing();
  in.command_velocity_W = Eigen::Vector3d(1.0, 0.0, 0.0);
  in.base_velocity_W = Eigen::Vector3d(0.5, 0.2, 0.1);
  in.base_yaw_rate_radps = 0.3;
  const auto b = compute_rewards(RewardParams{}, in);
  const double s2 = 0.63 * 0.63;
  EXPECT_NEAR(term(b, RewardTerm::kLinVelXY), std::exp(-(0.25 + 0.04) / s2), 1e-12);
  EXPECT_NEAR(term(b, RewardTerm::kLinVelZ), std::exp(-0.01 / s2), 1e-12);
  EXPECT_NEAR(term(b, RewardTerm::kYawRate), std::exp(-0.09 / s2), 1e-12);
  EXPECT_NEAR(b.weighted[0], 0.6 * std::exp(-(0.25 + 0.04) / s2), 1e-12);
}

TEST(Rewards, PostureHeightAndActuatorTermsByHand) {
  RewardInputs in = standing();
  in.gravity_B = Eigen::Vector3d(std::sin(0.3), 0.0, -std::cos(0.3));  // tilted 0.3 rad
  in.base_height_m = 0.585;                                          // 0.3 m below target
  in.torque_normalized = Eigen::VectorXd::Constant(23, 0.5);
  in.velocity_normalized = Eigen::VectorXd::Constant(23, 0.2);
  in.action(0) = 1.0;
  in.prev_action(0) = 0.5;
  in.prev_prev_action(0) = 0.5;
  in.limit_violations = 2;
  const auto b = compute_rewards(RewardParams{}, in);
  const double g2 = std::pow(std::sin(0.3), 2) + std::pow(1.0 - std::cos(0.3), 2);
  EXPECT_NEAR(term(b, RewardTerm::kBaseOrientation), 1.0 - std::exp(-g2), 1e-12);
  EXPECT_NEAR(term(b, RewardTerm::kBaseHeight), 1.0 - std::exp(-0.09 / (0.45 * 0.45)), 1e-12);
  EXPECT_NEAR(term(b, RewardTerm::kActuatorEffort), -0.055 * 23 * 0.25, 1e-12);
  EXPECT_NEAR(term(b, RewardTerm::kJointVelocity), -0.1 * 23 * 0.04, 1e-12);
  EXPECT_NEAR(term(b, RewardTerm::kActionRate), 0.25, 1e-12);
  EXPECT_NEAR(term(b, RewardTerm::kActionSmooth), 0.25, 1e-12);  // 1 - 2*0.5 + 0.5
  EXPECT_NEAR(b.weighted[static_cast<int>(RewardTerm::kLimitViolations)], -0.4, 1e-12);
  // above the target height costs nothing
  in.base_height_m = 1.0;
  EXPECT_EQ(term(compute_rewards(RewardParams{}, in), RewardTerm::kBaseHeight), 0.0);
}

TEST(Rewards, FootTermsOnlyOnStanceFeet) {
  RewardInputs in = standing();
  FootRewardInputs stance, swing;
  stance.stance = true;
  stance.velocity_W = Eigen::Vector3d(0.3, 0.4, 0.0);  // |v|^2 = 0.25
  stance.acceleration_mps2 = 80.0;
  swing.velocity_W = Eigen::Vector3d(3, 0, 0);
  swing.acceleration_mps2 = 500.0;
  in.feet = {stance, swing};
  in.command_speed_mps = 0.5;  // v_co = max(0.5, 1) = 1
  auto b = compute_rewards(RewardParams{}, in);
  EXPECT_NEAR(term(b, RewardTerm::kFootSlip), 0.25, 1e-12);
  EXPECT_NEAR(term(b, RewardTerm::kFootImpact), 20.0, 1e-12);
  in.command_speed_mps = 2.0;  // v_co = 2
  b = compute_rewards(RewardParams{}, in);
  EXPECT_NEAR(term(b, RewardTerm::kFootSlip), 0.25 / 4.0, 1e-12);
}

TEST(Rewards, FootSoleScanHalfOverAGapEdge) {
  // 7 x 3 sole rays; the front 3 rows (9 rays) are over a gap (terrain 1 m below the sole),
  // the other 12 on flat ground
  std::vector<double> d(21, 0.0);
  for (int i = 0; i < 9; ++i) d[i] = -1.0;
  EXPECT_NEAR(sole_violation_fraction(d, -0.11, 0.02), 9.0 / 21.0, 1e-12);
  d[20] = std::nan("");  // a missed ray is unsupported
  d[19] = 0.05;          // a protrusion
  EXPECT_NEAR(sole_violation_fraction(d, -0.11, 0.02), 11.0 / 21.0, 1e-12);

  RewardInputs in = standing();
  FootRewardInputs f;
  f.stance = true;
  f.sole_deviation_m = d;
  FootRewardInputs lifted = f;
  lifted.stance = false;  // stance-gated
  in.feet = {f, lifted};
  auto b = compute_rewards(RewardParams{}, in);
  EXPECT_NEAR(b.weighted[static_cast<int>(RewardTerm::kFootSoleScan)], -0.5 * 11.0 / 21.0, 1e-12);
  in.sole_doubled = true;  // gaps and stepping stones
  b = compute_rewards(RewardParams{}, in);
  EXPECT_NEAR(b.weighted[static_cast<int>(RewardTerm::kFootSoleScan)], -1.0 * 11.0 / 21.0, 1e-12);
  RewardParams ablated;
  ablated.foot_sole_scan = false;
  EXPECT_EQ(compute_rewards(ablated, in).term[static_cast<int>(RewardTerm::kFootSoleScan)], 0.0);
}

// The training aid outside the paper's table: single stance held, the shorter time in mode.
TEST(Rewards, FeetAirTimePaysSingleStanceUnderAMovingCommandOnly) {
  RewardInputs in = standing();
  in.command_speed_mps = 0.5;
  FootRewardInputs left, right;
  left.stance = true;
  left.contact_time_s = 0.30;
  right.air_time_s = 0.12;
  in.feet = {left, right};
  RewardParams p;
  const auto b = compute_rewards(p, in);
  EXPECT_DOUBLE_EQ(term(b, RewardTerm::kFeetAirTime), 0.12);  // the swing is the shorter
  EXPECT_EQ(b.weighted[static_cast<int>(RewardTerm::kFeetAirTime)], 0.0);  // the paper's weight
  in.feet[1].air_time_s = 0.9;
  EXPECT_DOUBLE_EQ(term(compute_rewards(p, in), RewardTerm::kFeetAirTime), 0.30);  // the stance
  in.feet[0].contact_time_s = 2.0;
  EXPECT_DOUBLE_EQ(term(compute_rewards(p, in), RewardTerm::kFeetAirTime), 0.4);   // the cap
  // double stance, double flight, and a standing command pay nothing
  RewardInputs both = in;
  both.feet[1].stance = true;
  both.feet[1].contact_time_s = 1.0;
  EXPECT_EQ(term(compute_rewards(p, both), RewardTerm::kFeetAirTime), 0.0);
  RewardInputs flight = in;
  flight.feet[0].stance = false;
  flight.feet[0].air_time_s = 0.1;
  EXPECT_EQ(term(compute_rewards(p, flight), RewardTerm::kFeetAirTime), 0.0);
  RewardInputs still = in;
  still.command_speed_mps = 0.05;
  EXPECT_EQ(term(compute_rewards(p, still), RewardTerm::kFeetAirTime), 0.0);
  // a weight from the config enters the total
  p = read_reward_params(ConfigNode::parse("weights: {feet_air_time: 0.25}\nfeet_air_time_cap_s: 0.35\n", "r.yaml"));
  const auto w = compute_rewards(p, in);
  EXPECT_NEAR(w.weighted[static_cast<int>(RewardTerm::kFeetAirTime)], 0.25 * 0.35, 1e-12);
  EXPECT_NEAR(w.total - compute_rewards(RewardParams{}, in).total, 0.25 * 0.35, 1e-12);
  EXPECT_THROW(read_reward_params(ConfigNode::parse("feet_air_time_cap_s: 0\n", "r.yaml")), std::exception);
}

TEST(Rewards, TheYawRateWindowIsReadAndANegativeOneIsRefusedByName) {
  EXPECT_EQ(RewardParams{}.yaw_rate_window_s, 0.0) << "the paper's instantaneous form by default";
  EXPECT_EQ(read_reward_params(ConfigNode::parse("yaw_rate_window_s: 0.8\n", "r.yaml")).yaw_rate_window_s, 0.8);
  try {
    read_reward_params(ConfigNode::parse("yaw_rate_window_s: -0.1\n", "r.yaml"));
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("yaw_rate_window_s"), std::string::npos) << e.what();
  }
}

TEST(Rewards, GaitContactCountsFeetMatchingTheClocksSchedule) {
  RewardParams p;  // stance fraction 0.6: foot 0 down for phase < 0.6, foot 1 for phase in [0.5, 1.1)
  EXPECT_TRUE(gait_stance_scheduled(p, 0, 0.1, 0.5));
  EXPECT_FALSE(gait_stance_scheduled(p, 1, 0.1, 0.5));   // 0.1 + 0.5 = 0.6: not below 0.6
  EXPECT_TRUE(gait_stance_scheduled(p, 1, 0.05, 0.5));   // 0.55
  EXPECT_FALSE(gait_stance_scheduled(p, 0, 0.7, 0.5));
  EXPECT_TRUE(gait_stance_scheduled(p, 1, 0.7, 0.5));    // 1.2 -> 0.2
  EXPECT_TRUE(gait_stance_scheduled(p, 0, 0.7, 0.1));    // standing command: both down
  EXPECT_TRUE(gait_stance_scheduled(p, 1, 0.1, 0.0));

  RewardInputs in = standing();
  in.command_speed_mps = 0.5;
  in.gait_phase = 0.25;  // foot 0 stance, foot 1 swing (0.75)
  FootRewardInputs down, up;
  down.stance = true;
  in.feet = {down, up};
  EXPECT_EQ(term(compute_rewards(p, in), RewardTerm::kGaitContact), 1.0);
  in.feet = {down, down};  // double stance: foot 1 should be up
  EXPECT_EQ(term(compute_rewards(p, in), RewardTerm::kGaitContact), 0.5);
  in.feet = {up, down};    // the wrong foot up
  EXPECT_EQ(term(compute_rewards(p, in), RewardTerm::kGaitContact), 0.0);
  in.command_speed_mps = 0.0;  // standing: both meant to be down
  in.feet = {down, down};
  EXPECT_EQ(term(compute_rewards(p, in), RewardTerm::kGaitContact), 1.0);
  EXPECT_EQ(compute_rewards(p, in).weighted[static_cast<int>(RewardTerm::kGaitContact)], 0.0);  // default weight
  // weight and stance fraction from a config; a fraction outside [0.5, 1) is refused
  p = read_reward_params(ConfigNode::parse("weights: {gait_contact: 0.3}\ngait_stance_fraction: 0.7\n", "r.yaml"));
  EXPECT_TRUE(gait_stance_scheduled(p, 0, 0.65, 0.5));
  in.command_speed_mps = 0.5;
  in.gait_phase = 0.65;    // foot 0 (0.65 < 0.7) and foot 1 (0.15) both down
  EXPECT_NEAR(compute_rewards(p, in).weighted[static_cast<int>(RewardTerm::kGaitContact)], 0.3, 1e-12);
  EXPECT_EQ(reward_term_name(RewardTerm::kGaitContact), "gait_contact");
  EXPECT_THROW(read_reward_params(ConfigNode::parse("gait_stance_fraction: 0.4\n", "r.yaml")), std::exception);
}

TEST(Rewards, GaitJointReferenceBendsTheSwingLegsKneeAndLevelsItsSole) {
  RewardParams p;  // stance 0.6, knee amplitude 0.5 rad
  // left leg (0) swings for phase in [0.6, 1): mid-swing at 0.8
  const Eigen::Vector3d mid = gait_swing_reference(p, 0, 0.8, 0.5);
  EXPECT_NEAR(mid.y(), 0.5, 1e-12);   // knee
  EXPECT_NEAR(mid.x(), -0.25, 1e-12);  // hip pitch: thigh forward (robot.yaml's stance: hip -0.254)
  EXPECT_NEAR(mid.z(), -0.25, 1e-12);  // ankle pitch
  EXPECT_NEAR(gait_swing_reference(p, 0, 0.7, 0.5).y(), 0.5 * std::sin(M_PI * 0.25), 1e-12);
  EXPECT_EQ(gait_swing_reference(p, 0, 0.3, 0.5), Eigen::Vector3d::Zero());  // stance
  EXPECT_NEAR(gait_swing_reference(p, 1, 0.3, 0.5).y(), 0.5, 1e-12);        // right: 0.8
  EXPECT_EQ(gait_swing_reference(p, 1, 0.3, 0.05), Eigen::Vector3d::Zero()); // standing command

  RewardInputs in = standing();
  in.command_speed_mps = 0.5;
  in.gait_phase = 0.8;  // left mid-swing, right in stance
  in.leg_pitch_q_rel = Eigen::VectorXd::Zero(6);
  // at the default stance the error is the reference itself: 0.5 x sqrt(0.25 + 1 + 0.25)
  EXPECT_NEAR(term(compute_rewards(p, in), RewardTerm::kGaitJointReference), std::exp(-2.0 * 0.5 * std::sqrt(1.5)), 1e-12);
  in.leg_pitch_q_rel << -0.25, 0.5, -0.25, 0, 0, 0;  // on the reference
  EXPECT_NEAR(term(compute_rewards(p, in), RewardTerm::kGaitJointReference), 1.0, 1e-12);
  in.leg_pitch_q_rel << -0.25, 0.5, -0.25, 0, 0.1, 0;  // the stance knee 0.1 rad off
  EXPECT_NEAR(term(compute_rewards(p, in), RewardTerm::kGaitJointReference), std::exp(-0.2), 1e-12);
  in.leg_pitch_q_rel << 0, 0, 0, -0.25, 0.5, -0.25;  // the wrong leg bent
  EXPECT_NEAR(term(compute_rewards(p, in), RewardTerm::kGaitJointReference), std::exp(-2.0 * std::sqrt(2 * 0.375)), 1e-12);
  EXPECT_EQ(compute_rewards(p, in).weighted[static_cast<int>(RewardTerm::kGaitJointReference)], 0.0);  // default weight
  in.leg_pitch_q_rel.resize(0);  // a robot without those joints: no term
  EXPECT_EQ(term(compute_rewards(p, in), RewardTerm::kGaitJointReference), 0.0);
  p = read_reward_params(ConfigNode::parse("weights: {gait_joint_reference: 0.6}\ngait_knee_amplitude_rad: 0.3\n", "r.yaml"));
  EXPECT_NEAR(gait_swing_reference(p, 0, 0.8, 0.5).y(), 0.3, 1e-12);
  EXPECT_EQ(reward_term_name(RewardTerm::kGaitJointReference), "gait_joint_reference");
}

TEST(Rewards, TheGaitRampScalesTheGaitTermsOverTheEpisodesFirstSeconds) {
  RewardParams p = read_reward_params(ConfigNode::parse(
      "weights: {gait_contact: 0.8, gait_joint_reference: 0.6, lin_vel_xy: 1.0}\ngait_ramp_s: 0.8\n", "r.yaml"));
  EXPECT_EQ(p.gait_ramp_s, 0.8);
  EXPECT_EQ(RewardParams{}.gait_ramp_s, 0.0) << "in full from the first step by default";
  RewardInputs in = standing();
  in.command_speed_mps = 0.5;
  in.gait_phase = 0.25;  // foot 0 stance, foot 1 swing
  FootRewardInputs down, up;
  down.stance = true;
  in.feet = {down, up};  // on the schedule: both gait terms pay in full without a ramp
  in.leg_pitch_q_rel = Eigen::VectorXd::Zero(6);
  in.leg_pitch_q_rel.tail<3>() = gait_swing_reference(p, 1, 0.25, 0.5);
  RewardParams full = p;
  full.gait_ramp_s = 0.0;
  const RewardBreakdown unramped = compute_rewards(full, in);
  ASSERT_EQ(term(unramped, RewardTerm::kGaitContact), 1.0);
  ASSERT_NEAR(term(unramped, RewardTerm::kGaitJointReference), 1.0, 1e-12);
  for (const double t : {0.0, 0.2, 0.6, 0.8, 3.0}) {
    in.episode_time_s = t;
    const RewardBreakdown r = compute_rewards(p, in);
    const double ramp = std::min(1.0, t / 0.8);
    EXPECT_NEAR(term(r, RewardTerm::kGaitContact), ramp, 1e-12) << t;
    EXPECT_NEAR(term(r, RewardTerm::kGaitJointReference), ramp, 1e-12) << t;
    EXPECT_NEAR(r.weighted[static_cast<int>(RewardTerm::kGaitContact)], 0.8 * ramp, 1e-12) << t;
    // the other terms do not ramp
    EXPECT_EQ(term(r, RewardTerm::kLinVelXY), term(unramped, RewardTerm::kLinVelXY)) << t;
  }
  try {
    read_reward_params(ConfigNode::parse("gait_ramp_s: -1\n", "r.yaml"));
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("gait_ramp_s"), std::string::npos) << e.what();
  }
}

TEST(Rewards, IllegalContactAndNamesAndConfig) {
  RewardInputs in = standing();
  in.illegal_contact_bodies = 3;
  EXPECT_NEAR(compute_rewards(RewardParams{}, in).weighted[13], -1.5, 1e-12);
  EXPECT_EQ(reward_term_name(RewardTerm::kLinVelXY), "lin_vel_xy");
  EXPECT_EQ(reward_term_name(RewardTerm::kIllegalContact), "illegal_contact");
  const auto p = read_reward_params(
      ConfigNode::parse("weights: {action_rate: -0.1}\nslope_aligned_velocity: false\n", "r.yaml"));
  EXPECT_EQ(p.weight[static_cast<int>(RewardTerm::kActionRate)], -0.1);
  EXPECT_FALSE(p.slope_aligned_velocity);
  EXPECT_THROW(read_reward_params(ConfigNode::parse("weights: {lin_vel: 1}\n", "r.yaml")),
               ConfigError);
}

// A stance sole's rays in the scan's 7 x 3 grid (4 cm apart, x toe-ward), each column at the
// deviation `column_m[i]` (terrain minus sole plane, m).
std::vector<double> sole_columns(const std::array<double, 7>& column_m) {
  std::vector<double> d;
  for (double c : column_m)
    for (int j = 0; j < 3; ++j) d.push_back(c);
  return d;
}

// sole_flush counts a stance sole's rays farther than the tolerance from the sole plane. The
// session-23 landing, worked out by hand: a 3 cm riser's top edge at x = 0, the sole resting on
// it 0.2 rad toe-up (sole plane z = 0.2 x, small-angle), its centre 5 cm onto the upper tread;
// the rays at x = -0.07 ... 0.17 meet the lower tread (z = -0.03) at the first two and the upper
// tread (z = 0) at the rest. Only x = 0.01 and 0.05 lie within 1.5 cm: 5 of 7 columns are not
// flush. The paper's band (-0.11, +0.02) passes every ray.
TEST(Rewards, SoleFlushCountsRaysOffTheSolePlaneWhichThePapersBandLetsPass) {
  RewardParams p;
  RewardInputs in = standing();
  in.feet.resize(2);
  in.feet[0].stance = in.feet[1].stance = true;
  const std::vector<double> flat = sole_columns({0.004, -0.002, 0.0, 0.003, -0.005, 0.001, 0.0});
  const std::vector<double> toe_up_on_edge =
      sole_columns({-0.016, -0.024, -0.002, -0.010, -0.018, -0.026, -0.034});
  in.feet[0].sole_deviation_m = flat;
  in.feet[1].sole_deviation_m = flat;
  EXPECT_EQ(term(compute_rewards(p, in), RewardTerm::kSoleFlush), 0.0);
  in.feet[1].sole_deviation_m = toe_up_on_edge;
  RewardBreakdown b = compute_rewards(p, in);
  EXPECT_NEAR(term(b, RewardTerm::kSoleFlush), 5.0 / 7.0, 1e-12);
  EXPECT_EQ(term(b, RewardTerm::kFootSoleScan), 0.0) << "the paper's band lets the toe-up sole pass";
  EXPECT_EQ(b.weighted[static_cast<int>(RewardTerm::kSoleFlush)], 0.0) << "weight 0 by default: not in the paper's table";
  // the same sole level, its heel 7 cm over the edge: the two columns over the lower tread
  in.feet[0].sole_deviation_m = sole_columns({-0.03, -0.03, 0.0, 0.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(term(compute_rewards(p, in), RewardTerm::kSoleFlush), 2.0 / 7.0 + 5.0 / 7.0, 1e-12);
  // a missed ray (nothing below) is not flush; a foot in the air is not counted at all
  in.feet[0].sole_deviation_m = flat;
  in.feet[0].sole_deviation_m[4] = std::numeric_limits<double>::quiet_NaN();
  in.feet[1].stance = false;
  EXPECT_NEAR(term(compute_rewards(p, in), RewardTerm::kSoleFlush), 1.0 / 21.0, 1e-12);
  // a wider tolerance takes the toe-up sole as flush; the weight multiplies the sum
  p = read_reward_params(ConfigNode::parse("weights: {sole_flush: -0.5}\nsole_flush_tolerance_m: 0.04\n", "r.yaml"));
  in.feet[1].stance = true;
  in.feet[0].sole_deviation_m = toe_up_on_edge;
  in.feet[1].sole_deviation_m = sole_columns({-0.05, -0.016, -0.002, -0.010, -0.018, -0.026, 0.041});
  b = compute_rewards(p, in);
  EXPECT_NEAR(term(b, RewardTerm::kSoleFlush), 2.0 / 7.0, 1e-12);
  EXPECT_NEAR(b.weighted[static_cast<int>(RewardTerm::kSoleFlush)], -0.5 * 2.0 / 7.0, 1e-12);
  EXPECT_EQ(reward_term_name(RewardTerm::kSoleFlush), "sole_flush");
  expect_refused_naming({"sole_flush_tolerance_m: 0\n", "sole_flush_tolerance_m: -0.01\n",
                         "sole_flush_tolerance_m: 0.1\n", "sole_flush_tolerance_m: .nan\n"},
                        "sole_flush_tolerance_m");
}

}  // namespace
TEST(Rewards, JointDeviationSumsTheNamedJointsDistanceFromTheirStance) {
  RewardParams p;
  RewardInputs in = standing();
  EXPECT_EQ(term(compute_rewards(p, in), RewardTerm::kJointDeviation), 0.0);  // no joints named
  in.deviation_q_rel = Eigen::VectorXd(3);
  in.deviation_q_rel << 1.3, -0.2, 0.05;  // the L1 norm, in rad
  EXPECT_NEAR(term(compute_rewards(p, in), RewardTerm::kJointDeviation), 1.55, 1e-12);
  EXPECT_EQ(compute_rewards(p, in).weighted[static_cast<int>(RewardTerm::kJointDeviation)], 0.0)
      << "weight 0 by default: not in the paper's table";
  p = read_reward_params(ConfigNode::parse(
      "weights: {joint_deviation: -0.1}\njoint_deviation_joints: [\"waist_.*_joint\", \"left_elbow_joint\"]\n", "r.yaml"));
  ASSERT_EQ(p.joint_deviation_joints.size(), 2u);
  EXPECT_EQ(p.joint_deviation_joints[0], "waist_.*_joint");
  EXPECT_NEAR(compute_rewards(p, in).weighted[static_cast<int>(RewardTerm::kJointDeviation)], -0.155, 1e-12);
  EXPECT_EQ(reward_term_name(RewardTerm::kJointDeviation), "joint_deviation");
  EXPECT_EQ(p.joint_deviation_scales, (std::vector<double>{1.0, 1.0})) << "a list: scale 1 each";
  // a map gives each pattern a scale, in file order
  p = read_reward_params(ConfigNode::parse(
      "joint_deviation_joints: {\"waist_yaw_joint\": 3, \"(left|right)_elbow_joint\": 0.5}\n", "r.yaml"));
  EXPECT_EQ(p.joint_deviation_joints, (std::vector<std::string>{"waist_yaw_joint", "(left|right)_elbow_joint"}));
  EXPECT_EQ(p.joint_deviation_scales, (std::vector<double>{3.0, 0.5}));
  // a weight without joints, a pattern that is not a regular expression, a negative scale and a
  // scalar are errors
  expect_refused_naming({"weights: {joint_deviation: -0.1}\n", "joint_deviation_joints: [\"waist_(\"]\n",
                         "joint_deviation_joints: {waist_yaw_joint: -1}\n", "joint_deviation_joints: waist\n"},
                        "joint_deviation_joints");
}

// A foot stumbles when its contact force is more horizontal than stumble_force_ratio times its
// vertical part: a toe pressed against a riser, not a sole on level ground or a slope.
TEST(Rewards, FeetStumbleFlagsAFootPushedMoreSidewaysThanUpOnly) {
  RewardParams p;
  RewardInputs in = standing();
  in.feet.resize(2);
  in.feet[0].stance = in.feet[1].stance = true;
  in.feet[0].contact_force_W = Eigen::Vector3d(0.0, 0.0, 400.0);   // level ground
  in.feet[1].contact_force_W = Eigen::Vector3d(-90.0, 0.0, 300.0);  // a 0.3 slope rising in +x
  EXPECT_EQ(term(compute_rewards(p, in), RewardTerm::kFeetStumble), 0.0);
  // the right toe against a riser: 150 N horizontal, 60 N up (2.5 > 2), the left foot as before
  in.feet[1].contact_force_W = Eigen::Vector3d(-120.0, 90.0, 60.0);
  EXPECT_EQ(term(compute_rewards(p, in), RewardTerm::kFeetStumble), 1.0);
  EXPECT_EQ(compute_rewards(p, in).weighted[static_cast<int>(RewardTerm::kFeetStumble)], 0.0)
      << "weight 0 by default: not in the paper's table";
  // at 2.6 the same force is not a stumble; the two feet count once
  p = read_reward_params(ConfigNode::parse("weights: {feet_stumble: -1.5}\nstumble_force_ratio: 2.6\n", "r.yaml"));
  EXPECT_EQ(term(compute_rewards(p, in), RewardTerm::kFeetStumble), 0.0);
  in.feet[0].contact_force_W = Eigen::Vector3d(0.0, -50.0, 10.0);  // a foot's side on a box
  in.feet[1].contact_force_W = Eigen::Vector3d(-300.0, 0.0, 0.0);
  EXPECT_EQ(compute_rewards(p, in).weighted[static_cast<int>(RewardTerm::kFeetStumble)], -1.5);
  // a foot in the air has no force and does not stumble
  in.feet[0].contact_force_W.setZero();
  in.feet[1].contact_force_W.setZero();
  EXPECT_EQ(term(compute_rewards(p, in), RewardTerm::kFeetStumble), 0.0);
  EXPECT_EQ(reward_term_name(RewardTerm::kFeetStumble), "feet_stumble");
  expect_refused_naming({"stumble_force_ratio: 0\n", "stumble_force_ratio: -2\n", "stumble_force_ratio: .nan\n"},
                        "stumble_force_ratio");
}

}  // namespace unipoint
