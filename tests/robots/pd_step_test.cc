// A PD step on one joint settles to its target with the time constant and frequency of the
// analytic second-order system I qdd + kd qd + kp (q - q*) = 0, where I is the inertia of the
// moving subtree about the joint axis plus the armature, computed here from the model alone.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/robots/robot_test_util.h"

namespace unipoint {
namespace {

// Inertia about a joint axis of every body in the subtree of `body`, at body poses X (world),
// with the armature the builder lumps into each descendant body about its own joint axis.
double subtree_inertia(const RobotModel& m, const std::vector<Eigen::Isometry3d>& X, int body,
                       const Eigen::VectorXd& armature) {
  const Eigen::Vector3d axis_W = X[body].linear() * m.bodies()[body].axis_J;
  const Eigen::Vector3d p_W = X[body].translation();  // the joint origin is the body origin
  double I = 0;
  for (int b = 0; b < static_cast<int>(m.bodies().size()); ++b) {
    int a = b;
    while (a > 0 && a != body) a = m.bodies()[a].parent_body;
    if (a != body) continue;
    const BodyInfo& info = m.bodies()[b];
    const Eigen::Matrix3d R = X[b].linear();
    const Eigen::Vector3d r = X[b] * info.com_B - p_W;
    const Eigen::Vector3d r_perp = r - r.dot(axis_W) * axis_W;
    I += axis_W.dot(R * info.I_com_B * R.transpose() * axis_W) + info.mass * r_perp.squaredNorm();
    if (b != body) {
      const double c = axis_W.dot(R * info.axis_J);
      I += armature[b - 1] * c * c;
    }
  }
  return I;
}

// Left hip pitch of the fixed-base robot without gravity: its subtree (the leg) is held by knee
// and ankle gains whose own modes are ~3.5x faster, so the leg swings nearly as one rigid body.
// (The waist is a poor choice: the PD-held arms resonate with it.)
TEST(PdStep, HipPitchSettlesWithTheAnalyticTimeConstant) {
  const RobotAsset& asset = testing_robots::dr02();
  const int action = 0;
  ASSERT_EQ(asset.config.driven_joints[action].name, "left_hip_pitch_joint");
  const int dof = asset.driven_dofs[action];
  PhysicsSettings settings;
  settings.gravity_W = Eigen::Vector3d::Zero();
  PhysicsWorld world(settings);
  BuildOptions o = standing_build_options(asset, settings.dt);
  o.fixed_base = true;
  SimRobot robot(asset.model, world.world(), o);

  const auto X = asset.model->forward_kinematics(asset.default_q, o.X_WB);
  const double I = subtree_inertia(*asset.model, X, dof + 1, asset.armature) + asset.armature[dof];
  const double kp = asset.actuators.kp[action], kd = asset.actuators.kd[action];
  const double sigma = kd / (2 * I);                    // envelope decay rate, 1/s
  const double wd = std::sqrt(kp / I - sigma * sigma);  // damped frequency, rad/s
  ASSERT_GT(kp / I, sigma * sigma) << "this check expects an underdamped joint";
  const double step = 0.3;  // rad; kp * step stays below the peak torque: no saturation

  Eigen::VectorXd target = asset.default_action_q;
  target[action] += step;
  const ActuatorScales ones = ActuatorScales::ones(asset.num_actions());
  const double dt = settings.dt;
  const int n = static_cast<int>(std::lround(6.0 / sigma / dt));  // six time constants
  std::vector<double> err(n + 1);
  const double q_final = target[action];
  err[0] = robot.joint_position(dof) - q_final;
  double worst_model_error = 0;
  for (int s = 1; s <= n; ++s) {
    apply_pd(asset, ones, target, &robot);
    world.step();
    err[s] = robot.joint_position(dof) - q_final;
    const double t = s * dt;
    const double analytic = -step * std::exp(-sigma * t) * (std::cos(wd * t) + sigma / wd * std::sin(wd * t));
    worst_model_error = std::max(worst_model_error, std::abs(err[s] - analytic));
  }
  // the whole trajectory follows the analytic response (the slack covers the phase that a ~1 %
  // frequency difference — leg flex, explicit integration — accumulates over several periods)
  EXPECT_LT(worst_model_error, 0.08 * step);
  // measured decay rate and frequency from successive extrema of the error
  std::vector<int> peaks;
  for (int s = 1; s < n; ++s)
    if (std::abs(err[s]) > std::abs(err[s - 1]) && std::abs(err[s]) >= std::abs(err[s + 1]) &&
        std::abs(err[s]) > 0.01 * step)
      peaks.push_back(s);
  ASSERT_GE(peaks.size(), 3u);
  const double half_periods = static_cast<double>(peaks.size() - 1);
  const double t_span = (peaks.back() - peaks.front()) * dt;
  const double measured_wd = M_PI * half_periods / t_span;
  const double measured_sigma = std::log(std::abs(err[peaks.front()]) / std::abs(err[peaks.back()])) / t_span;
  RecordProperty("expected_time_constant_s", std::to_string(1 / sigma));
  RecordProperty("measured_time_constant_s", std::to_string(1 / measured_sigma));
  EXPECT_NEAR(measured_sigma, sigma, 0.1 * sigma);
  EXPECT_NEAR(measured_wd, wd, 0.05 * wd);
  // settled: within 2 % of the step after six time constants
  EXPECT_LT(std::abs(err[n]), 0.02 * step);
}

}  // namespace
}  // namespace unipoint
