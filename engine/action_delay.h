#pragma once
// From a policy action to joint targets, and the actuation delay. The delay is counted in physics
// substeps (0-40 ms at 5 ms = 0-8 substeps, drawn per episode): the targets computed at control
// step n reach the PD actuators `delay` substeps after that step's first substep, and until then
// the previous targets hold — a transport delay, as on the robot's bus.

#include <Eigen/Core>

#include <deque>

namespace unipoint {

// clip -> x scale -> residual on the default stance -> joint position limits.
Eigen::VectorXd action_to_joint_targets(const Eigen::VectorXd& action, double clip, double scale,
                                        const Eigen::VectorXd& default_q,
                                        const Eigen::VectorXd& q_min, const Eigen::VectorXd& q_max);

class ActionDelayBuffer {
 public:
  ActionDelayBuffer() = default;
  // `initial` is what the actuators see before the first target arrives (the default stance).
  void reset(int delay_substeps, const Eigen::VectorXd& initial);
  // Queues targets computed at physics substep `substep` (the control step's first substep).
  void push(long substep, const Eigen::VectorXd& targets);
  // The targets in force at physics substep `substep` (call with non-decreasing substeps).
  const Eigen::VectorXd& at(long substep);
  int delay_substeps() const { return delay_; }

 private:
  int delay_ = 0;
  Eigen::VectorXd current_;
  std::deque<std::pair<long, Eigen::VectorXd>> pending_;  // (substep it takes effect, targets)
};

}  // namespace unipoint
