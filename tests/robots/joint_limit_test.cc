// URDF position limits hold: an elbow pushed far past its limit by a large PD target stops at it.

#include <gtest/gtest.h>

#include "tests/robots/robot_test_util.h"

namespace unipoint {
namespace {

TEST(JointLimits, ElbowStopsAtItsLimit) {
  const RobotAsset& asset = testing_robots::dr02();
  PhysicsSettings settings;
  settings.gravity_W = Eigen::Vector3d::Zero();
  for (bool limits : {true, false}) {
    PhysicsWorld world(settings);
    BuildOptions o = standing_build_options(asset, settings.dt);
    o.fixed_base = true;
    o.joint_limits = limits;
    SimRobot robot(asset.model, world.world(), o);
    const int action = 18;  // left_elbow_joint, limits [-2.5, 0.25]
    ASSERT_EQ(asset.config.driven_joints[action].name, "left_elbow_joint");
    const int dof = robot.dof("left_elbow_joint");
    ASSERT_EQ(dof, asset.driven_dofs[action]);
    const double upper = asset.model->dof_joint(dof).upper;
    Eigen::VectorXd target = asset.default_action_q;
    target[action] = upper + 1.0;
    const ActuatorScales ones = ActuatorScales::ones(asset.num_actions());
    double highest = -10;
    for (int s = 0; s < 400; ++s) {
      apply_pd(asset, ones, target, &robot);
      world.step();
      highest = std::max(highest, robot.joint_position(dof));
    }
    if (limits)
      EXPECT_LT(highest, upper + 0.02) << "the limit constraint let the elbow through";
    else
      EXPECT_GT(highest, upper + 0.5) << "without limits the PD target is reached";
  }
}

}  // namespace
}  // namespace unipoint
