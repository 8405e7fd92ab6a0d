#include "engine/render/env_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/env.h"
#include "engine/sensor_rig.h"

namespace unipoint {

OverlayOptions parse_overlays(std::string_view list) {
  OverlayOptions o;
  if (list.empty() || list == "none") return o;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view item = list.substr(start, comma - start);
    if (item == "points") o.points = true;
    else if (item == "tokens") o.tokens = true;
    else if (item == "arrows") o.arrows = true;
    else {
      throw std::runtime_error("--overlay '" + std::string(list) + "': unknown entry '" +
                               std::string(item) + "' (expected points, tokens, arrows or none)");
    }
    start = comma + 1;
  }
  return o;
}

namespace {

Rgb8 source_color(PointSource s) {
  switch (s) {
    case PointSource::kLidar: return {255, 140, 20};
    case PointSource::kCameraFront:
    case PointSource::kCameraRear: return {225, 50, 210};
    case PointSource::kOutlier: return {120, 120, 120};
  }
  return {255, 255, 255};
}

void add_tokens(const Env& env, const Observation* obs, std::span<const float> attention,
                SceneFrame* frame) {
  // the tokens the policy saw, else those the sensors make now
  Observation own;
  if (!obs || obs->num_tokens() == 0 || obs->token_mask.empty()) {
    if (!env.sensors()) return;
    const ObsFieldMask m = field_bit(ObsField::kTokens) | field_bit(ObsField::kTokenMask);
    own.allocate(1, m);
    env.write_observation(m, 0, &own);
    obs = &own;
    attention = {};
  }
  const int n = obs->num_tokens();
  const bool weighted = static_cast<int>(attention.size()) == n;
  // min-max over the valid tokens: the ramp spans this step's weights, so a nearly uniform
  // attention (an untrained network's) still shows which tokens it favours
  float w_min = 0.0f, w_max = 0.0f;
  bool first = true;
  for (int t = 0; t < n && weighted; ++t) {
    if (obs->token_mask.data[static_cast<std::size_t>(t)] <= 0.5f) continue;
    w_min = first ? attention[t] : std::min(w_min, attention[t]);
    w_max = first ? attention[t] : std::max(w_max, attention[t]);
    first = false;
  }
  PointSet s;
  s.size_px = 5.0f;
  const Eigen::Isometry3f X_WB = env.state().X_WB.cast<float>();
  for (int t = 0; t < n; ++t) {
    if (obs->token_mask.data[static_cast<std::size_t>(t)] <= 0.5f) continue;
    const float* tok = &obs->tokens.data[static_cast<std::size_t>(t) * kTokenDim];
    s.p_W.push_back(X_WB * Eigen::Vector3f(tok[0], tok[1], tok[2]));
    if (weighted) {
      s.rgb.push_back(attention_color(w_max > w_min ? (attention[t] - w_min) / (w_max - w_min) : 0.5f));
    } else {
      // no attention: grey, lighter for newer frames
      const auto g = static_cast<std::uint8_t>(90 + 140 * std::clamp(tok[3], 0.0f, 1.0f));
      s.rgb.push_back({g, g, g});
    }
  }
  frame->point_sets.push_back(std::move(s));
}

}  // namespace

SceneFrame scene_from_env(const Env& env, const OverlayOptions& overlays, const Observation* obs,
                          std::span<const float> attention, std::string text) {
  SceneFrame f;
  const RobotState& st = env.state();
  f.X_W_bodies = st.X_W_bodies;
  // the shadow falls on the plane of the lower sole: right on flat ground and under the
  // stance foot on steps
  if (!st.feet.empty()) {
    double z = st.feet.front().X_WF.translation().z();
    for (const FootState& ft : st.feet) z = std::min(z, ft.X_WF.translation().z());
    f.shadow_plane_z = z;
  }
  if (overlays.points && env.sensors()) {
    PointSet s;
    s.size_px = 2.0f;
    const Eigen::Isometry3f X_WB = st.X_WB.cast<float>();
    // the points in the policy's crop box: those outside never reach it, and which of them exist
    // depends on the casting mode (crop-aware casting returns LiDAR points near the box only)
    const BoxB& crop_B = env.sensors()->config().pipeline.crop_B;
    for (const Point& p : env.sensors()->last_fused_cloud_B().points) {
      if (!crop_B.contains(p.p)) continue;
      s.p_W.push_back(X_WB * p.p);
      s.rgb.push_back(source_color(p.source));
    }
    f.point_sets.push_back(std::move(s));
  }
  if (overlays.tokens) add_tokens(env, obs, attention, &f);
  if (overlays.arrows) {
    // at hip height: the command in the heading frame, the velocity as measured (world)
    const Eigen::Vector3d base = st.X_WB.translation();
    const double yaw = st.yaw();
    const Eigen::Vector3d c = env.command();
    const Eigen::Vector3d cmd_W(std::cos(yaw) * c.x() - std::sin(yaw) * c.y(),
                                std::sin(yaw) * c.x() + std::cos(yaw) * c.y(), 0.0);
    const Eigen::Vector3d vel_W(st.v_WB_W.x(), st.v_WB_W.y(), 0.0);
    f.arrows.push_back({base, base + cmd_W, {60, 220, 80}});
    f.arrows.push_back({base + Eigen::Vector3d(0, 0, 0.02), base + Eigen::Vector3d(0, 0, 0.02) + vel_W,
                        {50, 110, 255}});
  }
  f.text = std::move(text);
  return f;
}

CameraPose camera_for_env(CameraMode mode, const Env& env) {
  std::optional<Eigen::Isometry3d> X_W_sensor;
  if (mode == CameraMode::kSensor) {
    const RobotAsset& robot = env.robot();
    // sensor_frames lists jt128, d435i_front, d435i_rear: the view is the front camera's
    const auto& links = robot.sensor_frame_links;
    int link = -1;
    for (int l : links) {
      if (robot.model->links()[static_cast<std::size_t>(l)].name.find("front") != std::string::npos) link = l;
    }
    if (link < 0 && !links.empty()) link = links.front();
    if (link >= 0) X_W_sensor = robot.model->link_pose(env.state().X_W_bodies, link);
  }
  return place_camera(mode, env.state().X_WB, X_W_sensor);
}

}  // namespace unipoint
