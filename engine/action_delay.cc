#include "engine/action_delay.h"

#include <stdexcept>

namespace unipoint {

Eigen::VectorXd action_to_joint_targets(const Eigen::VectorXd& action, double clip, double scale,
                                        const Eigen::VectorXd& default_q,
                                        const Eigen::VectorXd& q_min, const Eigen::VectorXd& q_max) {
  if (action.size() != default_q.size() || q_min.size() != default_q.size() ||
      q_max.size() != default_q.size()) {
    throw std::invalid_argument("action_to_joint_targets: expected " +
                                std::to_string(default_q.size()) + " actions, got " +
                                std::to_string(action.size()));
  }
  const Eigen::VectorXd clipped = action.cwiseMax(-clip).cwiseMin(clip);
  return (default_q + scale * clipped).cwiseMax(q_min).cwiseMin(q_max);
}

void ActionDelayBuffer::reset(int delay_substeps, const Eigen::VectorXd& initial) {
  if (delay_substeps < 0) throw std::invalid_argument("action delay must be >= 0 substeps");
  delay_ = delay_substeps;
  current_ = initial;
  pending_.clear();
}

void ActionDelayBuffer::push(long substep, const Eigen::VectorXd& targets) {
  pending_.emplace_back(substep + delay_, targets);
}

const Eigen::VectorXd& ActionDelayBuffer::at(long substep) {
  while (!pending_.empty() && pending_.front().first <= substep) {
    current_ = std::move(pending_.front().second);
    pending_.pop_front();
  }
  return current_;
}

}  // namespace unipoint
