#pragma once
// One locomotion environment: a Bullet world with the robot on one terrain tile, stepped at
// 50 Hz with physics substeps, producing the paper's observations, reward terms and terminations.
//
// Every episode is built afresh (a new Bullet world, the robot rebuilt with its randomized masses)
// and every random draw comes from streams keyed by (run seed, environment, episode), so an
// episode's trajectory depends only on its seeds — not on what the environment ran before, nor on
// which thread runs it.

#include <Eigen/Core>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "core/random_stream.h"
#include "engine/action_delay.h"
#include "engine/env_config.h"
#include "engine/observation.h"
#include "engine/rewards.h"
#include "engine/robot_state.h"
#include "engine/termination.h"
#include "robots/robot.h"
#include "terrains/terrain_grid.h"

namespace unipoint {

class PhysicsWorld;
class SelfOcclusionScene;
class SimRobot;

struct StepResult {
  RewardBreakdown reward;
  Termination termination = Termination::kNone;
  bool done() const { return termination != Termination::kNone; }
};

// Sums over an episode, for logs and the benchmark's episode records.
struct EpisodeStats {
  int steps = 0;
  std::array<double, kNumRewardTerms> reward_sum{};  // weighted, per term
  double reward_total = 0.0;
  double velocity_error_sum = 0.0;  // |v_xy - v*_xy| per step
  int illegal_contact_steps = 0;
  double start_x = 0.0;
  bool crossed_goal = false;
  double goal_time_s = -1.0;
};

class Env {
 public:
  Env(std::shared_ptr<const RobotAsset> robot, const EnvConfig& config, std::uint64_t run_seed,
      int env_index);
  ~Env();
  Env(const Env&) = delete;
  Env& operator=(const Env&) = delete;

  // Starts episode `episode` on `tile`. `command` (v_x, v_y, yaw rate) fixes the command;
  // nullopt samples it from the configured ranges. Either way the yaw rate may be replaced
  // every step by the heading hold (config.commands: heading_hold_in_evaluation for a fixed
  // command, heading_hold_fraction for drawn ones).
  void reset(const TerrainTile& tile, std::uint64_t episode,
             std::optional<Eigen::Vector3d> command = std::nullopt);
  // One control step. `action` has 23 entries (policy units); non-finite actions are the
  // caller's to catch (the harness records them as a policy fault before calling).
  StepResult step(const Eigen::VectorXd& action);

  // Writes this environment's row `row` of every field in `fields` (allocated by the caller).
  void write_observation(ObsFieldMask fields, int row, Observation* obs) const;

  const RobotState& state() const { return state_; }
  const EpisodeStats& stats() const { return stats_; }
  const TerrainMesh& terrain() const { return *tile_.mesh; }
  // The tile's ray-cast scene (every Env has one: its terrain scans cast into it).
  const RayScene& terrain_scene() const { return *tile_.embree; }
  const RobotAsset& robot() const { return *robot_; }
  const EnvConfig& config() const { return config_; }
  Eigen::Vector3d command() const { return command_; }
  int env_index() const { return env_index_; }
  // Distance walked along the track's +x since the episode start (m).
  double progress_m() const { return state_.X_WB.translation().x() - stats_.start_x; }
  // The action delay of this episode, in physics substeps.
  int action_delay_substeps() const { return delay_.delay_substeps(); }
  // The sensors (null unless config.simulate_sensors).
  const SensorRig* sensors() const { return rig_.get(); }
  // Test-time degradation for the following episodes (the benchmark's conditions).
  void set_degradation(const DegradationConfig& d);
  // What the sensors make for the following episodes (SensorRigConfig::points, ::images): off
  // for a policy that reads no tokens, no images.
  void set_sensor_outputs(bool points, bool images);

 private:
  void physics_substep();
  void sample_command();
  // the yaw-rate command of a heading-holding episode, from the current base yaw
  void update_heading_hold();
  void capture_state();
  void compute_proprio_frame(Eigen::VectorXf* frame);
  RewardInputs reward_inputs(const Eigen::VectorXd& action) const;

  std::shared_ptr<const RobotAsset> robot_;
  EnvConfig config_;
  std::uint64_t run_seed_;
  int env_index_;

  // per episode
  std::uint64_t episode_ = 0;
  TerrainTile tile_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<class btCollisionObject> terrain_object_;
  std::unique_ptr<SimRobot> sim_;
  RandomizationSample randomization_;
  ActuatorScales actuator_scales_;
  ActionDelayBuffer delay_;
  RandomEngine obs_rng_;
  RandomEngine command_rng_;
  Eigen::Vector3d command_ = Eigen::Vector3d::Zero();
  bool command_fixed_ = false;
  bool heading_hold_ = false;  // this command's yaw rate holds the track heading
  // the base's world-z yaw rate at the last control steps (rewards.yaw_rate_window_s), a ring
  std::vector<double> yaw_rate_window_;
  std::size_t yaw_rate_next_ = 0;
  int obs_delay_substeps_ = 0;
  long substep_ = 0;

  RobotState state_;
  RobotState delayed_state_;  // the state one substep before the end of the control step
  std::vector<Eigen::Vector3d> prev_sole_velocity_W_;  // at the end of the previous control step
  std::vector<Eigen::Vector3d> prev_sole_W_;  // sole positions before the substep (scratch)
  Eigen::VectorXd q_min_, q_max_;             // driven joints' position limits (rad)
  // action indices of the left then right hip pitch, knee, ankle pitch (gait_joint_reference);
  // empty when the robot lacks one of them
  std::vector<int> leg_pitch_actions_;
  // action indices of the joints that rewards.joint_deviation_joints names, ascending, and the
  // scale of each (its first matching pattern's)
  std::vector<int> deviation_actions_;
  Eigen::VectorXd deviation_scales_;
  std::vector<double> contact_force_sum_;
  std::vector<Eigen::Vector3d> contact_force_vector_sum_;  // per foot, on the foot, world frame
  Eigen::VectorXd last_unclipped_tau_;
  Eigen::VectorXd action_, prev_action_, prev_prev_action_;
  std::vector<Eigen::VectorXf> proprio_history_;  // kProprioHistory frames, oldest first
  double illegal_contact_s_ = 0.0;
  EpisodeStats stats_;

  std::unique_ptr<SensorRig> rig_;
  std::unique_ptr<SelfOcclusionScene> occlusion_;  // terrain + links (config.sensors.self_occlusion)
  std::array<std::size_t, 3> occlusion_view_{};    // its view of the LiDAR, front, rear camera
  int lidar_link_ = -1, front_link_ = -1, rear_link_ = -1;  // URDF links of the sensor mounts
  BoxB torso_B_;

  // sole frames of the feet in their bodies (lowest box collider's bottom face centre)
  std::vector<Eigen::Isometry3d> X_body_sole_;
  // scratch for the scans
  mutable std::vector<Eigen::Vector3d> scan_points_;
  mutable std::vector<Ray> scan_rays_;
  mutable std::vector<RayHit> scan_hits_;
};

}  // namespace unipoint
