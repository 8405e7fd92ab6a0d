#pragma once
// Perception degradation operators, composable, each drawing from its own random stream so that
// switching one on or off leaves the others' draws unchanged. The paper's training values are the
// defaults (noise 0.02 m, dropout 4%, outliers 4%, 0-1 frame lag). The same dropout operator gives
// the test-time point-loss levels of the degradation sweep.

#include <array>
#include <deque>
#include <optional>

#include "core/config_yaml.h"
#include "core/random_stream.h"
#include "sensors/box_B.h"
#include "sensors/point_cloud.h"

namespace unipoint {

struct DegradationConfig {
  float noise_sigma_m = 0.02f;     // isotropic Gaussian per point
  float dropout = 0.04f;           // probability each point is removed
  float outlier_fraction = 0.04f;  // outliers added per source, as a fraction of its points
  int max_frame_lag = 1;           // per-episode lag drawn uniformly in {0, ..., max}
  bool lidar_off = false;          // whole-modality failures
  bool camera_front_off = false;
  bool camera_rear_off = false;
  // partial LiDAR occlusion: points whose sensor-frame azimuth lies in this sector are removed
  float lidar_blocked_center_deg = 0.0f;
  float lidar_blocked_width_deg = 0.0f;  // 0 = no blocked sector; 360 = LiDAR fully covered

  bool source_off(PointSource s) const;
};

// Reads the keys above (same names); unknown keys and out-of-range values are errors.
DegradationConfig read_degradation_config(const ConfigNode& node);

// The streams of one episode's degradation.
struct DegradationStreams {
  RandomEngine noise, dropout, outliers;
  static DegradationStreams make(std::uint64_t run_seed, std::uint64_t env, std::uint64_t episode);
};

// Removes every point of `source`.
void remove_source(PointSource source, PointCloud* cloud);
// Removes sensor-frame points whose azimuth atan2(y, x) is within width/2 of center.
void remove_azimuth_sector(float center_deg, float width_deg, std::vector<Point>* points_S);
// Removes each point independently with probability p.
void apply_dropout(float p, RandomEngine& rng, PointCloud* cloud);
// Adds N(0, sigma^2) to each coordinate of each point.
void apply_noise(float sigma_m, RandomEngine& rng, PointCloud* cloud);
// Adds round(fraction * n_s) points uniformly inside the crop box for each source s present,
// labelled with that source (so a failed modality removes its outliers too).
void add_outliers(float fraction, const BoxB& crop_B, RandomEngine& rng, PointCloud* cloud_B);

// The whole chain on a fused base-frame cloud: failed modalities -> dropout -> noise -> outliers.
void degrade_cloud(const DegradationConfig& config, const BoxB& crop_B, DegradationStreams* rng,
                   PointCloud* cloud_B);

// degrade_cloud() applied point by point while the points stream past (fusion straight into the
// voxel grid, no intermediate cloud): each stream sees the same draws in the same order, so the
// surviving points and the outliers are exactly those of degrade_cloud() on the whole cloud.
class StreamingDegrader {
 public:
  StreamingDegrader(const DegradationConfig& config, const BoxB& crop_B, DegradationStreams* rng)
      : config_(config), crop_B_(crop_B), rng_(rng) {}
  // False when the point is removed (failed modality, dropout); else adds its noise.
  bool apply(Point* p);
  // The outliers for the points kept so far, in degrade_cloud()'s order.
  void outliers(std::vector<Point>* out);

 private:
  const DegradationConfig& config_;
  const BoxB& crop_B_;
  DegradationStreams* rng_;
  std::array<std::size_t, 4> per_source_{};
  std::array<float, 4> latest_time_{};
};

// 0-1 frame buffer lag of one sensor: push every completed frame, read the one `lag` frames old.
class FrameLagBuffer {
 public:
  explicit FrameLagBuffer(int max_lag = 1) : max_lag_(max_lag) {}
  void reset() { frames_.clear(); }
  void push(std::vector<Point> frame);
  // The frame `lag` pushes before the newest (0 = newest); nullptr until enough have arrived.
  const std::vector<Point>* get(int lag) const;

 private:
  int max_lag_;
  std::deque<std::vector<Point>> frames_;  // newest at the back, at most max_lag + 1
};

}  // namespace unipoint
