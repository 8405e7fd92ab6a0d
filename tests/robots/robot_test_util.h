#pragma once
// Shared set-up of the robot tests: the DR02 asset and a flat-ground world with it standing.

#include <memory>
#include <string>

#include "robots/physics_world.h"
#include "robots/robot.h"

namespace unipoint::testing_robots {

inline std::string dr02_yaml() { return std::string(UNIPOINT_SOURCE_DIR) + "/robots/dr02/robot.yaml"; }
inline std::string testdata(const std::string& name) {
  return std::string(UNIPOINT_TESTDATA_DIR) + "/" + name;
}

// The DR02 asset, loaded once for the whole test program (it is immutable).
inline const RobotAsset& dr02() {
  static const RobotAsset asset = load_robot(dr02_yaml());
  return asset;
}

// A world with ground at z = 0 and the robot in its default stance on it.
struct StandingScene {
  explicit StandingScene(const RobotAsset& a, const PhysicsSettings& settings = {},
                         const RandomizationSample* sample = nullptr, double lift = 0.0)
      : asset(a), world(settings) {
    world.add_ground_plane(0.0, 1.0);
    BuildOptions o = standing_build_options(asset, settings.dt, sample);
    o.X_WB.translation().z() += lift;
    robot = std::make_unique<SimRobot>(asset.model, world.world(), o);
  }
  // One physics step holding the default stance under PD; returns the torques.
  Eigen::VectorXd step_pd(const ActuatorScales& scales) {
    const Eigen::VectorXd tau = apply_pd(asset, scales, asset.default_action_q, robot.get());
    world.step();
    return tau;
  }
  const RobotAsset& asset;
  PhysicsWorld world;
  std::unique_ptr<SimRobot> robot;
};

}  // namespace unipoint::testing_robots
