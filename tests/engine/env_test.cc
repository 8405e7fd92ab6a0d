#include "engine/env.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <set>

#include "terrains/custom_terrain.h"
#include "terrains/terrain_generator.h"
#include "terrains/terrain_grid.h"

namespace unipoint {
namespace {

std::shared_ptr<const RobotAsset> robot() {
  static const auto asset = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  return asset;
}

TerrainTile make_tile(TerrainType type, int level) {
  return make_terrain_tile(generate_level_tile(type, level, 7));
}

EnvConfig quiet_config() {
  EnvConfig c;
  c.domain_randomization = false;
  c.obs_noise.enabled = false;
  return c;
}

TEST(Env, StandsStillUnderZeroActions) {
  const TerrainTile tile = make_tile(TerrainType::kStairs, 0);
  Env env(robot(), quiet_config(), 1, 0);
  env.reset(tile, 0, Eigen::Vector3d::Zero());
  const double z0 = env.state().X_WB.translation().z();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kNumActions);
  for (int i = 0; i < 150; ++i) {  // 3 s
    const StepResult r = env.step(zero);
    ASSERT_FALSE(r.done()) << "terminated (" << to_string(r.termination) << ") at step " << i;
  }
  EXPECT_NEAR(env.state().X_WB.translation().z(), z0, 0.03);
  EXPECT_NEAR(env.state().projected_gravity_B().z(), -1.0, 0.01);
  // both feet carry the robot: their normal forces add up to its weight
  double force = 0;
  for (const auto& f : env.state().feet) {
    EXPECT_TRUE(f.contact);
    force += f.normal_force_n;
    // in stance since the first steps (the robot is spawned just above its feet' contact)
    EXPECT_NEAR(f.contact_time_s, env.state().time_s, 0.1);
    EXPECT_EQ(f.air_time_s, 0.0);
  }
  // double stance: the air-time aid pays nothing
  EXPECT_EQ(env.step(zero).reward.term[static_cast<int>(RewardTerm::kFeetAirTime)], 0.0);
  EXPECT_NEAR(force, robot()->model->total_mass() * 9.81, 0.1 * robot()->model->total_mass() * 9.81);
  // on level ground the normal forces on the feet point straight up, and no foot stumbles
  for (const auto& f : env.state().feet) {
    EXPECT_NEAR(f.contact_force_W.z(), f.normal_force_n, 1e-4 * f.normal_force_n);
    EXPECT_LT(f.contact_force_W.head<2>().norm(), 1e-3 * f.normal_force_n);
  }
  EXPECT_EQ(env.step(zero).reward.term[static_cast<int>(RewardTerm::kFeetStumble)], 0.0);
  // and both soles lie flush with it: every scan ray within sole_flush's 1.5 cm
  EXPECT_EQ(env.step(zero).reward.term[static_cast<int>(RewardTerm::kSoleFlush)], 0.0);
  // standing still at a zero command scores full tracking and no penalty for height
  const StepResult r = env.step(zero);
  EXPECT_GT(r.reward.term[static_cast<int>(RewardTerm::kLinVelXY)], 0.95);
  EXPECT_LT(r.reward.term[static_cast<int>(RewardTerm::kBaseHeight)], 0.01);
  EXPECT_EQ(r.reward.term[static_cast<int>(RewardTerm::kIllegalContact)], 0.0);
}

TEST(Env, GaitClockAndItsContactScheduleFollowEpisodeTime) {
  const TerrainTile tile = make_tile(TerrainType::kSlope, 0);
  Env env(robot(), quiet_config(), 1, 0);
  env.reset(tile, 0, Eigen::Vector3d(0.5, 0.0, 0.0));  // a moving command: the schedule steps
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kNumActions);
  StepResult r;
  for (int i = 0; i < 13; ++i) r = env.step(zero);
  const double t = 13 * env.config().control_dt_s();
  ASSERT_NEAR(env.state().time_s, t, 1e-12);
  Observation obs;
  obs.allocate(1, field_bit(ObsField::kGaitClock));
  env.write_observation(field_bit(ObsField::kGaitClock), 0, &obs);
  const double angle = 2.0 * M_PI * (t / kGaitPeriodS - std::floor(t / kGaitPeriodS));
  EXPECT_NEAR(obs.gait_clock.data[0], std::sin(angle), 1e-6);
  EXPECT_NEAR(obs.gait_clock.data[1], std::cos(angle), 1e-6);
  // phase 0.325: foot 0 is meant to be down, foot 1 (0.825) up; the standing robot has both
  // down, so half of its feet match
  ASSERT_TRUE(env.state().feet[0].contact && env.state().feet[1].contact);
  EXPECT_EQ(r.reward.term[static_cast<int>(RewardTerm::kGaitContact)], 0.5);
  // the right leg is 56% through its swing: its reference bends the knee by 0.5 sin(0.5625 pi),
  // which the standing robot (within a few hundredths of a radian of its stance) does not
  const double knee = 0.5 * std::sin(M_PI * 0.5625);
  EXPECT_NEAR(r.reward.term[static_cast<int>(RewardTerm::kGaitJointReference)],
              std::exp(-2.0 * knee * std::sqrt(1.5)), 0.03);
  // a new episode starts the clock at phase 0; under a standing command both feet match
  env.reset(tile, 1, Eigen::Vector3d::Zero());
  env.write_observation(field_bit(ObsField::kGaitClock), 0, &obs);
  EXPECT_EQ(obs.gait_clock.data[0], 0.0f);
  EXPECT_EQ(obs.gait_clock.data[1], 1.0f);
  for (int i = 0; i < 10; ++i) r = env.step(zero);
  EXPECT_EQ(r.reward.term[static_cast<int>(RewardTerm::kGaitContact)], 1.0);
  EXPECT_GT(r.reward.term[static_cast<int>(RewardTerm::kGaitJointReference)], 0.9);  // the stance is the reference
}

TEST(Env, TheGaitRampReadsTheEpisodesTime) {
  const TerrainTile tile = make_tile(TerrainType::kSlope, 0);
  EnvConfig c = quiet_config();
  c.rewards.gait_ramp_s = 0.5;
  Env env(robot(), c, 1, 0);
  env.reset(tile, 0, Eigen::Vector3d::Zero());  // standing command: both feet meant to be down
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kNumActions);
  StepResult r;
  for (int i = 0; i < 5; ++i) r = env.step(zero);
  ASSERT_TRUE(env.state().feet[0].contact && env.state().feet[1].contact);
  EXPECT_NEAR(r.reward.term[static_cast<int>(RewardTerm::kGaitContact)], env.state().time_s / 0.5, 1e-9);
  for (int i = 0; i < 25; ++i) r = env.step(zero);  // 0.6 s: past the ramp
  EXPECT_EQ(r.reward.term[static_cast<int>(RewardTerm::kGaitContact)], 1.0);
  env.reset(tile, 1, Eigen::Vector3d::Zero());  // a new episode ramps again
  r = env.step(zero);
  EXPECT_NEAR(r.reward.term[static_cast<int>(RewardTerm::kGaitContact)], 0.02 / 0.5, 1e-9);
}

// The joint-deviation penalty reads the joints its patterns name: here the waist's three, which
// the waist-yaw action turns away from the stance while the others stay near it.
TEST(Env, JointDeviationMeasuresTheNamedJointsFromTheirStance) {
  const TerrainTile tile = make_tile(TerrainType::kSlope, 0);
  const RobotAsset& a = *robot();
  std::vector<int> waist;
  int waist_yaw = -1;
  for (int i = 0; i < a.num_actions(); ++i) {
    const std::string& name = a.model->dof_joint(a.driven_dofs[static_cast<std::size_t>(i)]).name;
    if (name.rfind("waist_", 0) == 0) waist.push_back(i);
    if (name == "waist_yaw_joint") waist_yaw = i;
  }
  ASSERT_EQ(waist.size(), 3u);
  ASSERT_GE(waist_yaw, 0);
  EnvConfig c = quiet_config();
  c.rewards.joint_deviation_joints = {"waist_.*_joint"};
  Env env(robot(), c, 1, 0);
  env.reset(tile, 0, Eigen::Vector3d::Zero());
  Eigen::VectorXd action = Eigen::VectorXd::Zero(kNumActions);
  action(waist_yaw) = 1.0;  // a target 0.25 rad from the stance (action scale 0.25)
  StepResult r;
  for (int i = 0; i < 25; ++i) r = env.step(action);
  double expected = 0;
  for (int i : waist)
    expected += std::abs(env.state().q(a.driven_dofs[static_cast<std::size_t>(i)]) - a.default_action_q(i));
  const double measured = r.reward.term[static_cast<int>(RewardTerm::kJointDeviation)];
  EXPECT_NEAR(measured, expected, 1e-12);
  EXPECT_GT(measured, 0.15) << "the waist turned toward its 0.25 rad target";
  EXPECT_LT(measured, 0.35);
  // scaled patterns: waist yaw x3 by the first pattern that names it, roll and pitch x1 by the
  // second; the same episode (rewards do not act on the physics) reads 2 |dq_yaw| more
  const double yaw_dev = std::abs(env.state().q(a.driven_dofs[static_cast<std::size_t>(waist_yaw)]) -
                                  a.default_action_q(waist_yaw));
  c.rewards.joint_deviation_joints = {"waist_yaw_joint", "waist_.*_joint"};
  c.rewards.joint_deviation_scales = {3.0, 1.0};
  Env scaled(robot(), c, 1, 0);
  scaled.reset(tile, 0, Eigen::Vector3d::Zero());
  for (int i = 0; i < 25; ++i) r = scaled.step(action);
  EXPECT_NEAR(r.reward.term[static_cast<int>(RewardTerm::kJointDeviation)], measured + 2.0 * yaw_dev, 1e-9);
  c.rewards.joint_deviation_scales.clear();
  // a pattern that names no driven joint is an error naming it and the robot
  c.rewards.joint_deviation_joints = {"waist_.*_joint", "tail_joint"};
  try {
    Env bad(robot(), c, 1, 0);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("tail_joint"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("joint_deviation_joints"), std::string::npos) << e.what();
  }
}

// Ground friction holds a standing robot's soles while its waist turns the upper body (0.5 rad
// over 0.5 s, a reaction torque far below what friction at both soles can take). Measured: the
// soles turned 0.0003 rad. A 1 rad swing and back within 0.1 s does spin them (0.33 rad), as it
// should: its ~100 N m reaction exceeds the soles' torsional friction.
TEST(Env, TheSolesHoldTheGroundWhenTheWaistTurnsTheUpperBody) {
  const TerrainTile tile = make_tile(TerrainType::kSlope, 0);
  const RobotAsset& a = *robot();
  int waist_yaw = -1;
  for (int i = 0; i < a.num_actions(); ++i)
    if (a.model->dof_joint(a.driven_dofs[static_cast<std::size_t>(i)]).name == "waist_yaw_joint") waist_yaw = i;
  ASSERT_GE(waist_yaw, 0);
  auto sole_yaw = [](const FootState& f) { return std::atan2(f.X_WF.linear()(1, 0), f.X_WF.linear()(0, 0)); };
  Env env(robot(), quiet_config(), 1, 0);
  env.reset(tile, 0, Eigen::Vector3d::Zero());
  Eigen::VectorXd action = Eigen::VectorXd::Zero(kNumActions);
  for (int i = 0; i < 25; ++i) env.step(action);
  const double left0 = sole_yaw(env.state().feet[0]), right0 = sole_yaw(env.state().feet[1]);
  double largest_slip = 0;
  for (int i = 0; i < 50; ++i) {
    action[waist_yaw] = std::min(1.0, (i + 1) / 25.0) * 0.5 / a.config.action_scale;
    ASSERT_FALSE(env.step(action).done()) << i;
    largest_slip = std::max({largest_slip, std::abs(sole_yaw(env.state().feet[0]) - left0),
                             std::abs(sole_yaw(env.state().feet[1]) - right0)});
  }
  EXPECT_LT(largest_slip, 0.01);
  // the waist did turn: the joint is within a tenth of its 0.5 rad target
  EXPECT_NEAR(env.state().q(a.driven_dofs[static_cast<std::size_t>(waist_yaw)]), 0.5, 0.05);
}

TEST(Env, ScriptedCollapseTerminatesAsAFall) {
  const TerrainTile tile = make_tile(TerrainType::kStairs, 0);
  Env env(robot(), quiet_config(), 1, 0);
  env.reset(tile, 0, Eigen::Vector3d::Zero());
  // deep squat far beyond the stance: knees fully bent, hips flexed
  Eigen::VectorXd squat = Eigen::VectorXd::Zero(kNumActions);
  for (int i : {3, 9}) squat(i) = 10.0;       // knees
  for (int i : {0, 6}) squat(i) = -10.0;      // hip pitch
  Termination t = Termination::kNone;
  for (int i = 0; i < 250 && t == Termination::kNone; ++i) t = env.step(squat).termination;
  EXPECT_TRUE(t == Termination::kFall || t == Termination::kIllegalContact) << to_string(t);
}

// The foot-impact reward reads a_f = |v_f(t) - v_f(t - 20 ms)| / 20 ms, the sole's mean
// acceleration over the control step; a standing foot reads ~0 and a squatting robot's feet move.
TEST(Env, FootAccelerationIsTheSolesMeanOverTheControlStep) {
  const TerrainTile tile = make_tile(TerrainType::kStairs, 0);
  Env env(robot(), quiet_config(), 1, 0);
  env.reset(tile, 0, Eigen::Vector3d::Zero());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kNumActions);
  for (int i = 0; i < 50; ++i) env.step(zero);
  for (const auto& f : env.state().feet) EXPECT_LT(f.acceleration_mps2, 0.5);
  Eigen::VectorXd squat = Eigen::VectorXd::Zero(kNumActions);
  for (int i : {3, 9}) squat(i) = 10.0;
  for (int i : {0, 6}) squat(i) = -10.0;
  double largest = 0;
  for (int i = 0; i < 40; ++i) {
    std::vector<Eigen::Vector3d> before;
    for (const auto& f : env.state().feet) before.push_back(f.velocity_W);
    if (env.step(squat).done()) break;
    for (std::size_t f = 0; f < before.size(); ++f) {
      const FootState& foot = env.state().feet[f];
      EXPECT_NEAR(foot.acceleration_mps2, (foot.velocity_W - before[f]).norm() / 0.02, 1e-9);
      largest = std::max(largest, foot.acceleration_mps2);
    }
  }
  EXPECT_GT(largest, 1.0);
}

TEST(Env, SameSeedsSameTrajectoryBitwise) {
  const TerrainTile tile = make_tile(TerrainType::kDiscrete, 4);
  EnvConfig cfg;  // randomization and noise on
  Env a(robot(), cfg, 3, 5), b(robot(), cfg, 3, 5);
  a.reset(tile, 11);
  b.reset(tile, 11);
  // b runs an unrelated episode first: history must not leak into episode 11
  b.reset(tile, 99);
  for (int i = 0; i < 20; ++i) b.step(Eigen::VectorXd::Constant(kNumActions, 0.3));
  b.reset(tile, 11);
  auto rng = make_stream(1, 0, 0, StreamPurpose::kGeneric);
  Observation oa, ob;
  const ObsFieldMask mask = field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kPrivileged);
  oa.allocate(1, mask);
  ob.allocate(1, mask);
  for (int i = 0; i < 100; ++i) {
    Eigen::VectorXd act(kNumActions);
    for (int k = 0; k < kNumActions; ++k) act(k) = normal(rng, 0.0, 0.5);
    const StepResult ra = a.step(act), rb = b.step(act);
    ASSERT_EQ(ra.reward.total, rb.reward.total) << "step " << i;
    ASSERT_EQ(ra.termination, rb.termination);
    if (ra.done()) break;
  }
  EXPECT_EQ(a.state().q, b.state().q);
  a.write_observation(mask, 0, &oa);
  b.write_observation(mask, 0, &ob);
  EXPECT_EQ(oa.proprio_history.data, ob.proprio_history.data);
  EXPECT_EQ(oa.privileged.data, ob.privileged.data);
}

// The height map takes the points' dropout and outliers (sensors/height_map_degradation.h): each
// cell of a degraded map is its clean value, the missed-ray value -4 m, or an outlier inside the
// crop box's z range [-1.4, 0.2] m; the same step reads the same map twice, the next step other
// draws; the physics never sees any of it. 187 cells at 30 % dropout: 56 +- 6 lost.
TEST(Env, TheHeightMapLosesAndCorruptsSamplesAsTheDegradationSays) {
  const TerrainTile tile = make_tile(TerrainType::kStairs, 3);
  EnvConfig clean_cfg = quiet_config();
  clean_cfg.sensors.degradation.dropout = 0.0f;
  clean_cfg.sensors.degradation.outlier_fraction = 0.0f;
  EnvConfig degraded_cfg = clean_cfg;
  degraded_cfg.sensors.degradation.dropout = 0.3f;
  degraded_cfg.sensors.degradation.outlier_fraction = 0.05f;
  Env clean(robot(), clean_cfg, 3, 0), degraded(robot(), degraded_cfg, 3, 0);
  clean.reset(tile, 4);
  degraded.reset(tile, 4);
  const ObsFieldMask mask = field_bit(ObsField::kHeightMap);
  std::vector<float> previous_lost;
  for (int step = 0; step < 3; ++step) {
    clean.step(Eigen::VectorXd::Zero(kNumActions));
    degraded.step(Eigen::VectorXd::Zero(kNumActions));
    ASSERT_EQ(clean.state().q, degraded.state().q) << "the map's draws reached the physics";
    Observation c, d, again;
    c.allocate(1, mask);
    d.allocate(1, mask);
    again.allocate(1, mask);
    clean.write_observation(mask, 0, &c);
    degraded.write_observation(mask, 0, &d);
    degraded.write_observation(mask, 0, &again);
    EXPECT_EQ(d.height_map.data, again.height_map.data) << "step " << step;
    int lost = 0, outliers = 0, kept = 0;
    std::vector<float> lost_at(d.height_map.data.size(), 0.0f);
    for (std::size_t k = 0; k < d.height_map.data.size(); ++k) {
      const float v = d.height_map.data[k], truth = c.height_map.data[k];
      if (v == truth) {
        ++kept;
      } else if (v == -4.0f) {
        ++lost;
        lost_at[k] = 1.0f;
      } else {
        ++outliers;
        EXPECT_GE(v, -1.4f) << k;
        EXPECT_LE(v, 0.2f) << k;
      }
    }
    EXPECT_GE(lost, 30) << "step " << step;
    EXPECT_LE(lost, 85) << "step " << step;
    EXPECT_GE(outliers, 1) << "step " << step;
    EXPECT_LE(outliers, 10) << "step " << step;  // round(0.05 x cells left) draws
    EXPECT_GT(kept, 80) << "step " << step;
    if (step > 0) {
      EXPECT_NE(lost_at, previous_lost) << "the same cells lost in two steps";
    }
    previous_lost = lost_at;
  }
}

TEST(Env, RandomizedDelayAndCommandComeFromTheEpisodeSeed) {
  const TerrainTile tile = make_tile(TerrainType::kSlope, 2);
  Env env(robot(), EnvConfig{}, 3, 0);
  std::set<int> delays;
  for (std::uint64_t e = 0; e < 40; ++e) {
    env.reset(tile, e);
    delays.insert(env.action_delay_substeps());
    const Eigen::Vector3d c = env.command();
    EXPECT_GE(c.x(), -1.0);
    EXPECT_LE(c.x(), 1.2);
    EXPECT_LE(std::abs(c.y()), 0.55);
    EXPECT_LE(std::abs(c.z()), 1.2);
  }
  EXPECT_EQ(*delays.begin(), 0);
  EXPECT_EQ(*delays.rbegin(), 8);  // 0..40 ms at 5 ms substeps
}

TEST(Env, CommandsAreRedrawnMidEpisodeOnlyWhenConfigured) {
  const TerrainTile tile = make_tile(TerrainType::kStairs, 0);
  EnvConfig cfg = quiet_config();
  cfg.commands.resample_interval_s = 0.5;
  Env env(robot(), cfg, 1, 0);
  env.reset(tile, 3);
  std::set<double> seen = {env.command().x()};
  for (int i = 0; i < 60; ++i) env.step(Eigen::VectorXd::Zero(kNumActions));  // 1.2 s
  seen.insert(env.command().x());
  EXPECT_EQ(seen.size(), 2u) << "a new command after 0.5 s";
  // a fixed (evaluation) command never changes without the heading hold
  cfg.commands.heading_hold_in_evaluation = false;
  Env fixed(robot(), cfg, 1, 0);
  fixed.reset(tile, 3, Eigen::Vector3d(1.0, 0.0, 0.3));
  for (int i = 0; i < 60; ++i) fixed.step(Eigen::VectorXd::Zero(kNumActions));
  EXPECT_EQ(fixed.command(), Eigen::Vector3d(1.0, 0.0, 0.3));
  // and with it only its yaw rate does
  env.reset(tile, 3, Eigen::Vector3d(1.0, 0.2, 0.3));
  for (int i = 0; i < 60; ++i) env.step(Eigen::VectorXd::Zero(kNumActions));
  EXPECT_EQ(env.command().head<2>(), Eigen::Vector2d(1.0, 0.2));
  EXPECT_NE(env.command().z(), 0.3);
}

// The same tile with the robot started at another yaw (the heading hold steers back to +x).
TerrainTile with_start_yaw(const TerrainTile& tile, double yaw_rad) {
  auto mesh = std::make_shared<TerrainMesh>(*tile.mesh);
  mesh->meta.start.yaw = yaw_rad;
  TerrainTile t = tile;
  t.mesh = mesh;
  return t;
}

TEST(Env, TheHeadingHoldTurnsTheYawRateCommandTowardTheTrackAxis) {
  const TerrainTile flat = make_tile(TerrainType::kSlope, 0);
  EnvConfig cfg = quiet_config();
  cfg.commands.heading_gain_per_s = 0.5;
  cfg.commands.yaw_rate_radps = Range{-1.0, 0.8};
  Env env(robot(), cfg, 1, 0);
  // gain x (0 - yaw), wrapped to (-pi, pi], clipped to the yaw-rate range
  const struct { double start_yaw, expected; } cases[] = {
      {0.6, -0.3},                  // turned left of +x: turn right
      {-0.4, 0.2},                  // turned right: turn left
      {2.0 * M_PI - 0.2, 0.1},      // the same as -0.2 rad
      {3.0, -1.0},                  // 1.5 rad/s wanted, clipped to the range's low end
      {-3.0, 0.8},                  // and to its high end
  };
  for (const auto& c : cases) {
    env.reset(with_start_yaw(flat, c.start_yaw), 0, Eigen::Vector3d(0.5, 0.0, 0.0));
    EXPECT_NEAR(env.command().z(), c.expected, 1e-6) << "start yaw " << c.start_yaw;
    EXPECT_EQ(env.command().x(), 0.5);
  }
  // recomputed from the yaw every step: the observation carries it
  env.reset(with_start_yaw(flat, 0.6), 0, Eigen::Vector3d(0.5, 0.0, 0.0));
  for (int i = 0; i < 25; ++i) {
    env.step(Eigen::VectorXd::Zero(kNumActions));
    const double wanted = std::clamp(-0.5 * std::remainder(env.state().yaw(), 2.0 * M_PI), -1.0, 0.8);
    ASSERT_NEAR(env.command().z(), wanted, 1e-9) << "step " << i;
  }
  Observation obs;
  obs.allocate(1, field_bit(ObsField::kCommand));
  env.write_observation(field_bit(ObsField::kCommand), 0, &obs);
  EXPECT_FLOAT_EQ(obs.command.data[2], static_cast<float>(env.command().z()));
}

TEST(Env, TheYawRateTermCanTrackTheYawRateAveragedOverAWindow) {
  const TerrainTile flat = make_tile(TerrainType::kSlope, 0);
  EnvConfig instant = quiet_config();
  instant.commands.heading_hold_in_evaluation = false;
  EnvConfig windowed = instant;
  windowed.rewards.yaw_rate_window_s = 0.4;  // 20 control steps
  const double s2 = instant.rewards.sigma_w_radps * instant.rewards.sigma_w_radps;
  const double command = 0.2;
  Env a(robot(), instant, 1, 0), b(robot(), windowed, 1, 0);
  a.reset(flat, 0, Eigen::Vector3d(0.5, 0.0, command));
  b.reset(flat, 0, Eigen::Vector3d(0.5, 0.0, command));
  std::vector<double> rates;
  double largest_difference = 0;
  for (int k = 0; k < 60; ++k) {
    // the legs swing the base about z: hip yaw and roll one way and then the other
    Eigen::VectorXd action = Eigen::VectorXd::Zero(kNumActions);
    for (int i = 0; i < kNumActions; ++i) action(i) = 0.6 * std::sin(0.3 * k + i);
    const StepResult ra = a.step(action), rb = b.step(action);
    ASSERT_EQ(a.state().w_WB_W, b.state().w_WB_W) << "the window changes the reward, not the physics";
    const double w = b.state().w_WB_W.z();
    rates.push_back(w);
    const std::size_t n = std::min<std::size_t>(rates.size(), 20);
    double mean = 0;
    for (std::size_t j = rates.size() - n; j < rates.size(); ++j) mean += rates[j];
    mean /= static_cast<double>(n);
    const double term_a = ra.reward.term[static_cast<int>(RewardTerm::kYawRate)];
    const double term_b = rb.reward.term[static_cast<int>(RewardTerm::kYawRate)];
    ASSERT_NEAR(term_a, std::exp(-(w - command) * (w - command) / s2), 1e-12) << k;
    ASSERT_NEAR(term_b, std::exp(-(mean - command) * (mean - command) / s2), 1e-12) << k;
    largest_difference = std::max(largest_difference, std::abs(term_a - term_b));
  }
  EXPECT_GT(largest_difference, 1e-3) << "the legs did not turn the base";
  // the window restarts with the episode
  b.reset(flat, 1, Eigen::Vector3d(0.5, 0.0, command));
  const StepResult first = b.step(Eigen::VectorXd::Zero(kNumActions));
  const double w = b.state().w_WB_W.z();
  EXPECT_NEAR(first.reward.term[static_cast<int>(RewardTerm::kYawRate)],
              std::exp(-(w - command) * (w - command) / s2), 1e-12);
}

TEST(Env, TheHeadingHoldIsConfiguredUnderCommandsAndBadValuesAreRefusedByName) {
  const EnvConfig c = read_env_config(ConfigNode::parse(
      "commands: {heading_hold_fraction: 0.5, heading_gain_per_s: 0.8, heading_hold_in_evaluation: false}\n",
      "env.yaml"));
  EXPECT_EQ(c.commands.heading_hold_fraction, 0.5);
  EXPECT_EQ(c.commands.heading_gain_per_s, 0.8);
  EXPECT_FALSE(c.commands.heading_hold_in_evaluation);
  EXPECT_EQ(EnvConfig{}.commands.heading_hold_fraction, 0.0) << "the paper draws every yaw rate";
  for (const char* bad : {"commands: {heading_hold_fraction: 1.5}\n", "commands: {heading_gain_per_s: -1}\n"}) {
    try {
      read_env_config(ConfigNode::parse(bad, "env.yaml"));
      ADD_FAILURE() << "expected an error for " << bad;
    } catch (const ConfigError& e) {
      const std::string key = std::string(bad).find("fraction") != std::string::npos ? "heading_hold_fraction"
                                                                                      : "heading_gain_per_s";
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("env.yaml"), std::string::npos) << e.what();
    }
  }
}

TEST(Env, AShareOfDrawnCommandsHoldsTheHeadingAndNoShareLeavesTheDrawsAsTheyWere) {
  const TerrainTile turned = with_start_yaw(make_tile(TerrainType::kSlope, 0), 0.6);
  EnvConfig paper = quiet_config();
  EnvConfig half = paper;
  half.commands.heading_hold_fraction = 0.5;
  EnvConfig all = paper;
  all.commands.heading_hold_fraction = 1.0;
  Env env_paper(robot(), paper, 1, 0), env_half(robot(), half, 1, 0), env_all(robot(), all, 1, 0);
  int held = 0;
  const int episodes = 40;
  for (int e = 0; e < episodes; ++e) {
    env_paper.reset(turned, static_cast<std::uint64_t>(e));
    env_half.reset(turned, static_cast<std::uint64_t>(e));
    env_all.reset(turned, static_cast<std::uint64_t>(e));
    // the velocities come first from the same stream: one draw more changes none of them
    EXPECT_EQ(env_half.command().head<2>(), env_paper.command().head<2>());
    EXPECT_EQ(env_all.command().head<2>(), env_paper.command().head<2>());
    EXPECT_NEAR(env_all.command().z(), -0.3, 1e-6);
    const bool is_held = std::abs(env_half.command().z() + 0.3) < 1e-6;
    if (!is_held) {
      EXPECT_EQ(env_half.command().z(), env_paper.command().z());
    }
    held += is_held;
  }
  EXPECT_GT(held, episodes / 4);
  EXPECT_LT(held, 3 * episodes / 4);
}

// The feet's contact force is the sum of the normal forces along their contact normals: on a
// ramp rising 0.25 in +x it leans back by exactly that slope, whatever part of the sole touches,
// and feet_stumble compares its horizontal and vertical parts with stumble_force_ratio. The
// robot stands off the face's diagonals, which cross at its centre (3, 0): a sole that sinks
// into the edge between the face's two triangles, as the spawn on an incline sinks the toes,
// is pushed along that edge's normals as well (at (3, 0) the left foot met 12 kN of normal force
// whose directions cancel to 0.8 kN: Bullet's internal-edge contacts, not adjusted by the engine).
TEST(Env, TheFeetsContactForceIsNormalToTheFaceTheyStandOn) {
  const double rise_over_run = 0.25;
  const TerrainTile ramp = make_terrain_tile(parse_custom_terrain_yaml(
      "start: {x: 2.0, y: 1.0, yaw: 0.0}\n"
      "primitives:\n"
      "  - ramp: {min: [0, -2, -1], max: [6, 2], top_z: [0.0, 1.5]}\n", "ramp.yaml"));
  std::vector<std::array<double, 2>> stumble_at;  // the term at ratio 0.2, then 0.3, per step
  for (const double ratio : {0.2, 0.3}) {
    EnvConfig c = quiet_config();
    c.rewards.stumble_force_ratio = ratio;
    Env env(robot(), c, 1, 0);
    env.reset(ramp, 0, Eigen::Vector3d::Zero());
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kNumActions);
    for (int i = 0; i < 25; ++i) {  // 0.5 s: the feet settle onto the incline
      const StepResult r = env.step(zero);
      ASSERT_FALSE(r.done()) << "terminated (" << to_string(r.termination) << ") at step " << i;
      if (i >= 20) {
        stumble_at.push_back({ratio, r.reward.term[static_cast<int>(RewardTerm::kFeetStumble)]});
        // the soles lie along the incline: flush with it, though 14 degrees off level
        EXPECT_EQ(r.reward.term[static_cast<int>(RewardTerm::kSoleFlush)], 0.0) << "step " << i;
      }
    }
    for (const auto& f : env.state().feet) {
      ASSERT_TRUE(f.contact);
      ASSERT_GT(f.contact_force_W.z(), 50.0);  // N: each foot carries part of the robot
      // the face's normal is (-0.25, 0, 1) / |.|: the force on the foot points up and back
      EXPECT_NEAR(f.contact_force_W.x() / f.contact_force_W.z(), -rise_over_run, 1e-3);
      EXPECT_NEAR(f.contact_force_W.y() / f.contact_force_W.z(), 0.0, 1e-3);
      EXPECT_NEAR(f.contact_force_W.norm(), f.normal_force_n, 1e-6 * f.normal_force_n);
    }
  }
  // 0.25 is more horizontal than 0.2 x vertical and less than 0.3 x vertical
  for (const auto& [ratio, stumble] : stumble_at) EXPECT_EQ(stumble, ratio < 0.25 ? 1.0 : 0.0) << ratio;
}


// A foot whose sole the ramp's diagonal (the edge its two coplanar triangles share) crosses: the
// plain contacts push it sideways as well (the edge's direction, not the face's), the internal-
// edge correction gives every contact the face's normal (engine/internal_edge_contacts.h).
TEST(Env, SmoothInternalEdgesGiveAFootOnATrianglesSharedEdgeTheFacesNormal) {
  const TerrainTile ramp = make_terrain_tile(parse_custom_terrain_yaml(
      "start: {x: 2.97, y: -0.1, yaw: 0.0}\n"  // the diagonal runs under the left sole
      "primitives:\n"
      "  - ramp: {min: [0, -2, -1], max: [6, 2], top_z: [0.0, 1.5]}\n", "ramp.yaml"));
  const Eigen::Vector3d face_normal = Eigen::Vector3d(-0.25, 0.0, 1.0).normalized();
  // off unless configured (it changes every trajectory); the shipped bench config turns it on
  EXPECT_FALSE(EnvConfig{}.smooth_internal_edges);
  EXPECT_TRUE(read_env_config(ConfigNode::load_file(std::filesystem::path(UNIPOINT_SOURCE_DIR) /
                                                    "benchmarks/env_configs/smooth_internal_edges.yaml"))
                  .smooth_internal_edges);
  try {
    read_env_config(ConfigNode::parse("smooth_internal_edges: sometimes\n", "env.yaml"));
    ADD_FAILURE() << "expected an error for a value that is not a bool";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("smooth_internal_edges"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("env.yaml"), std::string::npos) << e.what();
  }
  for (const bool smooth : {false, true}) {
    EnvConfig c = quiet_config();
    c.smooth_internal_edges = smooth;
    Env env(robot(), c, 1, 0);
    env.reset(ramp, 0, Eigen::Vector3d::Zero());
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kNumActions);
    double most_off_normal = 0;  // the largest |F x n| / |F| of a foot's force over the steps
    int contacts = 0;
    for (int i = 0; i < 25; ++i) {
      const StepResult r = env.step(zero);
      ASSERT_FALSE(r.done()) << "terminated (" << to_string(r.termination) << ") at step " << i;
      for (const auto& f : env.state().feet) {
        if (f.contact_force_W.norm() < 50.0) continue;  // N: a foot landing, or in the air
        ++contacts;
        const double off_normal = f.contact_force_W.cross(face_normal).norm() / f.contact_force_W.norm();
        most_off_normal = std::max(most_off_normal, off_normal);
      }
    }
    EXPECT_GT(contacts, 20);
    if (smooth) {
      EXPECT_LT(most_off_normal, 1e-3) << "every contact along the face's normal";
    } else {
      EXPECT_GT(most_off_normal, 0.05) << "the plain contacts at the edge lean sideways (session 22: 0.11)";
    }
  }
}

}  // namespace
}  // namespace unipoint
