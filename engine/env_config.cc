#include "engine/env_config.h"

namespace unipoint {
namespace {

Range read_range(MapReader& r, const char* key, Range value) {
  if (auto c = r.child(key)) {
    const auto v = c->as<std::vector<double>>();
    if (v.size() != 2 || !(v[0] <= v[1])) c->fail("expected [low, high] with low <= high");
    value = Range{v[0], v[1]};
  }
  return value;
}

}  // namespace

std::filesystem::path default_robot_yaml() {
  return std::filesystem::path(UNIPOINT_ROBOTS_DIR) / "dr02" / "robot.yaml";
}

EnvConfig read_env_config(const ConfigNode& node) {
  EnvConfig c;
  MapReader r(node);
  std::string robot;
  r.read("robot_yaml", &robot);
  if (!robot.empty()) {
    const std::filesystem::path p(robot);
    c.robot_yaml = p.is_absolute() ? p : std::filesystem::path(node.source()).parent_path() / p;
  }
  r.read("physics_dt_s", &c.physics_dt_s);
  r.read("substeps", &c.substeps);
  r.read("solver_iterations", &c.solver_iterations);
  r.read("smooth_internal_edges", &c.smooth_internal_edges);
  r.read("action_clip", &c.action_clip);
  r.read("max_action_delay_s", &c.max_action_delay_s);
  r.read("domain_randomization", &c.domain_randomization);
  if (auto n = r.child("observation_noise")) {
    MapReader o(*n);
    o.read("enabled", &c.obs_noise.enabled);
    o.read("ang_vel_radps", &c.obs_noise.ang_vel_radps);
    o.read("gravity", &c.obs_noise.gravity);
    o.read("joint_pos_rad", &c.obs_noise.joint_pos_rad);
    o.read("joint_vel_radps", &c.obs_noise.joint_vel_radps);
    o.read("max_delay_substeps", &c.obs_noise.max_delay_substeps);
    o.read("height_map_sigma_m", &c.obs_noise.height_map_sigma_m);
    o.finish();
  }
  if (auto n = r.child("commands")) {
    MapReader o(*n);
    c.commands.vx_mps = read_range(o, "vx_mps", c.commands.vx_mps);
    c.commands.vy_mps = read_range(o, "vy_mps", c.commands.vy_mps);
    c.commands.yaw_rate_radps = read_range(o, "yaw_rate_radps", c.commands.yaw_rate_radps);
    o.read("resample_interval_s", &c.commands.resample_interval_s);
    o.read("heading_gain_per_s", &c.commands.heading_gain_per_s);
    o.read("heading_hold_in_evaluation", &c.commands.heading_hold_in_evaluation);
    o.read("heading_hold_fraction", &c.commands.heading_hold_fraction);
    if (!(c.commands.heading_gain_per_s >= 0.0)) {
      n->fail_key("heading_gain_per_s", "expected a gain >= 0 (1/s)");
    }
    if (!(c.commands.heading_hold_fraction >= 0.0 && c.commands.heading_hold_fraction <= 1.0)) {
      n->fail_key("heading_hold_fraction", "expected a share in [0, 1]");
    }
    o.finish();
  }
  if (auto n = r.child("rewards")) c.rewards = read_reward_params(*n);
  if (auto n = r.child("termination")) c.termination = read_termination_params(*n);
  r.read("end_at_goal", &c.end_at_goal);
  r.read("simulate_sensors", &c.simulate_sensors);
  if (auto n = r.child("sensors")) {
    MapReader sr(*n);
    sr.read("lidar", &c.sensors.lidar);
    sr.read("cameras", &c.sensors.cameras);
    sr.read("self_occlusion", &c.sensors.self_occlusion);
    sr.read("crop_aware_casting", &c.sensors.crop_aware_casting);
    sr.read("crop_margin_m", &c.sensors.crop_margin_m);
    if (!(c.sensors.crop_margin_m >= 0.0f)) {
      n->fail_key("crop_margin_m", "expected a non-negative margin in metres");
    }
    if (auto j = sr.child("jt128")) c.sensors.jt128 = read_jt128_config(*j);
    if (auto d = sr.child("d435i")) c.sensors.d435i = read_d435i_config(*d);
    if (auto d = sr.child("degradation")) c.sensors.degradation = read_degradation_config(*d);
    if (auto pp = sr.child("point_pipeline")) c.sensors.pipeline = read_point_pipeline_config(*pp);
    sr.finish();
  }
  r.finish();
  if (!(c.physics_dt_s > 0 && c.physics_dt_s <= 0.01)) {
    node.fail_key("physics_dt_s", "expected a physics step in (0, 0.01] s");
  }
  if (c.substeps < 1) node.fail_key("substeps", "expected at least 1 substep");
  if (c.max_action_delay_s < 0) node.fail_key("max_action_delay_s", "expected >= 0 s");
  return c;
}

}  // namespace unipoint
