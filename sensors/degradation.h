#pragma once
// Perception degradation operators, composable, each drawing from its own random stream so that
// switching one on or off leaves the others' draws unchanged. The paper's training values are the
// defaults (noise 0.02 m, dropout 4%, outliers 4%, 0-1 frame lag). The same dropout operator gives
// the test-time point-loss levels of the degradation sweep.
//
// The operators act on what the policy can see: the points inside the crop box and those near
// enough to it (within 4 noise sigmas, DegradationConfig::reach_m()) for the point noise to carry
// them in. Points farther out are left as the sensors measured them, with no draws: they can
// never reach the tokens, and so the draws, and every degraded point, are the same whether a
// frame was cast in full or crop-aware (which does not return those points). The outliers are a
// fraction of each source's points inside the crop box after dropout and noise, for the same
// reason: counting every point of a frame would give full casting (which also returns everything
// outside the box) more outliers per cropped point than crop-aware casting; counted in the box,
// "4% outliers" means 4 outliers per 100 points the policy sees, in either mode.

#include <array>
#include <optional>

#include "core/config_yaml.h"
#include "core/random_stream.h"
#include "sensors/box_B.h"
#include "sensors/point_cloud.h"

namespace unipoint {

struct DegradationConfig {
  float noise_sigma_m = 0.02f;     // isotropic Gaussian per point
  float dropout = 0.04f;           // probability each point is removed
  float outlier_fraction = 0.04f;  // outliers per source, a fraction of its points in the crop box
  int max_frame_lag = 1;           // per-episode lag drawn uniformly in {0, ..., max}
  bool lidar_off = false;          // whole-modality failures
  bool camera_front_off = false;
  bool camera_rear_off = false;
  // partial LiDAR occlusion: points whose sensor-frame azimuth lies in this sector are removed
  float lidar_blocked_center_deg = 0.0f;
  float lidar_blocked_width_deg = 0.0f;  // 0 = no blocked sector; 360 = LiDAR fully covered

  bool source_off(PointSource s) const;
  // How far outside the crop box a point can be and still be noised into it: 4 sigma. Beyond
  // this the operators leave points alone (see above); a point beyond it would enter the box with
  // odds of 3e-5, and those it would land in are the box's outermost voxels.
  float reach_m() const { return 4.0f * noise_sigma_m; }
  // Whether the operators act on p_B (inside the crop box grown by reach_m()).
  bool in_reach(const BoxB& crop_B, const Eigen::Vector3f& p_B) const {
    return (p_B.array() >= crop_B.min_B.array() - reach_m()).all() &&
           (p_B.array() < crop_B.max_B.array() + reach_m()).all();
  }
};

// Reads the keys above (same names); unknown keys and out-of-range values are errors.
DegradationConfig read_degradation_config(const ConfigNode& node);

// `h` folded with every field of `d` (mix64): what a benchmark's plan fingerprint takes of a
// condition, so that a run resumed with changed degradation values is refused. Next to the
// struct so that a new field is hashed where it is added (a static_assert on its size reminds).
std::uint64_t fold_degradation_fingerprint(std::uint64_t h, const DegradationConfig& d);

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
// Adds round(fraction * n_s) points uniformly inside the crop box for each source s, where n_s is
// the number of points of s inside the crop box, labelled with that source (so a failed modality
// removes its outliers too) and with the latest time of those n_s points.
void add_outliers(float fraction, const BoxB& crop_B, RandomEngine& rng, PointCloud* cloud_B);

// The whole chain on a fused base-frame cloud: failed modalities -> dropout -> noise -> outliers,
// dropout and noise on the points in reach of the crop box only (see above).
void degrade_cloud(const DegradationConfig& config, const BoxB& crop_B, DegradationStreams* rng,
                   PointCloud* cloud_B);

// degrade_cloud() applied point by point while the points stream past (fusion straight into the
// voxel grid, no intermediate cloud): each stream sees the same draws in the same order, so the
// surviving points and the outliers are exactly those of degrade_cloud() on the whole cloud.
class StreamingDegrader {
 public:
  StreamingDegrader(const DegradationConfig& config, const BoxB& crop_B, DegradationStreams* rng)
      : config_(config), crop_B_(crop_B), rng_(rng) {}
  // False when the point is removed (failed modality, dropout); else adds its noise (points out
  // of reach of the crop box: kept as they are, with no draws).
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

}  // namespace unipoint
