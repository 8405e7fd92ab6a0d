#include "sensors/point_fusion.h"

#include "sensors/point_simd.h"

namespace unipoint {

std::size_t fuse_to_base(std::span<const SensorFrameView> frames, const BoxB& torso_B,
                         PointCloud* cloud_B) {
  std::size_t total = 0;
  for (const SensorFrameView& f : frames) total += f.points_S.size();
  std::size_t dropped = 0;
  cloud_B->points.reserve(cloud_B->points.size() + total);
#if UNIPOINT_VOXEL_SSE2
  // (a four-lane version of this loop, as in PointPipeline::push_frames, ran more instructions
  // under callgrind: the output is one 20-byte Point per kept point either way)
  const simd::Box torso(torso_B);
  for (const SensorFrameView& f : frames) {
    const simd::Pose pose(f.T_BS);
    for (const Point& pt : f.points_S) {
      const __m128 p_B = pose.apply(pt);
      if (torso.contains(p_B)) {
        ++dropped;
        continue;
      }
      Point& out = cloud_B->points.emplace_back();
      _mm_storeu_ps(out.p.data(), p_B);  // x, y, z and a 1 where time_s goes, overwritten next
      out.time_s = pt.time_s;
      out.source = pt.source;
    }
  }
#else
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
#endif
  return dropped;
}

}  // namespace unipoint
