#include "robots/actuator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace unipoint {

double TorqueSpeedCurve::max_torque(double tau, double qd) const {
  // braking or at rest: the peak (the motor absorbs power up to its current limit)
  if (tau * qd <= 0) return peak_torque;
  const double speed = std::abs(qd);
  if (speed <= knee_speed) return peak_torque;
  if (speed >= max_speed) return 0;
  return peak_torque * (max_speed - speed) / (max_speed - knee_speed);
}

double TorqueSpeedCurve::clip(double tau, double qd, double strength) const {
  const double limit = strength * max_torque(tau, qd);
  return std::clamp(tau, -limit, limit);
}

ActuatorScales ActuatorScales::ones(int n) {
  return {Eigen::VectorXd::Ones(n), Eigen::VectorXd::Ones(n), Eigen::VectorXd::Ones(n)};
}

Eigen::VectorXd pd_torques(const PdActuatorSet& set, const ActuatorScales& scales,
                           const Eigen::VectorXd& q_target, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd) {
  const int n = set.size();
  if (q_target.size() != n || q.size() != n || qd.size() != n || scales.kp.size() != n ||
      scales.kd.size() != n || scales.strength.size() != n)
    throw std::runtime_error("pd_torques: expected arrays of " + std::to_string(n) +
                             " driven joints");
  Eigen::VectorXd tau(n);
  for (int i = 0; i < n; ++i) {
    const double raw = scales.kp[i] * set.kp[i] * (q_target[i] - q[i]) -
                       scales.kd[i] * set.kd[i] * qd[i];
    tau[i] = set.curves[i].clip(raw, qd[i], scales.strength[i]);
  }
  return tau;
}

}  // namespace unipoint
