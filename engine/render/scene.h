#pragma once
// What one rendered frame shows besides the static terrain: the robot's body poses and the
// overlays (coloured point sets, arrows, a text strip). Plain data, filled by the caller
// (engine/render/env_scene.h fills it from an Env), so the renderer knows nothing of episodes.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace unipoint {

using Rgb8 = std::array<std::uint8_t, 3>;

// Points drawn as screen-space squares of one size, each with its own colour.
struct PointSet {
  std::vector<Eigen::Vector3f> p_W;  // positions, world, m                         (n)
  std::vector<Rgb8> rgb;             // colour of each point                        (n)
  float size_px = 2.0f;
  bool on_top = false;               // drawn without depth test (never hidden by the scene)
};

// A flat arrow in the horizontal plane of its tail, always drawn on top.
struct Arrow {
  Eigen::Vector3d from_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_W = Eigen::Vector3d::Zero();
  Rgb8 rgb{255, 255, 255};
};

struct SceneFrame {
  std::vector<Eigen::Isometry3d> X_W_bodies;  // robot body poses (RobotModel::bodies()); empty: no robot
  std::optional<double> shadow_plane_z;       // m: cast the robot's shadow onto z = this plane
  std::vector<PointSet> point_sets;
  std::vector<Arrow> arrows;
  std::string text;                           // the bottom text strip ("" for none)
};

// Colour of a normalised weight in [0, 1] on a cold-to-warm ramp: blue, cyan, yellow, red.
Rgb8 attention_color(float w01);

}  // namespace unipoint
