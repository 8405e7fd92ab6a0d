#include "robots/robot.h"

#include <sstream>
#include <stdexcept>

namespace unipoint {
namespace fs = std::filesystem;

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

RobotAsset load_robot(const fs::path& robot_yaml) {
  RobotAsset a;
  a.config = load_robot_config(robot_yaml);
  const RobotConfig& c = a.config;
  const std::string where = robot_yaml.string() + ": ";
  a.model = std::make_shared<const RobotModel>(RobotModel::load_urdf_file(c.urdf, c.package_path));
  const RobotModel& m = *a.model;
  const int ndof = m.num_dofs();
  a.default_q = Eigen::VectorXd::Zero(ndof);
  a.armature = Eigen::VectorXd::Zero(ndof);
  std::vector<int> role(ndof, 0);  // 0 none, 1 driven, 2 locked

  const int na = static_cast<int>(c.driven_joints.size());
  a.default_action_q.resize(na);
  a.actuators.kp.resize(na);
  a.actuators.kd.resize(na);
  for (const auto* list : {&c.driven_joints, &c.locked_joints}) {
    const bool locked = list == &c.locked_joints;
    for (const JointEntry& j : *list) {
      const std::string what = where + (locked ? "locked_joints" : "driven_joints");
      const int dof = m.dof_of(j.name, what);
      const JointInfo& info = m.dof_joint(dof);
      const ActuatorType& t = c.actuator_of(j);
      if (info.effort_limit > 0 && t.torque_speed.peak_torque > info.effort_limit * (1 + 1e-9))
        throw std::runtime_error(what + ": joint '" + j.name + "': actuator '" + j.actuator +
                                 "' peak_torque " + fmt(t.torque_speed.peak_torque) +
                                 " N m exceeds the URDF effort limit " + fmt(info.effort_limit));
      if (!(j.default_position >= info.lower && j.default_position <= info.upper))
        throw std::runtime_error(what + ": joint '" + j.name + "': default " +
                                 fmt(j.default_position) + " rad is outside its limits [" +
                                 fmt(info.lower) + ", " + fmt(info.upper) + "]");
      role[dof] = locked ? 2 : 1;
      a.armature[dof] = t.armature;
      a.default_q[dof] = j.default_position;
      if (locked) {
        a.locked_dofs.push_back(dof);
        a.locked_actuators.kp.conservativeResize(a.locked_actuators.kp.size() + 1);
        a.locked_actuators.kd.conservativeResize(a.locked_actuators.kd.size() + 1);
        a.locked_actuators.kp[a.locked_actuators.kp.size() - 1] = t.kp;
        a.locked_actuators.kd[a.locked_actuators.kd.size() - 1] = t.kd;
        a.locked_actuators.curves.push_back(t.torque_speed);
      } else {
        const int i = static_cast<int>(a.driven_dofs.size());
        a.driven_dofs.push_back(dof);
        a.default_action_q[i] = j.default_position;
        a.actuators.kp[i] = t.kp;
        a.actuators.kd[i] = t.kd;
        a.actuators.curves.push_back(t.torque_speed);
      }
    }
  }
  for (int d = 0; d < ndof; ++d)
    if (role[d] == 0)
      throw std::runtime_error(where + "joint '" + m.dof_joint(d).name + "' of " + m.source() +
                               " moves but is neither in driven_joints nor in locked_joints");

  auto link_of = [&](const std::string& name, const char* key) {
    const int l = m.find_link(name);
    if (l < 0)
      throw std::runtime_error(where + key + ": link '" + name + "' is not in " + m.source());
    return l;
  };
  for (const std::string& name : c.illegal_contact_links) {
    const int body = m.links()[link_of(name, "illegal_contact_links")].body;
    bool dup = false;
    for (int b : a.illegal_contact_bodies) dup = dup || b == body;
    if (!dup) a.illegal_contact_bodies.push_back(body);
  }
  for (const std::string& name : c.feet) {
    const int l = link_of(name, "feet");
    a.foot_links.push_back(l);
    a.foot_bodies.push_back(m.links()[l].body);
  }
  for (const std::string& name : c.sensor_frames)
    a.sensor_frame_links.push_back(link_of(name, "sensor_frames"));

  const auto X = m.forward_kinematics(a.default_q, Eigen::Isometry3d::Identity());
  a.standing_base_height = -m.lowest_collision_z(X);
  return a;
}

BuildOptions standing_build_options(const RobotAsset& asset, double physics_dt,
                                    const RandomizationSample* sample, double ground_z) {
  BuildOptions o;
  o.X_WB = Eigen::Isometry3d::Identity();
  o.X_WB.translation() = Eigen::Vector3d(0, 0, ground_z + asset.standing_base_height);
  o.q = asset.default_q;
  o.armature = asset.armature;
  (void)physics_dt;
  o.self_collision = asset.config.self_collision;
  if (sample) {
    o.body_mass_scale = sample->body_mass_scale;
    o.payload_kg = sample->payload_kg;
    o.base_com_offset_B = sample->com_offset_B;
    o.friction = sample->friction;
  }
  return o;
}

Eigen::VectorXd apply_pd(const RobotAsset& asset, const ActuatorScales& scales,
                         const Eigen::VectorXd& q_target, SimRobot* robot) {
  const int na = asset.num_actions();
  Eigen::VectorXd q(na), qd(na);
  for (int i = 0; i < na; ++i) {
    q[i] = robot->joint_position(asset.driven_dofs[i]);
    qd[i] = robot->joint_velocity(asset.driven_dofs[i]);
  }
  const Eigen::VectorXd tau = pd_torques(asset.actuators, scales, q_target, q, qd);
  for (int i = 0; i < na; ++i) robot->add_joint_torque(asset.driven_dofs[i], tau[i]);
  // locked joints: the same PD law towards zero, nominal gains
  const int nl = static_cast<int>(asset.locked_dofs.size());
  Eigen::VectorXd ql(nl), qdl(nl);
  for (int i = 0; i < nl; ++i) {
    ql[i] = robot->joint_position(asset.locked_dofs[i]);
    qdl[i] = robot->joint_velocity(asset.locked_dofs[i]);
  }
  const Eigen::VectorXd tau_locked = pd_torques(asset.locked_actuators, ActuatorScales::ones(nl),
                                                Eigen::VectorXd::Zero(nl), ql, qdl);
  for (int i = 0; i < nl; ++i) robot->add_joint_torque(asset.locked_dofs[i], tau_locked[i]);
  return tau;
}

}  // namespace unipoint
