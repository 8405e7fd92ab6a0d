// Standing under PD alone: from the default stance on flat ground the robot holds its height and
// stays inside its joint limits for 10 s.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/robots/robot_test_util.h"

namespace unipoint {
namespace {

using testing_robots::dr02;
using testing_robots::StandingScene;

TEST(Standing, HoldsBaseHeightForTenSecondsUnderPdAlone) {
  const RobotAsset& asset = dr02();
  StandingScene scene(asset);
  const double z0 = scene.robot->base_pose().translation().z();
  const ActuatorScales ones = ActuatorScales::ones(asset.num_actions());
  double worst_dz = 0, worst_tilt = 0, worst_limit = 0;
  std::string worst_joint;
  const int steps = static_cast<int>(std::lround(10.0 / scene.world.settings().dt));
  for (int s = 0; s < steps; ++s) {
    scene.step_pd(ones);
    const Eigen::Isometry3d X = scene.robot->base_pose();
    worst_dz = std::max(worst_dz, std::abs(X.translation().z() - z0));
    worst_tilt = std::max(worst_tilt, std::acos(std::clamp(X.linear()(2, 2), -1.0, 1.0)));
    for (int d = 0; d < asset.model->num_dofs(); ++d) {
      const JointInfo& j = asset.model->dof_joint(d);
      const double q = scene.robot->joint_position(d);
      const double beyond = std::max(j.lower - q, q - j.upper);
      if (beyond > worst_limit) {
        worst_limit = beyond;
        worst_joint = j.name;
      }
    }
  }
  RecordProperty("worst_base_height_error_m", std::to_string(worst_dz));
  EXPECT_LT(worst_dz, 0.02) << "base left the 2 cm band around " << z0;
  // the PD-only stance sways slowly (README: a lightly damped whole-body mode, ~0.1 rad at first)
  RecordProperty("worst_base_tilt_rad", std::to_string(worst_tilt));
  EXPECT_LT(worst_tilt, 0.15) << "base tilted (rad)";
  // joint-limit constraints allow Bullet's small violation; none should come near one here
  EXPECT_LE(worst_limit, 0.0) << worst_joint << " went beyond its limit (rad)";
  EXPECT_GT(scene.robot->base_pose().translation().z(), 0.8);
}

}  // namespace
}  // namespace unipoint
