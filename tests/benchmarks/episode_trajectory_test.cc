#include "benchmarks/episode_trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

namespace unipoint {
namespace {

Protocol one_flat_episode() {
  Protocol p;
  p.name = "episode_trajectory_test";
  p.run_seed = 3;
  p.methods = {MethodSpec{"blind", "blind"}};  // an untrained network: it moves, then falls
  p.terrains = {"slope"};
  p.levels = {0};
  p.conditions = {EvalCondition{}};
  p.training_seeds = p.envs = p.rollouts = 1;
  p.command_vx_mps = 1.0;
  return p;
}

// Rz(yaw) Ry(pitch) Rx(roll): the z-y-x angles the trajectory's columns are.
Eigen::Matrix3d rotation_zyx(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(TrajectoryRecorder, ARowPerStepThatEndsWhereTheEpisodeRecordSays) {
  const Protocol p = one_flat_episode();
  EnvConfig env;
  EnvEpisodeRunner runner(make_env_runner_shared(p, env), 0);
  const EpisodeSpec spec = plan_episodes(p).front();
  TrajectoryRecorder trajectory;
  // the base's orientation beside each row, to check the rows' angles against
  std::vector<Eigen::Matrix3d> base_rotation_W;
  std::vector<Eigen::VectorXd> tau_driven;
  std::vector<std::vector<Eigen::Matrix3d>> sole_rotation_W;
  const EpisodeObserver record = trajectory.observer();
  const EpisodeRecord rec = runner.run_observed(spec, [&](const EpisodeStepView& v) {
    record(v);
    base_rotation_W.push_back(v.env.state().X_WB.linear());
    tau_driven.push_back(v.env.state().tau_driven);
    sole_rotation_W.emplace_back();
    for (const FootState& foot : v.env.state().feet) sole_rotation_W.back().push_back(foot.X_WF.linear());
  });
  const auto& rows = trajectory.rows();
  // the state of each action, then the last state: steps + 1 rows, 20 ms apart
  const double dt = env.control_dt_s();
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(std::lround(rec.duration_s / dt)) + 1);
  for (std::size_t i = 0; i < rows.size(); ++i) ASSERT_NEAR(rows[i].time_s, i * dt, 1e-9) << i;
  // the record's distance is the progress along +x from the first row to the last
  EXPECT_NEAR(rows.back().base_W.x() - rows.front().base_W.x(), rec.distance_m, 1e-9);
  // and its greatest progress the farthest row
  double farthest_m = 0;
  for (const auto& row : rows) farthest_m = std::max(farthest_m, row.base_W.x() - rows.front().base_W.x());
  EXPECT_NEAR(rec.max_progress_m, farthest_m, 1e-9);
  EXPECT_GT(rec.max_progress_m, rec.distance_m + 0.01) << "this episode's fall ends short of its farthest point";
  EXPECT_GT(rows.front().base_W.z(), 0.5) << "standing at the start";
  // yaw, pitch and roll give back the base's rotation; it spawns level and ends a fall tilted
  ASSERT_EQ(base_rotation_W.size(), rows.size());
  double tilt_rad = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Eigen::Matrix3d R = rotation_zyx(rows[i].yaw_rad, rows[i].pitch_rad, rows[i].roll_rad);
    ASSERT_LT((R - base_rotation_W[i]).norm(), 1e-9) << "t = " << rows[i].time_s;
    tilt_rad = std::max({tilt_rad, std::abs(rows[i].pitch_rad), std::abs(rows[i].roll_rad)});
  }
  EXPECT_LT(std::abs(rows.front().pitch_rad) + std::abs(rows.front().roll_rad), 0.02);
  // each sole's pitch and roll, with the yaw its rotation has, give back that rotation; the soles
  // stand level at the spawn and tilt at some step of the fall
  double sole_tilt_rad = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].sole_pitch_rad.size(), sole_rotation_W[i].size());
    for (std::size_t f = 0; f < sole_rotation_W[i].size(); ++f) {
      const Eigen::Matrix3d& Rf = sole_rotation_W[i][f];
      const double yaw = std::atan2(Rf(1, 0), Rf(0, 0));
      const Eigen::Matrix3d rebuilt = rotation_zyx(yaw, rows[i].sole_pitch_rad[f], rows[i].sole_roll_rad[f]);
      ASSERT_LT((rebuilt - Rf).norm(), 1e-9) << "foot " << f << ", t = " << rows[i].time_s;
      if (i == 0) {
        EXPECT_LT(std::abs(rows[i].sole_pitch_rad[f]) + std::abs(rows[i].sole_roll_rad[f]), 0.02) << f;
      }
      sole_tilt_rad = std::max({sole_tilt_rad, std::abs(rows[i].sole_pitch_rad[f]), std::abs(rows[i].sole_roll_rad[f])});
    }
  }
  EXPECT_GT(sole_tilt_rad, 0.05);
  ASSERT_EQ(rec.outcome, EpisodeEnd::kFall);
  EXPECT_GT(tilt_rad, 0.3) << "a fall tilts the base";
  // the fixed command's velocities, and a yaw rate that holds the +x heading at every row
  for (const TrajectoryRow& r : rows) {
    ASSERT_EQ(r.command.x(), 1.0);
    ASSERT_EQ(r.command.y(), 0.0);
    const double held = std::clamp(-env.commands.heading_gain_per_s * std::remainder(r.yaw_rad, 2.0 * M_PI),
                                   env.commands.yaw_rate_radps.lo, env.commands.yaw_rate_radps.hi);
    ASSERT_NEAR(r.command.z(), held, 1e-9) << "t = " << r.time_s;
  }
  // every driven joint, in action order: the spawn's stance at the first row, then moving
  const RobotAsset robot = load_robot(default_robot_yaml());
  ASSERT_EQ(trajectory.joint_names().size(), static_cast<std::size_t>(robot.num_actions()));
  EXPECT_EQ(trajectory.joint_names().front(), "left_hip_pitch_joint");
  double moved_rad = 0;
  for (int i = 0; i < robot.num_actions(); ++i) {
    ASSERT_EQ(rows.front().joint_q_rad.size(), robot.num_actions());
    EXPECT_NEAR(rows.front().joint_q_rad(i), robot.default_action_q(i), 1e-3) << trajectory.joint_names()[i];
    for (const TrajectoryRow& r : rows) moved_rad = std::max(moved_rad, std::abs(r.joint_q_rad(i) - robot.default_action_q(i)));
  }
  EXPECT_GT(moved_rad, 0.05) << "the untrained network moves its joints";
  // the joints' torques are the state's, and they hold the robot up (the knees carry its weight)
  double max_tau_nm = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].joint_tau_nm, tau_driven[i]) << "t = " << rows[i].time_s;
    max_tau_nm = std::max(max_tau_nm, rows[i].joint_tau_nm.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(max_tau_nm, 10.0);
  // the same episode again: the same path, bit for bit
  TrajectoryRecorder again;
  runner.run_observed(spec, again.observer());
  EXPECT_EQ(again.csv(), trajectory.csv());
  // the CSV: a header and a row per state; the last row's x reads back
  std::istringstream csv(trajectory.csv());
  std::string line, last;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("time_s,x_m,y_m,z_m,yaw_rad,pitch_rad,roll_rad,vx_mps,", 0), 0u) << line;
  EXPECT_NE(line.find(",command_yaw_rate_radps,q_left_hip_pitch_joint_rad,"), std::string::npos) << line;
  const int foot_columns = 10 * static_cast<int>(robot.config.feet.size());
  EXPECT_EQ(std::count(line.begin(), line.end(), ','), 13 + 2 * robot.num_actions() + foot_columns - 1) << line;
  EXPECT_NE(line.find(",q_" + trajectory.joint_names().back() + "_rad,tau_" + trajectory.joint_names().front() + "_nm,"), std::string::npos) << line;
  EXPECT_NE(line.find(",tau_" + trajectory.joint_names().back() + "_nm," + robot.config.feet[0] + "_sole_x_m,"), std::string::npos) << line;
  const std::string& last_foot = robot.config.feet.back();
  EXPECT_TRUE(line.ends_with("," + last_foot + "_force_z_n," + last_foot + "_pitch_rad," + last_foot + "_roll_rad")) << line;
  std::size_t n = 0;
  while (std::getline(csv, line)) {
    last = line;
    ++n;
  }
  EXPECT_EQ(n, rows.size());
  const std::size_t comma = last.find(',');
  EXPECT_NEAR(std::stod(last.substr(comma + 1)), rows.back().base_W.x(), 1e-6);
  EXPECT_EQ(std::count(last.begin(), last.end(), ','), 13 + 2 * robot.num_actions() + foot_columns - 1) << last;
  EXPECT_NEAR(std::stod(last.substr(last.rfind(',') + 1)), rows.back().sole_roll_rad.back(), 1e-6);
}

// The soles and their clearance over the terrain below: on the flat run-up before the first
// step of a stairs tile the ground is the spawn's surface height (TerrainMetadata::start.z), so
// each clearance must equal the sole's height over it; at the start both feet stand on it.
TEST(TrajectoryRecorder, SoleClearanceIsTheHeightOverTheGroundBelow) {
  Protocol p = one_flat_episode();
  p.terrains = {"stairs"};
  EnvConfig env;
  const auto shared = make_env_runner_shared(p, env);
  EnvEpisodeRunner runner(shared, 0);
  const EpisodeSpec spec = plan_episodes(p).front();
  TrajectoryRecorder trajectory;
  runner.run_observed(spec, trajectory.observer());
  const RobotAsset robot = load_robot(default_robot_yaml());
  ASSERT_EQ(trajectory.foot_names(), robot.config.feet);
  ASSERT_EQ(robot.config.feet.size(), 2u);
  const TerrainTile& tile = shared->tile_for(spec.key);
  const StartPose start = tile.mesh->meta.start;
  const auto& rows = trajectory.rows();
  ASSERT_GT(rows.size(), 10u);
  int on_run_up = 0, lifted = 0, loaded = 0;
  for (const TrajectoryRow& r : rows) {
    ASSERT_EQ(r.sole_W.size(), 2u);
    ASSERT_EQ(r.sole_clearance_m.size(), 2u);
    ASSERT_EQ(r.foot_contact.size(), 2u);
    ASSERT_EQ(r.contact_force_W.size(), 2u);
    for (std::size_t f = 0; f < 2; ++f) {
      const Eigen::Vector3d& sole = r.sole_W[f];
      if (std::abs(sole.x() - start.x) > 0.8 || std::abs(sole.y() - start.y) > 0.5) continue;
      ++on_run_up;
      ASSERT_NEAR(r.sole_clearance_m[f], sole.z() - start.z, 1e-4) << "t = " << r.time_s << ", foot " << f;
      lifted += r.sole_clearance_m[f] > 0.01;
      // level ground pushes up, and only on a foot that touches it: far from feet_stumble's
      // ratio of 2 (measured: 20 % of |F_z| sideways in the spawn's first step, where the soles'
      // edges meet the ground first, 5 % in the next, then mostly under 1 %)
      const Eigen::Vector3d& force = r.contact_force_W[f];
      if (!r.foot_contact[f]) {
        EXPECT_EQ(force.norm(), 0.0) << "t = " << r.time_s << ", foot " << f;
      } else {
        EXPECT_GE(force.z(), 0.0) << "t = " << r.time_s << ", foot " << f;
        EXPECT_LE(force.head<2>().norm(), 0.25 * force.z() + 1e-6) << "t = " << r.time_s << ", foot " << f;
        loaded += force.z() > 100.0;
      }
    }
  }
  EXPECT_GT(on_run_up, 20);
  EXPECT_GT(lifted, 0) << "the untrained network lifts a foot at some step";
  EXPECT_GT(loaded, 10) << "the feet carry the robot (N)";
  // standing at the start: soles on the ground (within contact penetration), beside the base
  for (std::size_t f = 0; f < 2; ++f) {
    EXPECT_NEAR(rows.front().sole_clearance_m[f], 0.0, 0.01) << "foot " << f;
    EXPECT_NEAR(rows.front().sole_W[f].x(), rows.front().base_W.x(), 0.2) << "foot " << f;
  }
  EXPECT_GT(rows.front().sole_W[0].y(), rows.front().sole_W[1].y()) << "left foot on the left (+y)";
}

}  // namespace
}  // namespace unipoint
