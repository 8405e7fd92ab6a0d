#pragma once
// The path of one evaluation episode, a row per control step: the base pose and velocity in the
// world frame, the command the policy acted on and the angle of every driven joint. `unipoint
// render --trajectory FILE.csv` writes it; it is how a walk that goes nowhere is told apart from
// one that goes round in circles (the benchmark's distance is the progress along the track's +x
// alone), and which joints a policy swings (session 9 found its start kick in the waist).

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "benchmarks/env_runner.h"

namespace unipoint {

struct TrajectoryRow {
  double time_s = 0;
  Eigen::Vector3d base_W = Eigen::Vector3d::Zero();      // base origin (m)
  double yaw_rad = 0;                                     // base yaw about world z
  Eigen::Vector3d velocity_W = Eigen::Vector3d::Zero();  // base origin velocity (m/s)
  double yaw_rate_radps = 0;                              // world z angular velocity
  Eigen::Vector3d command = Eigen::Vector3d::Zero();     // v_x, v_y (heading frame), yaw rate
  Eigen::VectorXd joint_q_rad;                            // driven joints, in action order
};

class TrajectoryRecorder {
 public:
  // An observer for EnvEpisodeRunner::run_observed: one row at each call, i.e. the state each
  // action was chosen in and, last, the state the episode ended in.
  EpisodeObserver observer();
  const std::vector<TrajectoryRow>& rows() const { return rows_; }
  // The driven joints' names, in action order (from the robot of the recorded episode).
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  // "time_s,x_m,y_m,z_m,yaw_rad,vx_mps,vy_mps,yaw_rate_radps,command_vx_mps,command_vy_mps,
  // command_yaw_rate_radps", then "q_<joint>_rad" per driven joint; a row per step with 6
  // decimals.
  std::string csv() const;
  // csv(), written atomically.
  void write_csv(const std::filesystem::path& path) const;

 private:
  std::vector<TrajectoryRow> rows_;
  std::vector<std::string> joint_names_;
};

}  // namespace unipoint
