// Same seed and inputs -> bitwise the same trajectory: two worlds built side by side with the
// same domain-randomization draw and the same random action sequence agree in every bit over
// 1,000 physics steps; a different seed gives a different trajectory.

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/random_stream.h"
#include "tests/robots/robot_test_util.h"

namespace unipoint {
namespace {

// Every state double of the robot after each step, concatenated.
std::vector<double> run(std::uint64_t seed, int steps) {
  const RobotAsset& asset = testing_robots::dr02();
  RandomEngine dr_rng = make_stream(seed, 0, 0, StreamPurpose::kDomainRandomization);
  const RandomizationSample dr = draw_randomization(asset.config.randomization, asset.num_actions(),
                                                    static_cast<int>(asset.model->bodies().size()),
                                                    dr_rng);
  PhysicsSettings settings;
  testing_robots::StandingScene scene(asset, settings, &dr);
  const ActuatorScales scales{dr.kp_scale, dr.kd_scale, dr.motor_strength};
  RandomEngine action_rng = make_stream(seed, 0, 0, StreamPurpose::kGeneric);
  std::vector<double> trace;
  Eigen::VectorXd target = asset.default_action_q;
  for (int s = 0; s < steps; ++s) {
    // a new action every 4 physics steps (50 Hz control), residual on the stance
    if (s % 4 == 0)
      for (int i = 0; i < asset.num_actions(); ++i)
        target[i] = asset.default_action_q[i] +
                    asset.config.action_scale * uniform(action_rng, -0.3, 0.3);
    apply_pd(asset, scales, target, scene.robot.get());
    scene.world.step();
    const Eigen::Isometry3d X = scene.robot->base_pose();
    const Eigen::VectorXd q = scene.robot->joint_positions();
    const Eigen::VectorXd qd = scene.robot->joint_velocities();
    trace.insert(trace.end(), X.data(), X.data() + 16);
    trace.insert(trace.end(), q.data(), q.data() + q.size());
    trace.insert(trace.end(), qd.data(), qd.data() + qd.size());
    const Eigen::Vector3d v = scene.robot->base_linear_velocity_W();
    trace.insert(trace.end(), v.data(), v.data() + 3);
  }
  return trace;
}

TEST(Determinism, SameSeedAndInputsGiveBitwiseTheSameTrajectory) {
  const std::vector<double> a = run(7, 1000);
  const std::vector<double> b = run(7, 1000);
  ASSERT_EQ(a.size(), b.size());
  size_t first_diff = a.size();
  for (size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) {
      first_diff = i;
      break;
    }
  EXPECT_EQ(first_diff, a.size()) << "first differing value at index " << first_diff;
  // the inputs matter: another seed gives another trajectory
  const std::vector<double> c = run(8, 1000);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace unipoint
