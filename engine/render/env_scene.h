#pragma once
// The bridge from an environment to a rendered frame: the robot's body poses, the sensor points
// of the current frame, the policy's tokens coloured by its cross-attention, the command and
// velocity arrows, and the camera of a view mode. Reads an Env; changes nothing in it.

#include <span>
#include <string>
#include <string_view>

#include "engine/render/camera.h"
#include "engine/render/scene.h"

namespace unipoint {

class Env;
struct Observation;

struct OverlayOptions {
  bool points = false;  // the fused LiDAR + depth points in the policy's crop box (after degradation)
  bool tokens = false;  // the 400 voxel tokens, coloured by attention weight when there is one
  bool arrows = false;  // command (green) and base velocity (blue)
};
// "points,tokens,arrows" in any order and subset; "" or "none" for none. Throws
// std::runtime_error naming an unknown entry.
OverlayOptions parse_overlays(std::string_view list);

// The frame of `env` now. `obs` (may be null) supplies the tokens the policy saw; without it
// they are read from the env's sensors (when it simulates them). `attention` holds one weight per
// token of obs (empty: none, tokens drawn in grey by frame age); colours span its min..max.
SceneFrame scene_from_env(const Env& env, const OverlayOptions& overlays, const Observation* obs,
                          std::span<const float> attention, std::string text);

// The camera of `mode` for the env's robot now (sensor: the front D435i's frame).
CameraPose camera_for_env(CameraMode mode, const Env& env);

}  // namespace unipoint
