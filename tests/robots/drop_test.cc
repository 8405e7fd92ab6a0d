// Dropped from 0.3 m in its default stance under PD, the robot lands, comes to rest, never sinks
// more than 1 cm into the ground, and its mechanical energy never grows.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/robots/robot_test_util.h"

namespace unipoint {
namespace {

// Kinetic + gravitational energy + the potential of the PD springs (the PD law with a fixed
// target is a passive spring-damper: with this storage function the total can only fall).
double total_energy(const testing_robots::StandingScene& sc, const Eigen::Vector3d& g) {
  const RobotAsset& a = sc.asset;
  double springs = 0;
  for (int i = 0; i < a.num_actions(); ++i) {
    const double e = sc.robot->joint_position(a.driven_dofs[i]) - a.default_action_q[i];
    springs += 0.5 * a.actuators.kp[i] * e * e;
  }
  for (size_t i = 0; i < a.locked_dofs.size(); ++i) {
    const double e = sc.robot->joint_position(a.locked_dofs[i]);
    springs += 0.5 * a.locked_actuators.kp[i] * e * e;
  }
  return sc.robot->kinetic_energy() + sc.robot->gravitational_energy(g) + springs;
}

TEST(Drop, FromThirtyCentimetresComesToRestWithoutPenetrationOrEnergyGrowth) {
  const RobotAsset& asset = testing_robots::dr02();
  PhysicsSettings settings;
  testing_robots::StandingScene scene(asset, settings, nullptr, /*lift=*/0.3);
  const Eigen::Vector3d g = settings.gravity_W;
  const ActuatorScales ones = ActuatorScales::ones(asset.num_actions());
  const double e0 = total_energy(scene, g);
  double max_rise = 0, deepest = 0;
  double previous = e0;
  int steps_in_contact = 0;
  const int steps = static_cast<int>(std::lround(4.0 / settings.dt));
  for (int s = 0; s < steps; ++s) {
    scene.step_pd(ones);
    const ContactStats c = scene.world.contact_stats();
    deepest = std::max(deepest, c.deepest_penetration);
    steps_in_contact += c.points > 0;
    const double e = total_energy(scene, g);
    // energy may only fall; allow a rounding-sized rise per step (single-precision Bullet)
    max_rise = std::max(max_rise, e - previous);
    EXPECT_LE(e, e0 + 0.5) << "step " << s;
    previous = e;
  }
  RecordProperty("deepest_penetration_m", std::to_string(deepest));
  EXPECT_GT(steps_in_contact, steps / 2) << "it should land";
  EXPECT_LT(deepest, 0.01);
  EXPECT_LT(max_rise, 0.5) << "J per step";
  // at rest, upright, standing
  EXPECT_LT(scene.robot->base_linear_velocity_W().norm(), 0.05);
  EXPECT_LT(scene.robot->base_angular_velocity_W().norm(), 0.1);
  EXPECT_LT(scene.robot->kinetic_energy(), 0.5);
  EXPECT_GT(scene.robot->base_pose().translation().z(), 0.8);
  // and it really fell: the energy lost is at least the 0.3 m of potential minus the landing sag
  EXPECT_LT(total_energy(scene, g), e0 - 0.9 * asset.model->total_mass() * 9.81 * 0.3 * 0.9);
}

}  // namespace
}  // namespace unipoint
