// Domain-randomization draws: the paper's ranges, reproducible from the seed, and each hook has
// its effect on the built robot or the torques.

#include <gtest/gtest.h>

#include "tests/robots/robot_test_util.h"

namespace unipoint {
namespace {

TEST(DomainRandomization, DrawsLieInTheConfiguredRangesAndRepeatWithTheSeed) {
  const RobotAsset& asset = testing_robots::dr02();
  const RandomizationRanges& r = asset.config.randomization;
  EXPECT_DOUBLE_EQ(r.kp_scale.lo, 0.8);
  EXPECT_DOUBLE_EQ(r.kp_scale.hi, 1.2);
  EXPECT_DOUBLE_EQ(r.link_mass_scale.lo, 0.9);
  EXPECT_DOUBLE_EQ(r.friction.lo, 0.3);
  EXPECT_DOUBLE_EQ(r.friction.hi, 1.1);
  const int na = asset.num_actions(), nb = static_cast<int>(asset.model->bodies().size());
  for (std::uint64_t episode = 0; episode < 50; ++episode) {
    RandomEngine rng = make_stream(3, 1, episode, StreamPurpose::kDomainRandomization);
    const RandomizationSample s = draw_randomization(r, na, nb, rng);
    EXPECT_GE(s.kp_scale.minCoeff(), 0.8);
    EXPECT_LT(s.kp_scale.maxCoeff(), 1.2);
    EXPECT_GE(s.kd_scale.minCoeff(), 0.8);
    EXPECT_GE(s.motor_strength.minCoeff(), r.motor_strength.lo);
    EXPECT_GE(s.body_mass_scale.minCoeff(), 0.9);
    EXPECT_LT(s.body_mass_scale.maxCoeff(), 1.1);
    EXPECT_GE(s.friction, 0.3);
    EXPECT_LT(s.friction, 1.1);
    EXPECT_LE(s.com_offset_B.cwiseAbs().maxCoeff(), r.com_offset_max_B.maxCoeff());
    RandomEngine again = make_stream(3, 1, episode, StreamPurpose::kDomainRandomization);
    const RandomizationSample t = draw_randomization(r, na, nb, again);
    EXPECT_EQ(s.kp_scale, t.kp_scale);
    EXPECT_EQ(s.body_mass_scale, t.body_mass_scale);
    EXPECT_EQ(s.friction, t.friction);
  }
  RandomEngine a = make_stream(3, 1, 0, StreamPurpose::kDomainRandomization);
  RandomEngine b = make_stream(3, 2, 0, StreamPurpose::kDomainRandomization);
  EXPECT_NE(draw_randomization(r, na, nb, a).kp_scale, draw_randomization(r, na, nb, b).kp_scale);
  RandomizationRanges off = r;
  off.enabled = false;
  RandomEngine c = make_stream(3, 1, 0, StreamPurpose::kDomainRandomization);
  EXPECT_EQ(draw_randomization(off, na, nb, c).kp_scale, Eigen::VectorXd::Ones(na));
}

TEST(DomainRandomization, MassScalesPayloadAndComOffsetReachTheMultibody) {
  const RobotAsset& asset = testing_robots::dr02();
  const int na = asset.num_actions(), nb = static_cast<int>(asset.model->bodies().size());
  RandomEngine rng = make_stream(11, 0, 0, StreamPurpose::kDomainRandomization);
  const RandomizationSample s = draw_randomization(asset.config.randomization, na, nb, rng);
  double expected = s.payload_kg;
  for (int b = 0; b < nb; ++b) expected += s.body_mass_scale[b] * asset.model->bodies()[b].mass;
  PhysicsSettings settings;
  settings.gravity_W = Eigen::Vector3d::Zero();
  PhysicsWorld world(settings);
  BuildOptions o = standing_build_options(asset, settings.dt, &s);
  SimRobot robot(asset.model, world.world(), o);
  EXPECT_NEAR(robot.mass(), expected, 1e-9);
  EXPECT_NE(robot.mass(), asset.model->total_mass());
  // the CoM offset moves the base CoM: gravitational energy changes by m_base g dz
  PhysicsWorld world2(settings);
  BuildOptions nominal = standing_build_options(asset, settings.dt);
  nominal.base_com_offset_B = Eigen::Vector3d(0, 0, 0.02);
  SimRobot shifted(asset.model, world2.world(), nominal);
  PhysicsWorld world3(settings);
  SimRobot plain(asset.model, world3.world(), standing_build_options(asset, settings.dt));
  const Eigen::Vector3d g(0, 0, -9.81);
  EXPECT_NEAR(shifted.gravitational_energy(g) - plain.gravitational_energy(g),
              asset.model->bodies()[0].mass * 9.81 * 0.02, 1e-3);
  // the base pose (the root link frame) is where it was asked to be, CoM offset or not
  EXPECT_NEAR((shifted.base_pose().translation() - plain.base_pose().translation()).norm(), 0, 1e-6);
}

TEST(DomainRandomization, GainAndStrengthScalesChangeTheTorques) {
  const RobotAsset& asset = testing_robots::dr02();
  const int na = asset.num_actions();
  const Eigen::VectorXd q = asset.default_action_q;
  const Eigen::VectorXd target = q + Eigen::VectorXd::Constant(na, 0.01);
  const Eigen::VectorXd qd = Eigen::VectorXd::Constant(na, 0.1);
  ActuatorScales s = ActuatorScales::ones(na);
  const Eigen::VectorXd nominal = pd_torques(asset.actuators, s, target, q, qd);
  s.kp *= 1.2;
  const Eigen::VectorXd stiffer = pd_torques(asset.actuators, s, target, q, qd);
  for (int i = 0; i < na; ++i)
    EXPECT_NEAR(stiffer[i] - nominal[i], 0.2 * asset.actuators.kp[i] * 0.01, 1e-9);
  s = ActuatorScales::ones(na);
  s.strength *= 0.01;  // so weak that every torque saturates
  const Eigen::VectorXd weak = pd_torques(asset.actuators, s, Eigen::VectorXd::Constant(na, 3), q, qd);
  for (int i = 0; i < na; ++i)
    EXPECT_NEAR(weak[i], 0.01 * asset.actuators.curves[i].max_torque(weak[i], qd[i]), 1e-9);
}

TEST(DomainRandomization, FrictionReachesTheColliders) {
  // gravity tilted 20 degrees: feet of friction 0.1 (mu = 0.1 x ground 1 < tan 20) slide at once,
  // feet of friction 1 stick (checked over 0.3 s, before the robot would topple)
  const RobotAsset& asset = testing_robots::dr02();
  for (double mu : {0.1, 1.0}) {
    PhysicsSettings settings;
    const double slope = 20.0 * M_PI / 180;
    settings.gravity_W = Eigen::Vector3d(9.81 * std::sin(slope), 0, -9.81 * std::cos(slope));
    testing_robots::StandingScene scene(asset, settings);
    scene.robot->set_friction(mu);
    const int foot = asset.foot_bodies[0];
    const double x0 = scene.robot->body_poses()[foot].translation().x();
    const ActuatorScales ones = ActuatorScales::ones(asset.num_actions());
    for (int s = 0; s < 60; ++s) scene.step_pd(ones);
    const double slid = scene.robot->body_poses()[foot].translation().x() - x0;
    // sliding: a = g (sin 20 - 0.1 cos 20) = 2.4 m/s^2 -> ~0.1 m in 0.3 s
    if (mu < 0.2)
      EXPECT_GT(slid, 0.05) << "mu " << mu;
    else
      EXPECT_LT(slid, 0.005) << "mu " << mu;
  }
}

}  // namespace
}  // namespace unipoint
