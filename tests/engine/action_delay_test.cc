#include "engine/action_delay.h"

#include <gtest/gtest.h>

namespace unipoint {
namespace {

TEST(ActionDelay, ClipScaleResidualAndLimits) {
  const Eigen::VectorXd default_q = Eigen::Vector3d(0.1, -0.2, 0.3);
  const Eigen::VectorXd lo = Eigen::Vector3d(-1, -1, 0.0), hi = Eigen::Vector3d(1, 1, 0.5);
  const Eigen::VectorXd a = Eigen::Vector3d(2.0, 1000.0, 1.0);
  const Eigen::VectorXd q = action_to_joint_targets(a, 100.0, 0.25, default_q, lo, hi);
  EXPECT_DOUBLE_EQ(q(0), 0.1 + 0.5);
  EXPECT_DOUBLE_EQ(q(1), 1.0);   // 100 * 0.25 - 0.2 beyond the upper limit
  EXPECT_DOUBLE_EQ(q(2), 0.5);   // 0.55 clipped to the limit
  EXPECT_THROW(action_to_joint_targets(Eigen::VectorXd::Zero(2), 100, 0.25, default_q, lo, hi),
               std::invalid_argument);
}

TEST(ActionDelay, TargetsArriveExactlyTheDelayLater) {
  for (int delay : {0, 1, 3, 8}) {
    ActionDelayBuffer buf;
    buf.reset(delay, Eigen::VectorXd::Constant(1, -1.0));
    // control steps every 4 substeps (50 Hz control, 200 Hz physics), target = step index
    std::vector<double> seen;
    for (long sub = 0; sub < 40; ++sub) {
      if (sub % 4 == 0) buf.push(sub, Eigen::VectorXd::Constant(1, static_cast<double>(sub / 4)));
      seen.push_back(buf.at(sub)(0));
    }
    for (long sub = 0; sub < 40; ++sub) {
      // the newest target pushed at or before sub - delay
      const long source = sub - delay;
      const double expected = source < 0 ? -1.0 : static_cast<double>(source / 4);
      EXPECT_EQ(seen[static_cast<std::size_t>(sub)], expected) << "delay " << delay << " substep " << sub;
    }
  }
}

}  // namespace
}  // namespace unipoint
