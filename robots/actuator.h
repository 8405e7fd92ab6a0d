#pragma once
// Joint actuators: explicit PD torque  tau = kp (q* - q) - kd qd,  clipped by a torque–speed curve
// scaled by a motor-strength factor. Pure functions on arrays of the driven joints.

#include <Eigen/Core>

#include <vector>

namespace unipoint {

// The torque envelope of a motor + gearbox: the full peak torque up to `knee_speed`, then falling
// linearly to zero at `max_speed` while the motor drives (torque and velocity of the same sign);
// braking (opposite signs) may always use the peak torque.
struct TorqueSpeedCurve {
  double peak_torque = 0;  // N m
  double knee_speed = 0;   // rad/s
  double max_speed = 0;    // rad/s, > knee_speed

  // The largest |torque| allowed for a torque of sign sign(tau) at joint speed qd.
  double max_torque(double tau, double qd) const;
  // tau clipped to the envelope scaled by `strength` (1 = nominal).
  double clip(double tau, double qd, double strength = 1.0) const;
};

// PD gains and envelope of every driven joint (arrays in action order).
struct PdActuatorSet {
  Eigen::VectorXd kp;                    // N m/rad        (n)
  Eigen::VectorXd kd;                    // N m s/rad      (n)
  std::vector<TorqueSpeedCurve> curves;  //                (n)

  int size() const { return static_cast<int>(kp.size()); }
};

// Per-episode scales of the domain randomization (ones when off).
struct ActuatorScales {
  Eigen::VectorXd kp;        // (n)
  Eigen::VectorXd kd;        // (n)
  Eigen::VectorXd strength;  // (n)
  static ActuatorScales ones(int n);
};

// tau = clip(kp_s kp (q* - q) - kd_s kd qd) for every driven joint.
Eigen::VectorXd pd_torques(const PdActuatorSet& set, const ActuatorScales& scales,
                           const Eigen::VectorXd& q_target, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd);

}  // namespace unipoint
