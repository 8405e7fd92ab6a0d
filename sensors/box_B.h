#pragma once
// Axis-aligned boxes in the robot's base frame: the policy's crop box and the torso box whose
// points (the robot's own body) the pipeline removes.

#include <Eigen/Core>

#include "core/config_yaml.h"

namespace unipoint {

// Half-open box [min, max) per axis, in the base frame B (x forward, y left, z up), metres.
struct BoxB {
  Eigen::Vector3f min_B = Eigen::Vector3f::Zero();
  Eigen::Vector3f max_B = Eigen::Vector3f::Zero();

  bool contains(const Eigen::Vector3f& p_B) const {
    return (p_B.array() >= min_B.array()).all() && (p_B.array() < max_B.array()).all();
  }
  Eigen::Vector3f extent() const { return max_B - min_B; }
};

// The paper's crop box: 1.3 m ahead, 1.1 m behind, 0.7 m to each side, 1.4 m below and 0.2 m above
// the base origin.
inline BoxB paper_crop_box_B() {
  return BoxB{Eigen::Vector3f(-1.1f, -0.7f, -1.4f), Eigen::Vector3f(1.3f, 0.7f, 0.2f)};
}

// Reads {ahead, behind, side, below, above} (all metres, non-negative; absent keys keep the
// values of `defaults`) and throws ConfigError on anything else.
BoxB read_crop_box(const ConfigNode& node, const BoxB& defaults);

}  // namespace unipoint
