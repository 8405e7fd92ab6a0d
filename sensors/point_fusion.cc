#include "sensors/point_fusion.h"

namespace unipoint {

std::size_t fuse_to_base(std::span<const SensorFrameView> frames, const BoxB& torso_B,
                         PointCloud* cloud_B) {
  std::size_t dropped = 0;
  for (const SensorFrameView& f : frames) {
    const Eigen::Matrix3f R_BS = f.T_BS.linear();
    const Eigen::Vector3f t_BS = f.T_BS.translation();
    for (const Point& pt : f.points_S) {
      const Eigen::Vector3f p_B = R_BS * pt.p + t_BS;
      if (torso_B.contains(p_B)) {
        ++dropped;
        continue;
      }
      cloud_B->points.push_back(Point{p_B, pt.time_s, pt.source});
    }
  }
  return dropped;
}

}  // namespace unipoint
