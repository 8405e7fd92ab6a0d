#pragma once
// The path of one evaluation episode, a row per control step: the base pose and velocity in the
// world frame, the command the policy acted on and the angle of every driven joint. `unipoint
// render --trajectory FILE.csv` writes it; it is how a walk that goes nowhere is told apart from
// one that goes round in circles (the benchmark's distance is the progress along the track's +x
// alone), which joints a policy swings (session 9 found its start kick in the waist), and how
// high it lifts its feet over the terrain under them (session 20's clearance test) and which way
// the terrain pushes them (session 21: toes against a riser).

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "benchmarks/env_runner.h"

namespace unipoint {

struct TrajectoryRow {
  double time_s = 0;
  Eigen::Vector3d base_W = Eigen::Vector3d::Zero();      // base origin (m)
  // base orientation as z-y-x angles, R_WB = Rz(yaw) Ry(pitch) Rx(roll): yaw about world z;
  // pitch positive nose down (a forward lean), roll positive left side up (rad)
  double yaw_rad = 0;
  double pitch_rad = 0;
  double roll_rad = 0;
  Eigen::Vector3d velocity_W = Eigen::Vector3d::Zero();  // base origin velocity (m/s)
  double yaw_rate_radps = 0;                              // world z angular velocity
  Eigen::Vector3d command = Eigen::Vector3d::Zero();     // v_x, v_y (heading frame), yaw rate
  Eigen::VectorXd joint_q_rad;                            // driven joints, in action order
  // the driven joints' PD torques after the actuator's torque-speed limit, in the control step's
  // last physics substep (N m; RobotState::tau_driven), action order: how near each joint works
  // to its peak torque (robots/dr02's actuators)
  Eigen::VectorXd joint_tau_nm;
  // per foot, robot.yaml's feet order:
  std::vector<Eigen::Vector3d> sole_W;     // sole centre (m)
  // height of the sole centre over the terrain straight below it (m): a ray cast down into the
  // tile's mesh from kSoleClearanceRayLift_m above the sole, so a sole pressed a few mm into the
  // ground reads a small negative value; NaN where the ray finds no terrain (over a pit's void)
  std::vector<double> sole_clearance_m;
  std::vector<char> foot_contact;          // touched the terrain during the control step
  // the terrain's normal forces on the foot, mean over the control step (N; FootState's
  // contact_force_W): vertical on level ground, horizontal against a riser (feet_stumble)
  std::vector<Eigen::Vector3d> contact_force_W;
  // the sole frame's pitch and roll, z-y-x angles as the base's (rad): pitch positive toe down,
  // so a foot put down heel first, or left heel-low across a step's edge, reads negative; on a
  // step's corner the contact pushes along the sole's normal, backward under a toe-up sole
  std::vector<double> sole_pitch_rad, sole_roll_rad;
};

class TrajectoryRecorder {
 public:
  // How far above the sole the clearance ray starts (m): deeper than any contact penetration,
  // lower than a step's riser, so it cannot start inside the terrain nor above an overhang.
  static constexpr double kSoleClearanceRayLift_m = 0.05;

  TrajectoryRecorder() = default;
  // not copyable: observer() hands out `this`
  TrajectoryRecorder(const TrajectoryRecorder&) = delete;
  TrajectoryRecorder& operator=(const TrajectoryRecorder&) = delete;

  // An observer for EnvEpisodeRunner::run_observed: one row at each call, i.e. the state each
  // action was chosen in and, last, the state the episode ended in.
  EpisodeObserver observer();
  const std::vector<TrajectoryRow>& rows() const { return rows_; }
  // The driven joints' names, in action order (from the robot of the recorded episode).
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  // The feet's link names, robot.yaml's order.
  const std::vector<std::string>& foot_names() const { return foot_names_; }
  // "time_s,x_m,y_m,z_m,yaw_rad,pitch_rad,roll_rad,vx_mps,vy_mps,yaw_rate_radps,command_vx_mps,command_vy_mps,
  // command_yaw_rate_radps", then "q_<joint>_rad" per driven joint, then "tau_<joint>_nm" per
  // driven joint, then per foot
  // "<foot>_sole_x_m,<foot>_sole_y_m,<foot>_sole_z_m,<foot>_clearance_m,<foot>_contact,
  // <foot>_force_x_n,<foot>_force_y_n,<foot>_force_z_n,<foot>_pitch_rad,<foot>_roll_rad"; a row
  // per step with 6 decimals (contact
  // 0 or 1, a clearance without terrain below "nan").
  std::string csv() const;
  // csv(), written atomically.
  void write_csv(const std::filesystem::path& path) const;

 private:
  std::vector<TrajectoryRow> rows_;
  std::vector<std::string> joint_names_;
  std::vector<std::string> foot_names_;
};

}  // namespace unipoint
