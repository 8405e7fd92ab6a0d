#include "engine/env.h"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <stdexcept>

#include "engine/internal_edge_contacts.h"
#include "engine/self_occlusion_scene.h"
#include "engine/terrain_plane.h"
#include "robots/physics_world.h"
#include "sensors/height_map_degradation.h"
#include "sensors/height_scan.h"

namespace unipoint {
namespace {

// how high above the base the scan rays start, and how far below they search (m)
constexpr double kScanTop_m = 1.0;
constexpr double kScanDrop_m = 4.0;
// a manifold point closer than this counts as contact (Bullet keeps points up to its margin)
constexpr double kContactDistance_m = 1e-3;

double yaw_of(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace

double RobotState::yaw() const { return yaw_of(X_WB.linear()); }

Env::Env(std::shared_ptr<const RobotAsset> robot, const EnvConfig& config, std::uint64_t run_seed,
         int env_index)
    : robot_(std::move(robot)), config_(config), run_seed_(run_seed), env_index_(env_index) {
  if (!robot_) throw std::invalid_argument("Env: no robot");
  const RobotModel& m = *robot_->model;
  // sole frame of each foot: the bottom face centre of the foot body's lowest box collider
  for (int body : robot_->foot_bodies) {
    const BodyInfo& b = m.bodies().at(static_cast<std::size_t>(body));
    const Shape* lowest = nullptr;
    double lowest_z = INFINITY;
    for (const Shape& s : b.collisions) {
      if (s.kind != Shape::Kind::kBox) continue;
      const double z = s.X_LS.translation().z() - 0.5 * s.box_size.z();
      if (z < lowest_z) {
        lowest_z = z;
        lowest = &s;
      }
    }
    if (!lowest) {
      throw std::runtime_error("Env: foot body '" + b.name + "' has no box collider for its sole");
    }
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = lowest->X_LS.translation() - Eigen::Vector3d(0, 0, 0.5 * lowest->box_size.z());
    X_body_sole_.push_back(X);
  }
  // joint limits of the driven joints, for the action targets
  q_min_.resize(robot_->num_actions());
  q_max_.resize(robot_->num_actions());
  for (int i = 0; i < robot_->num_actions(); ++i) {
    const JointInfo& j = m.dof_joint(robot_->driven_dofs[static_cast<std::size_t>(i)]);
    q_min_(i) = j.lower;
    q_max_(i) = j.upper;
  }
  // the sagittal leg joints of the swing reference, by the names of robots/dr02/robot.yaml
  for (const char* name : {"left_hip_pitch_joint", "left_knee_joint", "left_ankle_pitch_joint",
                           "right_hip_pitch_joint", "right_knee_joint", "right_ankle_pitch_joint"}) {
    for (int i = 0; i < robot_->num_actions(); ++i)
      if (m.dof_joint(robot_->driven_dofs[static_cast<std::size_t>(i)]).name == name) leg_pitch_actions_.push_back(i);
  }
  if (leg_pitch_actions_.size() != 6) {
    if (config_.rewards.weight[static_cast<std::size_t>(RewardTerm::kGaitJointReference)] != 0.0)
      throw std::runtime_error(robot_->config.source.string() +
                               ": rewards.weights.gait_joint_reference needs driven joints named "
                               "{left,right}_{hip_pitch,knee,ankle_pitch}_joint");
    leg_pitch_actions_.clear();
  }
  // the joints of the joint-deviation penalty, each pattern matched against whole joint names
  const RewardParams& rp = config_.rewards;
  if (!rp.joint_deviation_scales.empty() && rp.joint_deviation_scales.size() != rp.joint_deviation_joints.size())
    throw std::invalid_argument("Env: rewards.joint_deviation_scales needs one scale per joint_deviation_joints pattern");
  std::vector<double> scale_of_action(static_cast<std::size_t>(robot_->num_actions()), -1.0);
  for (std::size_t k = 0; k < rp.joint_deviation_joints.size(); ++k) {
    const std::string& pattern = rp.joint_deviation_joints[k];
    const std::regex re(pattern, std::regex::ECMAScript);
    bool matched = false;
    for (int i = 0; i < robot_->num_actions(); ++i) {
      if (!std::regex_match(m.dof_joint(robot_->driven_dofs[static_cast<std::size_t>(i)]).name, re)) continue;
      matched = true;
      double& scale = scale_of_action[static_cast<std::size_t>(i)];
      if (scale < 0) scale = rp.joint_deviation_scales.empty() ? 1.0 : rp.joint_deviation_scales[k];  // the first pattern's
    }
    if (!matched)
      throw std::runtime_error("rewards.joint_deviation_joints: '" + pattern + "' matches no driven joint of " +
                               robot_->config.source.string());
  }
  std::vector<double> scales;
  for (int i = 0; i < robot_->num_actions(); ++i) {
    const double scale = scale_of_action[static_cast<std::size_t>(i)];
    if (scale < 0) continue;
    deviation_actions_.push_back(i);
    scales.push_back(scale);
  }
  deviation_scales_ = Eigen::Map<const Eigen::VectorXd>(scales.data(), static_cast<Eigen::Index>(scales.size()));
  if (config_.simulate_sensors) {
    const auto link_of = [&](const std::string& name) {
      const auto& frames = robot_->config.sensor_frames;
      for (std::size_t i = 0; i < frames.size(); ++i) {
        if (frames[i] == name) return robot_->sensor_frame_links[i];
      }
      throw std::runtime_error(robot_->config.source.string() + ": sensor_frames: expected a '" +
                               name + "' frame for the simulated sensors");
    };
    lidar_link_ = link_of("jt128");
    front_link_ = link_of("d435i_front");
    rear_link_ = link_of("d435i_rear");
    torso_B_ = BoxB{robot_->config.torso_box_min_B.cast<float>(),
                    robot_->config.torso_box_max_B.cast<float>()};
    rig_ = std::make_unique<SensorRig>(config_.sensors);
    if (config_.sensors.self_occlusion) {
      // one view per body that carries a sensor, which leaves that body out (see the class)
      std::vector<int> mounts;
      const int links[3] = {lidar_link_, front_link_, rear_link_};
      for (int s = 0; s < 3; ++s) {
        const int body = m.links().at(static_cast<std::size_t>(links[s])).body;
        const auto it = std::find(mounts.begin(), mounts.end(), body);
        occlusion_view_[static_cast<std::size_t>(s)] = static_cast<std::size_t>(it - mounts.begin());
        if (it == mounts.end()) mounts.push_back(body);
      }
      occlusion_ = std::make_unique<SelfOcclusionScene>(robot_->model, mounts);
    }
  }
}

void Env::set_degradation(const DegradationConfig& d) {
  config_.sensors.degradation = d;
  if (rig_) rig_->set_degradation(d);
}

void Env::set_sensor_outputs(bool points, bool images) {
  config_.sensors.points = points;
  config_.sensors.images = images;
  if (rig_) rig_->set_outputs(points, images);
}

Env::~Env() {
  if (world_) {
    sim_.reset();
    if (terrain_object_) world_->world()->removeCollisionObject(terrain_object_.get());
  }
}

void Env::reset(const TerrainTile& tile, std::uint64_t episode,
                std::optional<Eigen::Vector3d> command) {
  if (!tile.mesh || !tile.bullet || !tile.embree) {
    throw std::invalid_argument("Env::reset: the tile needs its mesh, Bullet shape and Embree scene");
  }
  // tear down the previous episode's world completely (see the file comment)
  if (world_) {
    sim_.reset();
    if (terrain_object_) world_->world()->removeCollisionObject(terrain_object_.get());
    terrain_object_.reset();
    world_.reset();
  }
  tile_ = tile;
  episode_ = episode;
  const RobotAsset& a = *robot_;
  const int na = a.num_actions();
  const int nbodies = static_cast<int>(a.model->bodies().size());

  auto dr_rng = make_stream(run_seed_, static_cast<std::uint64_t>(env_index_), episode,
                            StreamPurpose::kDomainRandomization);
  auto delay_rng = make_stream(run_seed_, static_cast<std::uint64_t>(env_index_), episode,
                               StreamPurpose::kActionDelay);
  command_rng_ = make_stream(run_seed_, static_cast<std::uint64_t>(env_index_), episode,
                             StreamPurpose::kCommand);
  obs_rng_ = make_stream(run_seed_, static_cast<std::uint64_t>(env_index_), episode,
                         StreamPurpose::kObservationNoise);

  randomization_ = config_.domain_randomization
                       ? draw_randomization(config_.randomization, na, nbodies, dr_rng)
                       : nominal_sample(na, nbodies, 1.0);
  actuator_scales_.kp = randomization_.kp_scale;
  actuator_scales_.kd = randomization_.kd_scale;
  actuator_scales_.strength = randomization_.motor_strength;

  // the world, the tile and the robot standing at the tile's start
  PhysicsSettings ps;
  ps.dt = config_.physics_dt_s;
  ps.solver_iterations = config_.solver_iterations;
  world_ = std::make_unique<PhysicsWorld>(ps);
  terrain_object_ = std::make_unique<btCollisionObject>();
  terrain_object_->setCollisionShape(tile.bullet->shape());
  terrain_object_->setFriction(1.0);  // Bullet multiplies frictions: the robot's carries the draw
  terrain_object_->setRestitution(0.0);
  if (config_.smooth_internal_edges) smooth_internal_edge_contacts(terrain_object_.get());
  world_->world()->addCollisionObject(terrain_object_.get(), btBroadphaseProxy::StaticFilter,
                                      btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  const StartPose& start = tile.mesh->meta.start;
  BuildOptions bo = standing_build_options(a, config_.physics_dt_s,
                                           config_.domain_randomization ? &randomization_ : nullptr,
                                           start.z);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(start.x, start.y, bo.X_WB.translation().z());
  X_WB.linear() = Eigen::AngleAxisd(start.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  bo.X_WB = X_WB;
  sim_ = std::make_unique<SimRobot>(a.model, world_->world(), bo);
  sim_->set_friction(randomization_.friction);

  // delays
  const int max_delay =
      static_cast<int>(std::floor(config_.max_action_delay_s / config_.physics_dt_s + 1e-9));
  const int delay = config_.domain_randomization
                        ? static_cast<int>(uniform_index(delay_rng, static_cast<std::uint64_t>(max_delay) + 1))
                        : 0;
  delay_.reset(delay, a.default_action_q);
  obs_delay_substeps_ =
      config_.obs_noise.enabled
          ? static_cast<int>(uniform_index(obs_rng_, static_cast<std::uint64_t>(config_.obs_noise.max_delay_substeps) + 1))
          : 0;

  // command: fixed by the caller (evaluation) or drawn, and then redrawn every
  // resample_interval_s when that is set
  command_fixed_ = command.has_value();
  if (command) {
    command_ = *command;
    heading_hold_ = config_.commands.heading_hold_in_evaluation;
  } else {
    sample_command();
  }

  // bookkeeping
  substep_ = 0;
  illegal_contact_s_ = 0.0;
  action_ = prev_action_ = prev_prev_action_ = Eigen::VectorXd::Zero(na);
  last_unclipped_tau_ = Eigen::VectorXd::Zero(na);
  contact_force_sum_.assign(a.foot_bodies.size(), 0.0);
  contact_force_vector_sum_.assign(a.foot_bodies.size(), Eigen::Vector3d::Zero());
  state_ = RobotState{};
  state_.body_contact.assign(static_cast<std::size_t>(nbodies), 0);
  state_.feet.assign(a.foot_bodies.size(), FootState{});
  state_.tau_driven = Eigen::VectorXd::Zero(na);
  capture_state();
  prev_sole_velocity_W_.assign(a.foot_bodies.size(), Eigen::Vector3d::Zero());
  yaw_rate_window_.clear();
  yaw_rate_next_ = 0;
  delayed_state_ = state_;
  stats_ = EpisodeStats{};
  stats_.start_x = state_.X_WB.translation().x();

  Eigen::VectorXf frame;
  compute_proprio_frame(&frame);
  proprio_history_.assign(kProprioHistory, frame);
  if (rig_) rig_->reset(run_seed_, static_cast<std::uint64_t>(env_index_), episode);
  if (occlusion_) occlusion_->set_terrain(tile.embree);
  update_heading_hold();
}

void Env::sample_command() {
  const CommandRanges& cr = config_.commands;
  command_ = Eigen::Vector3d(uniform(command_rng_, cr.vx_mps.lo, cr.vx_mps.hi),
                             uniform(command_rng_, cr.vy_mps.lo, cr.vy_mps.hi),
                             uniform(command_rng_, cr.yaw_rate_radps.lo, cr.yaw_rate_radps.hi));
  // drawn only when some share holds the heading, so the paper's recipe keeps its streams
  heading_hold_ = cr.heading_hold_fraction > 0.0 &&
                  uniform(command_rng_, 0.0, 1.0) < cr.heading_hold_fraction;
}

void Env::update_heading_hold() {
  if (!heading_hold_) return;
  const CommandRanges& cr = config_.commands;
  // the track's +x axis, along which progress is measured (a backward track is walked facing +x)
  const double error_rad = std::remainder(-state_.yaw(), 2.0 * M_PI);
  command_.z() = std::clamp(cr.heading_gain_per_s * error_rad, cr.yaw_rate_radps.lo,
                            cr.yaw_rate_radps.hi);
}

void Env::capture_state() {
  const RobotAsset& a = *robot_;
  state_.X_WB = sim_->base_pose();
  state_.v_WB_W = sim_->base_linear_velocity_W();
  state_.w_WB_W = sim_->base_angular_velocity_W();
  state_.q = sim_->joint_positions();
  state_.qd = sim_->joint_velocities();
  state_.X_W_bodies = sim_->body_poses();
  for (std::size_t f = 0; f < a.foot_bodies.size(); ++f) {
    state_.feet[f].X_WF =
        state_.X_W_bodies[static_cast<std::size_t>(a.foot_bodies[f])] * X_body_sole_[f];
  }
}

void Env::physics_substep() {
  const RobotAsset& a = *robot_;
  const Eigen::VectorXd& targets = delay_.at(substep_);
  // the PD torque before the envelope, for the torque-limit count of the reward
  for (int i = 0; i < a.num_actions(); ++i) {
    const int dof = a.driven_dofs[static_cast<std::size_t>(i)];
    last_unclipped_tau_(i) =
        actuator_scales_.kp(i) * a.actuators.kp(i) * (targets(i) - sim_->joint_position(dof)) -
        actuator_scales_.kd(i) * a.actuators.kd(i) * sim_->joint_velocity(dof);
  }
  state_.tau_driven = apply_pd(a, actuator_scales_, targets, sim_.get());
  world_->step();
  ++substep_;

  // contacts of robot bodies with the terrain during this substep
  btDispatcher* dispatcher = world_->world()->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* man = dispatcher->getManifoldByIndexInternal(m);
    const btCollisionObject* o0 = man->getBody0();
    const btCollisionObject* o1 = man->getBody1();
    const bool terrain0 = o0 == terrain_object_.get(), terrain1 = o1 == terrain_object_.get();
    if (terrain0 == terrain1) continue;  // self-contact, or nothing of ours
    const int body = sim_->body_of(terrain0 ? o1 : o0);
    if (body < 0) continue;
    // the forces are summed for the feet only; every other body needs only whether it touches
    const auto foot_it = std::find(a.foot_bodies.begin(), a.foot_bodies.end(), body);
    const bool is_foot = foot_it != a.foot_bodies.end();
    double impulse = 0.0;
    // Bullet's normal points from body B to body A, so the impulse on A is +normal x impulse
    Eigen::Vector3d impulse_on_robot_W = Eigen::Vector3d::Zero();
    const double toward_robot = terrain1 ? 1.0 : -1.0;
    bool touching = false;
    for (int p = 0; p < man->getNumContacts(); ++p) {
      const btManifoldPoint& pt = man->getContactPoint(p);
      if (pt.getDistance() > kContactDistance_m) continue;
      touching = true;
      if (!is_foot) break;
      impulse += pt.getAppliedImpulse();
      const btVector3& n = pt.m_normalWorldOnB;
      impulse_on_robot_W += toward_robot * pt.getAppliedImpulse() * Eigen::Vector3d(n.x(), n.y(), n.z());
    }
    if (!touching) continue;
    state_.body_contact[static_cast<std::size_t>(body)] = 1;
    if (is_foot) {
      const auto f = static_cast<std::size_t>(foot_it - a.foot_bodies.begin());
      contact_force_sum_[f] += impulse / config_.physics_dt_s;
      contact_force_vector_sum_[f] += impulse_on_robot_W / config_.physics_dt_s;
    }
  }

  // sole kinematics by finite differences over the substep (and the sensors, after capture)
  prev_sole_W_.resize(state_.feet.size());
  for (std::size_t f = 0; f < state_.feet.size(); ++f) prev_sole_W_[f] = state_.feet[f].X_WF.translation();
  capture_state();
  for (std::size_t f = 0; f < state_.feet.size(); ++f) {
    const Eigen::Vector3d v =
        (state_.feet[f].X_WF.translation() - prev_sole_W_[f]) / config_.physics_dt_s;
    state_.feet[f].velocity_W = v;
  }
  // a policy that reads neither points nor images (a blind one in a bench beside a perceptive
  // method) moves no occlusion view and casts nothing
  if (rig_ && (rig_->lidar_casts() || rig_->cameras_cast())) {
    const double t1 = static_cast<double>(substep_) * config_.physics_dt_s;
    const RobotModel& m = *robot_->model;
    // the robot's links where this substep left them, so the sensors see the robot in the way
    SensorScenes scenes{tile_.embree.get(), tile_.embree.get(), tile_.embree.get()};
    if (occlusion_) {
      // only the views that cast in this substep are moved and committed
      occlusion_->update(state_.X_W_bodies);
      if (rig_->lidar_casts()) scenes.lidar = &occlusion_->scene(occlusion_view_[0]);
      if (rig_->camera_frame_due(t1)) {
        scenes.front = &occlusion_->scene(occlusion_view_[1]);
        scenes.rear = &occlusion_->scene(occlusion_view_[2]);
      }
    }
    rig_->on_substep(t1 - config_.physics_dt_s, t1, scenes, state_.X_WB,
                     m.link_pose(state_.X_W_bodies, lidar_link_),
                     m.link_pose(state_.X_W_bodies, front_link_),
                     m.link_pose(state_.X_W_bodies, rear_link_));
  }
}

StepResult Env::step(const Eigen::VectorXd& action) {
  const RobotAsset& a = *robot_;
  if (action.size() != a.num_actions()) {
    throw std::invalid_argument("Env::step: expected " + std::to_string(a.num_actions()) +
                                " actions, got " + std::to_string(action.size()));
  }
  prev_prev_action_ = prev_action_;
  prev_action_ = action_;
  action_ = action;

  // targets of this control step enter the delay line at its first substep
  delay_.push(substep_, action_to_joint_targets(action, config_.action_clip, a.config.action_scale,
                                                a.default_action_q, q_min_, q_max_));
  std::fill(state_.body_contact.begin(), state_.body_contact.end(), 0);
  std::fill(contact_force_sum_.begin(), contact_force_sum_.end(), 0.0);
  std::fill(contact_force_vector_sum_.begin(), contact_force_vector_sum_.end(), Eigen::Vector3d::Zero());
  for (std::size_t f = 0; f < state_.feet.size(); ++f) {
    prev_sole_velocity_W_[f] = state_.feet[f].velocity_W;
  }
  for (int k = 0; k < config_.substeps; ++k) {
    physics_substep();
    if (k == config_.substeps - 2) delayed_state_ = state_;
  }
  if (config_.substeps == 1) delayed_state_ = state_;
  const double interval = config_.commands.resample_interval_s;
  if (!command_fixed_ && interval > 0 &&
      std::floor((state_.time_s + config_.control_dt_s()) / interval + 1e-9) >
          std::floor(state_.time_s / interval + 1e-9)) {
    sample_command();
  }
  state_.time_s += config_.control_dt_s();
  for (std::size_t f = 0; f < state_.feet.size(); ++f) {
    FootState& foot = state_.feet[f];
    foot.contact = state_.body_contact[static_cast<std::size_t>(a.foot_bodies[f])] != 0;
    // time in the current mode including this step, counted from the episode's first step
    foot.contact_time_s = foot.contact ? foot.contact_time_s + config_.control_dt_s() : 0.0;
    foot.air_time_s = foot.contact ? 0.0 : foot.air_time_s + config_.control_dt_s();
    foot.normal_force_n = contact_force_sum_[f] / config_.substeps;
    foot.contact_force_W = contact_force_vector_sum_[f] / config_.substeps;
    // The foot-impact reward's a_f is the sole's mean acceleration over the control step, the
    // rate at which every reward term is evaluated. A 5 ms second difference would resolve a rigid
    // landing into one substep (a foot stopping from 0.5 m/s reads 100 m/s^2, over the 60 m/s^2
    // threshold) and made impact ~70% of a flailing robot's reward in the first training run.
    foot.acceleration_mps2 = (foot.velocity_W - prev_sole_velocity_W_[f]).norm() / config_.control_dt_s();
  }

  if (rig_) rig_->end_control_step(torso_B_);

  // observation history
  Eigen::VectorXf frame;
  compute_proprio_frame(&frame);
  proprio_history_.erase(proprio_history_.begin());
  proprio_history_.push_back(frame);

  // rewards
  const auto window_steps = static_cast<std::size_t>(
      std::lround(config_.rewards.yaw_rate_window_s / config_.control_dt_s()));
  if (window_steps > 0) {
    if (yaw_rate_window_.size() < window_steps) {
      yaw_rate_window_.push_back(state_.w_WB_W.z());
    } else {
      yaw_rate_window_[yaw_rate_next_] = state_.w_WB_W.z();
    }
    yaw_rate_next_ = (yaw_rate_next_ + 1) % window_steps;
  }
  StepResult out;
  const RewardInputs in = reward_inputs(action);
  out.reward = compute_rewards(config_.rewards, in);

  // termination
  int illegal = 0;
  for (int b : a.illegal_contact_bodies) illegal += state_.body_contact[static_cast<std::size_t>(b)] != 0;
  illegal_contact_s_ = illegal > 0 ? illegal_contact_s_ + config_.control_dt_s() : 0.0;
  const Eigen::Vector3d base = state_.X_WB.translation();
  scan_heights_W(*tile_.embree, base, state_.yaw(), termination_plane_scan_grid(), kScanTop_m,
                 kScanDrop_m, &scan_points_, &scan_rays_, &scan_hits_);
  const TerrainPlane plane = fit_terrain_plane(scan_points_, tile_.mesh->meta.pit_floor_z.value_or(0.0));
  TerminationInputs ti;
  ti.state_finite = state_.q.allFinite() && state_.qd.allFinite() && base.allFinite() &&
                    state_.v_WB_W.allFinite() && state_.w_WB_W.allFinite();
  ti.kinetic_energy_j = ti.state_finite ? sim_->kinetic_energy() : NAN;
  ti.base_height_over_plane_m = base.z() - plane.height_at(base.x(), base.y());
  ti.illegal_contact_duration_s = illegal_contact_s_;
  ti.time_s = state_.time_s;
  ti.time_limit_s = tile_.mesh->meta.time_limit_s;
  const double goal_x = tile_.mesh->meta.goal_x;
  ti.crossed_goal = command_.x() >= 0 ? base.x() >= goal_x : base.x() <= goal_x;
  ti.end_at_goal = config_.end_at_goal;
  out.termination = check_termination(config_.termination, ti);
  // leaving the track sideways is a fall (off the beam, off the platform's side)
  const TrackBounds& tb = tile_.mesh->meta.bounds;
  if (out.termination == Termination::kNone &&
      (base.y() < tb.y_min || base.y() > tb.y_max || base.x() < tb.x_min || base.x() > tb.x_max)) {
    out.termination = Termination::kFall;
  }

  // episode sums
  ++stats_.steps;
  for (int i = 0; i < kNumRewardTerms; ++i) {
    stats_.reward_sum[static_cast<std::size_t>(i)] += out.reward.weighted[static_cast<std::size_t>(i)];
  }
  stats_.reward_total += out.reward.total;
  stats_.velocity_error_sum += (in.base_velocity_W - in.command_velocity_W).head<2>().norm();
  stats_.illegal_contact_steps += illegal > 0;
  if (ti.crossed_goal && !stats_.crossed_goal) {
    stats_.crossed_goal = true;
    stats_.goal_time_s = state_.time_s;
  }
  // the next observation and this command's next reward see the yaw rate for the new heading
  update_heading_hold();
  return out;
}

RewardInputs Env::reward_inputs(const Eigen::VectorXd& action) const {
  const RobotAsset& a = *robot_;
  RewardInputs in;
  const Eigen::Vector3d base = state_.X_WB.translation();
  const double yaw = state_.yaw();
  scan_heights_W(*tile_.embree, base, yaw, reward_plane_scan_grid(), kScanTop_m, kScanDrop_m,
                 &scan_points_, &scan_rays_, &scan_hits_);
  const TerrainPlane plane = fit_terrain_plane(scan_points_, tile_.mesh->meta.start.z);
  in.base_velocity_W = state_.v_WB_W;
  in.base_yaw_rate_radps = state_.w_WB_W.z();
  if (!yaw_rate_window_.empty()) {
    double sum = 0;
    for (double w : yaw_rate_window_) sum += w;
    in.base_yaw_rate_radps = sum / static_cast<double>(yaw_rate_window_.size());
  }
  if (config_.rewards.slope_aligned_velocity) {
    in.command_velocity_W = slope_aligned_command_W(plane, yaw, command_.x(), command_.y());
  } else {
    in.command_velocity_W = Eigen::Vector3d(std::cos(yaw) * command_.x() - std::sin(yaw) * command_.y(),
                                            std::sin(yaw) * command_.x() + std::cos(yaw) * command_.y(), 0.0);
  }
  in.command_speed_mps = command_.head<2>().norm();
  in.command_yaw_rate_radps = command_.z();
  in.gravity_B = state_.projected_gravity_B();
  in.base_height_m = base.z() - plane.height_at(base.x(), base.y());

  const int na = a.num_actions();
  in.torque_normalized.resize(na);
  in.velocity_normalized.resize(na);
  int violations = 0;
  for (int i = 0; i < na; ++i) {
    const int dof = a.driven_dofs[static_cast<std::size_t>(i)];
    const TorqueSpeedCurve& c = a.actuators.curves[static_cast<std::size_t>(i)];
    const double qd = state_.qd(dof), q = state_.q(dof);
    in.torque_normalized(i) = state_.tau_driven(i) / c.peak_torque;
    in.velocity_normalized(i) = qd / c.max_speed;
    const JointInfo& j = a.model->dof_joint(dof);
    const double strength = actuator_scales_.strength(i);
    const bool pos = q < j.lower - 1e-3 || q > j.upper + 1e-3;
    const bool vel = std::abs(qd) > c.max_speed;
    const bool tau = std::abs(last_unclipped_tau_(i)) > strength * c.max_torque(last_unclipped_tau_(i), qd);
    violations += pos || vel || tau;
  }
  in.limit_violations = violations;
  in.action = action;
  in.prev_action = prev_action_;
  in.prev_prev_action = prev_prev_action_;

  const SoleScanConfig sole_cfg;
  for (const FootState& f : state_.feet) {
    FootRewardInputs fi;
    fi.stance = f.contact;
    fi.velocity_W = f.velocity_W;
    fi.acceleration_mps2 = f.acceleration_mps2;
    fi.contact_time_s = f.contact_time_s;
    fi.air_time_s = f.air_time_s;
    fi.contact_force_W = f.contact_force_W;
    if (f.contact && reads_sole_scan(config_.rewards)) {
      scan_sole(*tile_.embree, f.X_WF, sole_cfg, &fi.sole_deviation_m, &scan_rays_, &scan_hits_);
    }
    in.feet.push_back(std::move(fi));
  }
  int illegal = 0;
  for (int b : a.illegal_contact_bodies) illegal += state_.body_contact[static_cast<std::size_t>(b)] != 0;
  in.illegal_contact_bodies = illegal;
  const std::string& type = tile_.mesh->meta.type;
  in.sole_doubled = type == "gap" || type == "stones";
  in.gait_phase = gait_phase(state_.time_s);
  in.episode_time_s = state_.time_s;
  // the angles of some driven joints (action indices) relative to the default stance (rad)
  const auto q_rel = [&](const std::vector<int>& actions) {
    Eigen::VectorXd out(static_cast<Eigen::Index>(actions.size()));
    for (std::size_t k = 0; k < actions.size(); ++k) {
      const int i = actions[k];
      out(static_cast<Eigen::Index>(k)) = state_.q(a.driven_dofs[static_cast<std::size_t>(i)]) - a.default_action_q(i);
    }
    return out;
  };
  in.leg_pitch_q_rel = q_rel(leg_pitch_actions_);
  in.deviation_q_rel = q_rel(deviation_actions_).cwiseProduct(deviation_scales_);
  return in;
}

void Env::compute_proprio_frame(Eigen::VectorXf* frame) {
  // the observation may be one substep old (per-episode draw), as on the robot's bus
  const RobotState& s = obs_delay_substeps_ > 0 ? delayed_state_ : state_;
  const RobotAsset& a = *robot_;
  const ObservationNoise& n = config_.obs_noise;
  const auto noise = [&](double half_width) {
    return n.enabled ? static_cast<float>(uniform(obs_rng_, -half_width, half_width)) : 0.0f;
  };
  frame->resize(ProprioLayout::kSize);
  const Eigen::Vector3d w_B = s.w_WB_B();
  const Eigen::Vector3d g_B = s.projected_gravity_B();
  for (int k = 0; k < 3; ++k) {
    (*frame)(ProprioLayout::kAngVel + k) = static_cast<float>(w_B(k)) + noise(n.ang_vel_radps);
  }
  for (int k = 0; k < 3; ++k) {
    (*frame)(ProprioLayout::kGravity + k) = static_cast<float>(g_B(k)) + noise(n.gravity);
  }
  for (int i = 0; i < kNumActions; ++i) {
    const int dof = a.driven_dofs[static_cast<std::size_t>(i)];
    (*frame)(ProprioLayout::kPrevAction + i) = static_cast<float>(action_(i));
    (*frame)(ProprioLayout::kJointPos + i) =
        static_cast<float>(s.q(dof) - a.default_action_q(i)) + noise(n.joint_pos_rad);
    (*frame)(ProprioLayout::kJointVel + i) = static_cast<float>(s.qd(dof)) + noise(n.joint_vel_radps);
  }
}

void Env::write_observation(ObsFieldMask fields, int row, Observation* obs) const {
  const RobotAsset& a = *robot_;
  const ObsFieldMask sensor_fields = field_bit(ObsField::kTokens) |
                                     field_bit(ObsField::kTokenMask) | field_bit(ObsField::kDepth);
  if ((fields & sensor_fields) && !rig_) {
    throw std::runtime_error(
        "Env: point tokens and depth images need simulate_sensors: true in the environment config");
  }
  if (fields & (field_bit(ObsField::kTokens) | field_bit(ObsField::kTokenMask))) {
    if (obs->tokens.row_size() != static_cast<std::int64_t>(rig_->config().pipeline.token_count()) * kTokenDim) {
      throw std::runtime_error("Env: the policy expects " + obs->tokens.shape_string() +
                               " tokens but the point pipeline makes " +
                               std::to_string(rig_->config().pipeline.token_count()));
    }
    rig_->write_tokens(obs->tokens.row(row).data(), obs->token_mask.row(row).data());
  }
  if (fields & field_bit(ObsField::kDepth)) {
    auto r = obs->depth.row(row);
    const std::size_t per_image = static_cast<std::size_t>(kDepthHeight * kDepthWidth);
    for (int c = 0; c < kDepthCameras; ++c) {
      const DepthImage& img = rig_->policy_depth(c);
      for (std::size_t k = 0; k < per_image; ++k) {
        // invalid (0) and beyond the encoder's range read the maximum range (docs/observation.md)
        const float d = (img.depth_m.size() == per_image) ? img.depth_m[k] : 0.0f;
        r[static_cast<std::size_t>(c) * per_image + k] =
            (d <= 0.0f || d > kDepthMaxRange) ? kDepthMaxRange : d;
      }
    }
  }
  if (fields & field_bit(ObsField::kProprioHistory)) {
    auto r = obs->proprio_history.row(row);
    for (int h = 0; h < kProprioHistory; ++h) {
      for (int k = 0; k < ProprioLayout::kSize; ++k) {
        r[static_cast<std::size_t>(h * ProprioLayout::kSize + k)] = proprio_history_[static_cast<std::size_t>(h)](k);
      }
    }
  }
  if (fields & field_bit(ObsField::kCommand)) {
    auto r = obs->command.row(row);
    for (int k = 0; k < 3; ++k) r[static_cast<std::size_t>(k)] = static_cast<float>(command_(k));
  }
  if (fields & field_bit(ObsField::kGaitClock)) {
    auto r = obs->gait_clock.row(row);
    const double angle = 2.0 * M_PI * gait_phase(state_.time_s);
    r[0] = static_cast<float>(std::sin(angle));
    r[1] = static_cast<float>(std::cos(angle));
  }
  const bool need_map = fields & (field_bit(ObsField::kHeightMap) | field_bit(ObsField::kPrivileged));
  std::vector<Eigen::Vector3d> map_W;
  const Eigen::Vector3d base = state_.X_WB.translation();
  if (need_map) {
    scan_heights_W(*tile_.embree, base, state_.yaw(), height_map_scan_grid(), kScanTop_m,
                   kScanDrop_m, &map_W, &scan_rays_, &scan_hits_);
  }
  // a missed ray (a pit deeper than the scan) reads the deepest value the scan can report
  const auto relative = [&](const Eigen::Vector3d& p) {
    return std::isfinite(p.z()) ? static_cast<float>(p.z() - base.z())
                                : static_cast<float>(-kScanDrop_m);
  };
  if (fields & field_bit(ObsField::kHeightMap)) {
    auto r = obs->height_map.row(row);
    // the matched noise is drawn from a stream of this step, so writing the observation twice
    // gives the same map
    auto rng = make_stream(run_seed_, static_cast<std::uint64_t>(env_index_),
                           mix64(episode_) ^ static_cast<std::uint64_t>(substep_),
                           StreamPurpose::kObservationNoise);
    for (std::size_t k = 0; k < map_W.size(); ++k) {
      const double noise = config_.obs_noise.enabled
                               ? normal(rng, 0.0, config_.obs_noise.height_map_sigma_m) : 0.0;
      r[k] = relative(map_W[k]) + static_cast<float>(noise);
    }
    // the points' dropout and outliers (sensors/height_map_degradation.h): a lost sample reads
    // as a missed ray, an outlier a height anywhere in the crop box's z range
    const DegradationConfig& d = config_.sensors.degradation;
    if (d.dropout > 0.0f || d.outlier_fraction > 0.0f) {
      HeightMapStreams streams = HeightMapStreams::make(
          run_seed_, static_cast<std::uint64_t>(env_index_), mix64(episode_) ^ static_cast<std::uint64_t>(substep_));
      const BoxB& crop = config_.sensors.pipeline.crop_B;
      degrade_height_map(d, static_cast<float>(-kScanDrop_m), crop.min_B.z(), crop.max_B.z(), &streams,
                         r.data(), map_W.size());
    }
  }
  if (fields & field_bit(ObsField::kPrivileged)) {
    auto r = obs->privileged.row(row);
    using L = PrivilegedLayout;
    for (std::size_t k = 0; k < map_W.size(); ++k) r[L::kHeightScan + k] = relative(map_W[k]);
    const Eigen::Vector3d v_B = state_.v_WB_B(), w_B = state_.w_WB_B(), g_B = state_.projected_gravity_B();
    for (int k = 0; k < 3; ++k) {
      r[static_cast<std::size_t>(L::kBaseLinVel + k)] = static_cast<float>(v_B(k));
      r[static_cast<std::size_t>(L::kBaseAngVel + k)] = static_cast<float>(w_B(k));
      r[static_cast<std::size_t>(L::kGravity + k)] = static_cast<float>(g_B(k));
      r[static_cast<std::size_t>(L::kComOffset + k)] = static_cast<float>(randomization_.com_offset_B(k));
    }
    r[L::kBaseHeight] = -r[L::kHeightScan + map_W.size() / 2];  // centre cell: base over ground
    for (int i = 0; i < kNumActions; ++i) {
      const int dof = a.driven_dofs[static_cast<std::size_t>(i)];
      r[static_cast<std::size_t>(L::kJointPos + i)] = static_cast<float>(state_.q(dof) - a.default_action_q(i));
      r[static_cast<std::size_t>(L::kJointVel + i)] = static_cast<float>(state_.qd(dof));
      const int child_body = dof + 1;
      r[static_cast<std::size_t>(L::kLinkMassScale + i)] =
          randomization_.body_mass_scale.size() > child_body
              ? static_cast<float>(randomization_.body_mass_scale(child_body)) : 1.0f;
    }
    r[L::kBaseMass] = static_cast<float>(a.model->bodies()[0].mass *
                                             (randomization_.body_mass_scale.size() > 0
                                                  ? randomization_.body_mass_scale(0) : 1.0) +
                                         randomization_.payload_kg);
    r[L::kPayload] = static_cast<float>(randomization_.payload_kg);
    r[L::kActionDelay] = static_cast<float>(delay_.delay_substeps() * config_.physics_dt_s);
    r[L::kObsDelay] = static_cast<float>(obs_delay_substeps_ * config_.physics_dt_s);
    r[L::kFriction] = static_cast<float>(randomization_.friction);
    const int flag = tile_.mesh->meta.terrain_flag;
    for (int t = 0; t < 8; ++t) r[static_cast<std::size_t>(L::kTerrainFlag + t)] = t == flag ? 1.0f : 0.0f;
  }
}

}  // namespace unipoint
