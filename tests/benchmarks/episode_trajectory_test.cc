#include "benchmarks/episode_trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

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

TEST(TrajectoryRecorder, ARowPerStepThatEndsWhereTheEpisodeRecordSays) {
  const Protocol p = one_flat_episode();
  EnvConfig env;
  EnvEpisodeRunner runner(make_env_runner_shared(p, env), 0);
  const EpisodeSpec spec = plan_episodes(p).front();
  TrajectoryRecorder trajectory;
  const EpisodeRecord rec = runner.run_observed(spec, trajectory.observer());
  const auto& rows = trajectory.rows();
  // the state of each action, then the last state: steps + 1 rows, 20 ms apart
  const double dt = env.control_dt_s();
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(std::lround(rec.duration_s / dt)) + 1);
  for (std::size_t i = 0; i < rows.size(); ++i) ASSERT_NEAR(rows[i].time_s, i * dt, 1e-9) << i;
  // the record's distance is the progress along +x from the first row to the last
  EXPECT_NEAR(rows.back().base_W.x() - rows.front().base_W.x(), rec.distance_m, 1e-9);
  EXPECT_GT(rows.front().base_W.z(), 0.5) << "standing at the start";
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
  // the same episode again: the same path, bit for bit
  TrajectoryRecorder again;
  runner.run_observed(spec, again.observer());
  EXPECT_EQ(again.csv(), trajectory.csv());
  // the CSV: a header and a row per state; the last row's x reads back
  std::istringstream csv(trajectory.csv());
  std::string line, last;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("time_s,x_m,y_m,z_m,yaw_rad,", 0), 0u) << line;
  EXPECT_NE(line.find(",command_yaw_rate_radps,q_left_hip_pitch_joint_rad,"), std::string::npos) << line;
  EXPECT_EQ(std::count(line.begin(), line.end(), ','), 11 + robot.num_actions() - 1) << line;
  std::size_t n = 0;
  while (std::getline(csv, line)) {
    last = line;
    ++n;
  }
  EXPECT_EQ(n, rows.size());
  const std::size_t comma = last.find(',');
  EXPECT_NEAR(std::stod(last.substr(comma + 1)), rows.back().base_W.x(), 1e-6);
  EXPECT_EQ(std::count(last.begin(), last.end(), ','), 11 + robot.num_actions() - 1) << last;
  EXPECT_NEAR(std::stod(last.substr(last.rfind(',') + 1)), rows.back().joint_q_rad(robot.num_actions() - 1), 1e-6);
}

}  // namespace
}  // namespace unipoint
