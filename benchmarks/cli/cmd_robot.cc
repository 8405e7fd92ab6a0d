// `unipoint robot info [--urdf FILE] [--config FILE] [--json]`: what a robot model is — links,
// joints and their kinds, degrees of freedom, driven and locked joints, total mass, standing
// height and sensor frames — read through the same loader the simulator uses.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "benchmarks/cli/command_registry.h"
#include "robots/robot.h"

namespace unipoint::cli {
namespace {

struct InfoArgs {
  std::string urdf;
  std::string config;
  bool json = false;
};

const char* kind_name(JointInfo::Kind k) {
  switch (k) {
    case JointInfo::Kind::kRevolute: return "revolute";
    case JointInfo::Kind::kContinuous: return "continuous";
    case JointInfo::Kind::kFixed: return "fixed";
  }
  return "?";
}

nlohmann::json pose_json(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d p = X.translation();
  // roll-pitch-yaw of R = Rz(yaw) Ry(pitch) Rx(roll), as URDF writes it
  const Eigen::Matrix3d R = X.linear();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {{"xyz", {p.x(), p.y(), p.z()}}, {"rpy", {roll, pitch, yaw}}};
}

nlohmann::json describe(const InfoArgs& a) {
  std::unique_ptr<RobotAsset> asset;
  std::shared_ptr<const RobotModel> model;
  if (!a.config.empty()) {
    asset = std::make_unique<RobotAsset>(load_robot(a.config));
    if (!a.urdf.empty() && std::filesystem::path(a.urdf) != asset->config.urdf)
      throw std::runtime_error("robot info: --urdf " + a.urdf + " differs from the urdf of " +
                               a.config + " (" + asset->config.urdf.string() + "); give one");
    model = asset->model;
  } else {
    model = std::make_shared<const RobotModel>(RobotModel::load_urdf_file(a.urdf));
  }
  const RobotModel& m = *model;
  const Eigen::VectorXd q = asset ? asset->default_q : Eigen::VectorXd::Zero(m.num_dofs());
  const auto X = m.forward_kinematics(q, Eigen::Isometry3d::Identity());
  const double standing = -m.lowest_collision_z(X);

  nlohmann::json j;
  j["name"] = m.name();
  j["urdf"] = m.source();
  if (asset) j["config"] = a.config;
  j["total_mass_kg"] = m.total_mass();
  j["dof"] = m.num_dofs();
  j["standing_height_m"] = standing;
  j["standing_pose"] = asset ? "default stance" : "all joints at zero";
  j["links"] = nlohmann::json::array();
  for (const LinkInfo& l : m.links())
    j["links"].push_back({{"name", l.name},
                          {"mass_kg", l.mass},
                          {"body", m.bodies()[l.body].name},
                          {"collision_shapes", l.collisions.size()},
                          {"visual_shapes", l.visuals.size()}});
  j["joints"] = nlohmann::json::array();
  for (const JointInfo& jt : m.joints()) {
    nlohmann::json e = {{"name", jt.name},
                        {"kind", kind_name(jt.kind)},
                        {"parent", m.links()[jt.parent_link].name},
                        {"child", m.links()[jt.child_link].name}};
    if (jt.dof >= 0) {
      e["dof"] = jt.dof;
      if (jt.kind == JointInfo::Kind::kRevolute) e["limits_rad"] = {jt.lower, jt.upper};
      e["effort_limit_Nm"] = jt.effort_limit;
      e["velocity_limit_rad_s"] = jt.velocity_limit;
      if (asset) {
        std::string role = "passive";
        for (int d : asset->driven_dofs) role = d == jt.dof ? "driven" : role;
        for (int d : asset->locked_dofs) role = d == jt.dof ? "locked" : role;
        e["role"] = role;
        e["default_rad"] = asset->default_q[jt.dof];
      }
    }
    j["joints"].push_back(e);
  }
  if (asset) {
    const RobotConfig& c = asset->config;
    j["actuated"] = asset->num_actions();
    j["locked"] = asset->locked_dofs.size();
    j["base_height_target_m"] = c.base_height;
    j["action_scale"] = c.action_scale;
    j["physics_dt_s"] = c.physics_dt;
    j["driven_joints"] = nlohmann::json::array();
    for (size_t i = 0; i < c.driven_joints.size(); ++i) {
      const ActuatorType& t = c.actuator_of(c.driven_joints[i]);
      j["driven_joints"].push_back({{"name", c.driven_joints[i].name},
                                    {"kp", t.kp},
                                    {"kd", t.kd},
                                    {"armature", t.armature},
                                    {"peak_torque", t.torque_speed.peak_torque},
                                    {"knee_speed", t.torque_speed.knee_speed},
                                    {"max_speed", t.torque_speed.max_speed}});
    }
    j["locked_joints"] = nlohmann::json::array();
    for (const JointEntry& e : c.locked_joints) j["locked_joints"].push_back(e.name);
    j["feet"] = c.feet;
    j["illegal_contact_links"] = c.illegal_contact_links;
    j["sensor_frames"] = nlohmann::json::array();
    for (size_t i = 0; i < c.sensor_frames.size(); ++i) {
      const int link = asset->sensor_frame_links[i];
      nlohmann::json f = pose_json(m.link_pose(X, link));
      f["name"] = c.sensor_frames[i];
      f["body"] = m.bodies()[m.links()[link].body].name;
      f["frame"] = "base (default stance)";
      j["sensor_frames"].push_back(f);
    }
    j["torso_box_B"] = {{"min", {c.torso_box_min_B.x(), c.torso_box_min_B.y(), c.torso_box_min_B.z()}},
                        {"max", {c.torso_box_max_B.x(), c.torso_box_max_B.y(), c.torso_box_max_B.z()}}};
  }
  return j;
}

void print_text(const nlohmann::json& j) {
  std::printf("robot %s (%s)\n", j["name"].get<std::string>().c_str(),
              j["urdf"].get<std::string>().c_str());
  std::printf("  total mass %.3f kg, %d DoF", j["total_mass_kg"].get<double>(), j["dof"].get<int>());
  if (j.contains("actuated"))
    std::printf(", %d driven, %d locked", j["actuated"].get<int>(), j["locked"].get<int>());
  std::printf("\n  standing height %.4f m (%s)", j["standing_height_m"].get<double>(),
              j["standing_pose"].get<std::string>().c_str());
  if (j.contains("base_height_target_m"))
    std::printf(", target %.3f m", j["base_height_target_m"].get<double>());
  std::printf("\n\n  %-28s %9s  %s\n", "link", "mass kg", "body");
  for (const auto& l : j["links"])
    std::printf("  %-28s %9.3f  %s\n", l["name"].get<std::string>().c_str(),
                l["mass_kg"].get<double>(), l["body"].get<std::string>().c_str());
  std::printf("\n  %-28s %-10s %-7s %-17s %8s %8s\n", "joint", "kind", "role", "limits rad",
              "effort", "velocity");
  for (const auto& e : j["joints"]) {
    std::string limits = "-";
    if (e.contains("limits_rad")) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "[%.2f, %.2f]", e["limits_rad"][0].get<double>(),
                    e["limits_rad"][1].get<double>());
      limits = buf;
    }
    std::printf("  %-28s %-10s %-7s %-17s %8s %8s\n", e["name"].get<std::string>().c_str(),
                e["kind"].get<std::string>().c_str(),
                e.contains("role") ? e["role"].get<std::string>().c_str() : "-", limits.c_str(),
                e.contains("effort_limit_Nm") ? std::to_string(e["effort_limit_Nm"].get<double>()).substr(0, 6).c_str() : "-",
                e.contains("velocity_limit_rad_s") ? std::to_string(e["velocity_limit_rad_s"].get<double>()).substr(0, 5).c_str() : "-");
  }
  if (j.contains("sensor_frames")) {
    std::printf("\n  sensor frames (base frame, default stance):\n");
    for (const auto& f : j["sensor_frames"])
      std::printf("  %-14s on %-12s xyz [%.3f %.3f %.3f] rpy [%.3f %.3f %.3f]\n",
                  f["name"].get<std::string>().c_str(), f["body"].get<std::string>().c_str(),
                  f["xyz"][0].get<double>(), f["xyz"][1].get<double>(), f["xyz"][2].get<double>(),
                  f["rpy"][0].get<double>(), f["rpy"][1].get<double>(), f["rpy"][2].get<double>());
    const auto& box = j["torso_box_B"];
    std::printf("  torso box (base frame) min [%.2f %.2f %.2f] max [%.2f %.2f %.2f]\n",
                box["min"][0].get<double>(), box["min"][1].get<double>(), box["min"][2].get<double>(),
                box["max"][0].get<double>(), box["max"][1].get<double>(), box["max"][2].get<double>());
    std::printf("  feet: %s\n  illegal contacts: %s\n", j["feet"].dump().c_str(),
                j["illegal_contact_links"].dump().c_str());
  }
}

CommandRegistrar reg(30, "robot", [](CLI::App& app) {
  auto* robot = app.add_subcommand("robot", "Robot models: info");
  robot->require_subcommand(1);
  auto args = std::make_shared<InfoArgs>();
  auto* info = robot->add_subcommand("info", "Links, joints, DoF, driven/locked joints, mass, "
                                             "standing height and sensor frames of a robot");
  info->add_option("--urdf", args->urdf, "a URDF file (alone: the model without robot.yaml)");
  info->add_option("--config", args->config,
                   "a robot.yaml (default robots/dr02/robot.yaml when no --urdf is given)");
  info->add_flag("--json", args->json, "print JSON instead of text");
  info->callback([args] {
    InfoArgs a = *args;
    if (a.urdf.empty() && a.config.empty()) a.config = "robots/dr02/robot.yaml";
    const nlohmann::json j = describe(a);
    if (a.json)
      std::cout << j.dump(2) << "\n";
    else
      print_text(j);
  });
});

}  // namespace
}  // namespace unipoint::cli
