#include "sensors/box_B.h"

namespace unipoint {

BoxB read_crop_box(const ConfigNode& node, const BoxB& defaults) {
  MapReader r(node);
  float ahead = defaults.max_B.x(), behind = -defaults.min_B.x();
  float side = defaults.max_B.y(), below = -defaults.min_B.z(), above = defaults.max_B.z();
  r.read("ahead", &ahead);
  r.read("behind", &behind);
  r.read("side", &side);
  r.read("below", &below);
  r.read("above", &above);
  r.finish();
  for (const auto& [name, v] : {std::pair{"ahead", ahead}, {"behind", behind}, {"side", side},
                                {"below", below}, {"above", above}}) {
    if (v < 0.0f) {
      const auto key = node.find(name);
      (key ? *key : node).fail("expected a non-negative distance in metres");
    }
  }
  if (ahead + behind <= 0.0f || 2.0f * side <= 0.0f || below + above <= 0.0f) {
    node.fail("crop box has zero volume");
  }
  return BoxB{Eigen::Vector3f(-behind, -side, -below), Eigen::Vector3f(ahead, side, above)};
}

}  // namespace unipoint
