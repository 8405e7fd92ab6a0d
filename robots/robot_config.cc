#include "robots/robot_config.h"

#include <set>

#include "core/config_yaml.h"

namespace unipoint {
namespace fs = std::filesystem;

namespace {

Range read_range(const ConfigNode& node) {
  const std::vector<double> v = node.as<std::vector<double>>();
  if (v.size() != 2 || !(v[0] <= v[1])) node.fail("expected [lo, hi] with lo <= hi");
  return {v[0], v[1]};
}

Eigen::Vector3d read_vec3(const ConfigNode& node) {
  const std::vector<double> v = node.as<std::vector<double>>();
  if (v.size() != 3) node.fail("expected [x, y, z]");
  return {v[0], v[1], v[2]};
}

double positive(const ConfigNode& node) {
  const double v = node.as<double>();
  if (!(v > 0)) node.fail("expected a positive number");
  return v;
}

double non_negative(const ConfigNode& node) {
  const double v = node.as<double>();
  if (!(v >= 0)) node.fail("expected a number >= 0");
  return v;
}

std::vector<JointEntry> read_joints(const ConfigNode& list, const RobotConfig& cfg, bool locked) {
  std::vector<JointEntry> out;
  if (list.is_null()) return out;  // "locked_joints:" with nothing
  for (const ConfigNode& e : list.elements()) {
    MapReader r(e);
    JointEntry j;
    j.name = r.require<std::string>("name");
    const auto actuator = r.child("actuator");
    if (!actuator) e.fail("required key 'actuator' is missing");
    j.actuator = actuator->as<std::string>();
    if (!cfg.actuator_types.count(j.actuator))
      actuator->fail("unknown actuator type '" + j.actuator + "' (not in actuator_types)");
    if (!locked) j.default_position = r.require<double>("default");
    r.finish();
    out.push_back(j);
  }
  return out;
}

// A required numeric key (MapReader::require throws the standard message when it is absent).
ConfigNode need(MapReader& r, std::string_view key) {
  auto c = r.child(key);
  if (!c) r.require<double>(key);
  return *c;
}

}  // namespace

RobotConfig parse_robot_config(const ConfigNode& root, const fs::path& base_dir) {
  RobotConfig cfg;
  MapReader top(root);
  cfg.urdf = base_dir / top.require<std::string>("urdf");
  if (auto p = top.child("package_path"))
    for (const std::string& dir : p->as<std::vector<std::string>>())
      cfg.package_path.push_back(base_dir / dir);
  cfg.base_height = top.require<double>("base_height");
  top.read("action_scale", &cfg.action_scale);
  if (auto dt = top.child("physics_dt")) cfg.physics_dt = positive(*dt);
  top.read("self_collision", &cfg.self_collision);

  const auto types = top.child("actuator_types");
  if (!types) root.fail("required key 'actuator_types' is missing");
  MapReader tr(*types);
  for (const std::string& name : types->keys()) {
    const ConfigNode node = *tr.child(name);
    MapReader r(node);
    ActuatorType a;
    a.kp = non_negative(need(r, "kp"));
    a.kd = non_negative(need(r, "kd"));
    if (auto arm = r.child("armature")) a.armature = non_negative(*arm);
    const auto ts = r.child("torque_speed");
    if (!ts) node.fail("required key 'torque_speed' is missing");
    MapReader tsr(*ts);
    const ConfigNode peak = need(tsr, "peak_torque");
    const ConfigNode knee = need(tsr, "knee_speed");
    const ConfigNode max = need(tsr, "max_speed");
    a.torque_speed = {positive(peak), non_negative(knee), positive(max)};
    if (!(a.torque_speed.knee_speed < a.torque_speed.max_speed))
      max.fail("expected max_speed > knee_speed");
    tsr.finish();
    r.finish();
    cfg.actuator_types[name] = a;
  }
  tr.finish();

  const auto driven = top.child("driven_joints");
  if (!driven) root.fail("required key 'driven_joints' is missing");
  cfg.driven_joints = read_joints(*driven, cfg, false);
  if (auto locked = top.child("locked_joints")) cfg.locked_joints = read_joints(*locked, cfg, true);
  std::set<std::string> seen;
  for (const auto* list : {&cfg.driven_joints, &cfg.locked_joints})
    for (const JointEntry& j : *list)
      if (!seen.insert(j.name).second)
        root.fail("joint '" + j.name + "' is listed twice in driven_joints/locked_joints");

  top.read("illegal_contact_links", &cfg.illegal_contact_links);
  top.read("feet", &cfg.feet);
  top.read("sensor_frames", &cfg.sensor_frames);
  if (auto box = top.child("torso_box")) {
    MapReader r(*box);
    const auto lo = r.child("min");
    const auto hi = r.child("max");
    if (!lo || !hi) box->fail("expected min and max");
    cfg.torso_box_min_B = read_vec3(*lo);
    cfg.torso_box_max_B = read_vec3(*hi);
    if (!(cfg.torso_box_min_B.array() < cfg.torso_box_max_B.array()).all())
      box->fail("expected min < max on every axis");
    r.finish();
  }
  if (auto dr = top.child("randomization")) {
    MapReader r(*dr);
    RandomizationRanges& rr = cfg.randomization;
    r.read("enabled", &rr.enabled);
    if (auto c = r.child("kp_scale")) rr.kp_scale = read_range(*c);
    if (auto c = r.child("kd_scale")) rr.kd_scale = read_range(*c);
    if (auto c = r.child("motor_strength")) rr.motor_strength = read_range(*c);
    if (auto c = r.child("link_mass_scale")) rr.link_mass_scale = read_range(*c);
    if (auto c = r.child("payload_kg")) rr.payload_kg = read_range(*c);
    if (auto c = r.child("com_offset_max")) rr.com_offset_max_B = read_vec3(*c);
    if (auto c = r.child("friction")) rr.friction = read_range(*c);
    r.finish();
  }
  top.finish();
  return cfg;
}

RobotConfig load_robot_config(const fs::path& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  RobotConfig cfg = parse_robot_config(root, path.parent_path());
  cfg.source = path;
  return cfg;
}

}  // namespace unipoint
