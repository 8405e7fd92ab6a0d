#pragma once
// The point pipeline of one environment, run once per policy step: fused base-frame cloud ->
// crop box -> voxel means -> K sampled voxels -> stack of the last G frames -> tokens and mask.

#include <filesystem>

#include "core/config_yaml.h"
#include "core/random_stream.h"
#include "sensors/box_B.h"
#include "sensors/point_fusion.h"
#include "sensors/token_stack.h"
#include "sensors/voxel_grid.h"
#include "sensors/voxel_sampler.h"

namespace unipoint {

// Every default is the paper's value.
struct PointPipelineConfig {
  BoxB crop_B = paper_crop_box_B();
  float voxel_m = 0.1f;               // 0.05 and 0.2 for the ablations
  std::size_t tokens_per_frame = 80;  // K
  std::size_t frames = 5;             // G

  std::size_t token_count() const { return tokens_per_frame * frames; }  // 400
};

// Reads {crop_box: {...}, voxel_m, tokens_per_frame, frames}; unknown keys are errors.
PointPipelineConfig read_point_pipeline_config(const ConfigNode& node);

class PointPipeline {
 public:
  explicit PointPipeline(const PointPipelineConfig& config);

  // Episode reset: empties the frame stack.
  void reset();
  // Voxelizes and samples one fused cloud (base frame) as the newest frame.
  // Returns the number of occupied voxels before sampling.
  std::size_t push_frame(const PointCloud& cloud_B, RandomEngine& rng);
  // The same in three parts, for callers that stream points in (fusion straight into the grid):
  // push_frame(cloud) == begin_frame(); add_point_B(each point); end_frame(rng).
  void begin_frame() { grid_.clear(); }
  void add_point_B(const Eigen::Vector3f& p_B) { grid_.add(p_B); }
  std::size_t end_frame(RandomEngine& rng);
  // Fuses sensor frames (each moved by its T_BS, torso-box points dropped) straight into the
  // grid and pushes the frame: fuse_to_base() + push_frame() without the intermediate cloud.
  std::size_t push_frames(std::span<const SensorFrameView> frames, const BoxB& torso_B,
                          RandomEngine& rng);
  // tokens [G*K*4], mask [G*K].
  void write_tokens(float* tokens, float* mask) const { stack_.write(tokens, mask); }

  const PointPipelineConfig& config() const { return config_; }
  const VoxelGrid& grid() const { return grid_; }

 private:
  PointPipelineConfig config_;
  VoxelGrid grid_;
  TokenStack stack_;
  SampledFrame frame_;
  std::vector<std::uint32_t> scratch_;
};

}  // namespace unipoint
