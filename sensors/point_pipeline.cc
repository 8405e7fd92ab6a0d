#include "sensors/point_pipeline.h"

#include "sensors/point_simd.h"

namespace unipoint {

PointPipelineConfig read_point_pipeline_config(const ConfigNode& node) {
  PointPipelineConfig cfg;
  MapReader r(node);
  if (auto crop = r.child("crop_box")) cfg.crop_B = read_crop_box(*crop, cfg.crop_B);
  r.read("voxel_m", &cfg.voxel_m);
  int k = static_cast<int>(cfg.tokens_per_frame), g = static_cast<int>(cfg.frames);
  r.read("tokens_per_frame", &k);
  r.read("frames", &g);
  r.finish();
  if (!(cfg.voxel_m > 0.0f)) node.fail_key("voxel_m", "expected a positive voxel size in metres");
  if (k <= 0) node.fail_key("tokens_per_frame", "expected a positive integer");
  if (g <= 0) node.fail_key("frames", "expected a positive integer");
  cfg.tokens_per_frame = static_cast<std::size_t>(k);
  cfg.frames = static_cast<std::size_t>(g);
  // reject a voxel size that does not tile the box here, where the message can name the key
  try {
    VoxelGrid probe(cfg.crop_B, cfg.voxel_m);
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
  return cfg;
}

PointPipeline::PointPipeline(const PointPipelineConfig& config)
    : config_(config),
      grid_(config.crop_B, config.voxel_m),
      stack_(config.frames, config.tokens_per_frame) {
  frame_.points_B.resize(config.tokens_per_frame);
  scratch_.reserve(static_cast<std::size_t>(grid_.dims().prod()));
}

void PointPipeline::reset() { stack_.reset(); }

std::size_t PointPipeline::push_frame(const PointCloud& cloud_B, RandomEngine& rng) {
  grid_.clear();
  grid_.add(cloud_B.points);
  return end_frame(rng);
}

std::size_t PointPipeline::push_frames(std::span<const SensorFrameView> frames, const BoxB& torso_B,
                                       RandomEngine& rng) {
  grid_.clear();
  const VoxelGrid::Adder grid = grid_.adder();
#if UNIPOINT_VOXEL_SSE2
  // torso-box points go to the grid's sink: no branch per point
  const simd::Box torso(torso_B);
  const simd::BoxLanes torso4(torso_B);
  const __m128 all = _mm_castsi128_ps(_mm_set1_epi32(-1)), ones = _mm_set1_ps(1.0f);
  for (const SensorFrameView& f : frames) {
    const simd::Pose pose(f.T_BS);
    const simd::PoseLanes pose4(f.T_BS);
    const Point* pts = f.points_S.data();
    const std::size_t n = f.points_S.size();
    std::size_t i = 0;
    if (grid.wide()) {
      // four points at a time: x, y, z as lanes for the pose, the torso and crop tests and the
      // cell index, then back to (x, y, z, 1) vectors for the cell sums
      for (; i + 4 <= n; i += 4) {
        __m128 x = _mm_loadu_ps(pts[i].p.data()), y = _mm_loadu_ps(pts[i + 1].p.data());
        __m128 z = _mm_loadu_ps(pts[i + 2].p.data()), w = _mm_loadu_ps(pts[i + 3].p.data());
        _MM_TRANSPOSE4_PS(x, y, z, w);
        const __m128 x_B = pose4.row(0, x, y, z), y_B = pose4.row(1, x, y, z), z_B = pose4.row(2, x, y, z);
        const __m128 keep = _mm_andnot_ps(torso4.contains(x_B, y_B, z_B), all);
        __m128 p[4] = {x_B, y_B, z_B, ones};
        _MM_TRANSPOSE4_PS(p[0], p[1], p[2], p[3]);
        grid.add4(x_B, y_B, z_B, keep, p);
      }
    }
    for (; i < n; ++i) {
      const __m128 p_B = pose.apply(pts[i]);
      grid.add_xyz1(p_B, !torso.contains(p_B));
    }
  }
#else
  for (const SensorFrameView& f : frames) {
    const Eigen::Matrix3f R_BS = f.T_BS.linear();
    const Eigen::Vector3f t_BS = f.T_BS.translation();
    for (const Point& pt : f.points_S) {
      const Eigen::Vector3f p_B = R_BS * pt.p + t_BS;
      if (!torso_B.contains(p_B)) grid.add(p_B);
    }
  }
#endif
  return end_frame(rng);
}

std::size_t PointPipeline::end_frame(RandomEngine& rng) {
  const std::size_t occupied = grid_.occupied().size();
  sample_voxels(grid_, config_.tokens_per_frame, rng, &frame_, &scratch_);
  stack_.push(frame_);
  return occupied;
}

}  // namespace unipoint
