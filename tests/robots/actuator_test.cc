// The torque–speed envelope as a function and in the simulation: a joint driven into saturation
// delivers exactly the curve's torque at every speed and never outruns max_speed.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/robots/robot_test_util.h"

namespace unipoint {
namespace {

const TorqueSpeedCurve kCurve{100.0, 6.0, 10.0};

TEST(TorqueSpeedCurve, PeakUpToTheKneeThenLinearToZero) {
  EXPECT_DOUBLE_EQ(kCurve.max_torque(1, 0), 100);
  EXPECT_DOUBLE_EQ(kCurve.max_torque(1, 6), 100);
  EXPECT_DOUBLE_EQ(kCurve.max_torque(1, 8), 50);
  EXPECT_DOUBLE_EQ(kCurve.max_torque(-1, -9), 25);
  EXPECT_DOUBLE_EQ(kCurve.max_torque(1, 10), 0);
  EXPECT_DOUBLE_EQ(kCurve.max_torque(1, 12), 0);
  // braking: torque against the motion may use the peak at any speed
  EXPECT_DOUBLE_EQ(kCurve.max_torque(-1, 9), 100);
  EXPECT_DOUBLE_EQ(kCurve.max_torque(1, -12), 100);
}

TEST(TorqueSpeedCurve, ClipKeepsSmallTorquesAndScalesWithStrength) {
  EXPECT_DOUBLE_EQ(kCurve.clip(30, 2), 30);
  EXPECT_DOUBLE_EQ(kCurve.clip(300, 2), 100);
  EXPECT_DOUBLE_EQ(kCurve.clip(-300, -8), -50);
  EXPECT_DOUBLE_EQ(kCurve.clip(300, 8, 0.8), 40);
  EXPECT_DOUBLE_EQ(kCurve.clip(-300, 8, 0.8), -80);
}

TEST(PdTorques, ExplicitLawWithScales) {
  PdActuatorSet set{Eigen::Vector2d(100, 50), Eigen::Vector2d(2, 1), {kCurve, kCurve}};
  ActuatorScales s = ActuatorScales::ones(2);
  const Eigen::VectorXd tau =
      pd_torques(set, s, Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(0.0, 0.2), Eigen::Vector2d(1, -1));
  EXPECT_DOUBLE_EQ(tau[0], 100 * 0.1 - 2 * 1);
  EXPECT_DOUBLE_EQ(tau[1], 50 * -0.2 + 1 * 1);
  s.kp[0] = 1.2;
  s.kd[0] = 0.8;
  EXPECT_DOUBLE_EQ(pd_torques(set, s, Eigen::Vector2d(0.1, 0), Eigen::Vector2d(0, 0.2),
                              Eigen::Vector2d(1, -1))[0],
                   1.2 * 100 * 0.1 - 0.8 * 2 * 1);
}

// Waist yaw of the fixed-base DR02 without gravity, commanded far away: the PD torque saturates
// at every step, so the applied torque is the envelope's at the current speed.
void run_saturation(double strength) {
  const RobotAsset& asset = testing_robots::dr02();
  PhysicsSettings settings;
  settings.gravity_W = Eigen::Vector3d::Zero();
  PhysicsWorld world(settings);
  BuildOptions o = standing_build_options(asset, settings.dt);
  o.fixed_base = true;
  const int action = 12;  // waist_yaw_joint
  ASSERT_EQ(asset.config.driven_joints[action].name, "waist_yaw_joint");
  const int dof = asset.driven_dofs[action];
  o.q[dof] = -2.4;
  SimRobot robot(asset.model, world.world(), o);
  const TorqueSpeedCurve& curve = asset.actuators.curves[action];
  ActuatorScales scales = ActuatorScales::ones(asset.num_actions());
  scales.strength[action] = strength;
  Eigen::VectorXd target = asset.default_action_q;
  target[action] = 2.6;  // the upper limit: the PD error stays huge throughout
  double top_speed = 0;
  int saturated_steps = 0;
  for (int s = 0; s < 120 && robot.joint_position(dof) < 2.0; ++s) {
    const double qd = robot.joint_velocity(dof);
    const Eigen::VectorXd tau = apply_pd(asset, scales, target, &robot);
    EXPECT_NEAR(tau[action], strength * curve.max_torque(1.0, qd), 1e-9) << "step " << s;
    ++saturated_steps;
    world.step();
    top_speed = std::max(top_speed, robot.joint_velocity(dof));
  }
  EXPECT_GT(saturated_steps, 20);
  // it accelerates past the knee of the curve and approaches, never exceeds, max_speed
  EXPECT_GT(top_speed, curve.knee_speed + 0.5 * (curve.max_speed - curve.knee_speed));
  EXPECT_LT(top_speed, curve.max_speed);
}

TEST(TorqueSaturation, FollowsTheConfiguredCurveInSimulation) { run_saturation(1.0); }
TEST(TorqueSaturation, MotorStrengthScalesTheCurve) { run_saturation(0.7); }

}  // namespace
}  // namespace unipoint
