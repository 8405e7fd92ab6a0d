#include "sensors/point_pipeline.h"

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
  if (!(cfg.voxel_m > 0.0f)) r.child("voxel_m")->fail("expected a positive voxel size in metres");
  if (k <= 0) r.child("tokens_per_frame")->fail("expected a positive integer");
  if (g <= 0) r.child("frames")->fail("expected a positive integer");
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
  for (const SensorFrameView& f : frames) {
    const Eigen::Matrix3f R_BS = f.T_BS.linear();
    const Eigen::Vector3f t_BS = f.T_BS.translation();
    for (const Point& pt : f.points_S) {
      const Eigen::Vector3f p_B = R_BS * pt.p + t_BS;
      if (!torso_B.contains(p_B)) grid_.add(p_B);
    }
  }
  return end_frame(rng);
}

std::size_t PointPipeline::end_frame(RandomEngine& rng) {
  const std::size_t occupied = grid_.occupied().size();
  sample_voxels(grid_, config_.tokens_per_frame, rng, &frame_, &scratch_);
  stack_.push(frame_);
  return occupied;
}

}  // namespace unipoint
