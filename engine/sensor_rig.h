#pragma once
// The robot's exteroception inside an episode: the head JT128 swept over physics substeps and the
// two torso D435i cameras at 60 Hz, cast into the terrain's Embree scene, degraded, fused into the
// base frame and turned into the policy's point tokens (and the depth-CNN baseline's images).
//
// Rotational sweep: every LiDAR ray carries its firing time; each physics substep casts exactly
// the rays whose time falls inside it, from the head pose at that substep, and the frame's points
// stay in the sensor frame of their own capture. At the frame's end they are moved to the base
// frame with the head's mount pose of that moment — no motion compensation, as on the robot — so
// a moving robot sees the world sheared by its own motion during the sweep.
//
// Not modelled yet: self-occlusion by the robot's own links (rays pass through the robot).

#include <Eigen/Geometry>

#include <memory>
#include <vector>

#include "core/random_stream.h"
#include "sensors/camera_d435i.h"
#include "sensors/degradation.h"
#include "sensors/lidar_jt128.h"
#include "sensors/point_pipeline.h"
#include "terrains/embree_scene.h"

namespace unipoint {

struct SensorRigConfig {
  bool lidar = true;
  bool cameras = true;
  Jt128Config jt128;
  D435iConfig d435i;
  DegradationConfig degradation;  // the paper's training setting
  PointPipelineConfig pipeline;
};

class SensorRig {
 public:
  explicit SensorRig(const SensorRigConfig& config);

  // New episode: calibration jitter, lags and every noise stream from the episode's seeds.
  void reset(std::uint64_t run_seed, std::uint64_t env, std::uint64_t episode);
  // After physics substep [t0, t1): casts the LiDAR rays fired in it and any camera frame due in
  // it. Poses are of each sensor frame in the world (W) and in the base (B), at t1.
  void on_substep(double t0_s, double t1_s, const EmbreeScene& terrain,
                  const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_W_lidar,
                  const Eigen::Isometry3d& X_W_front, const Eigen::Isometry3d& X_W_rear);
  // At the end of a control step: fuses the latest completed frames (after their lag), degrades,
  // and pushes one frame of tokens. `torso_B` is the robot's own box, dropped first.
  void end_control_step(const BoxB& torso_B);

  void write_tokens(float* tokens, float* mask) const { pipeline_.write_tokens(tokens, mask); }
  // The latest camera depth image (m, 0 invalid), `camera` 0 front, 1 rear; empty before the first.
  const DepthImage& depth(int camera) const { return depth_[static_cast<std::size_t>(camera)]; }
  const PointCloud& last_fused_cloud_B() const { return fused_B_; }
  // The newest completed frame of one sensor, in the base frame at that frame's end (nullptr
  // before the first), without degradation.
  const std::vector<Point>* latest_frame_B(PointSource source) const;
  const SensorRigConfig& config() const { return config_; }
  void set_degradation(const DegradationConfig& d) { config_.degradation = d; }
  std::size_t rays_cast() const { return rays_cast_; }

 private:
  void cast(const EmbreeScene& terrain, const Eigen::Isometry3d& X_WS,
            const std::vector<Eigen::Vector3f>& dirs_S, std::size_t first, std::size_t last,
            std::vector<float>* ranges);

  SensorRigConfig config_;
  std::vector<LidarChannel> nominal_channels_;
  LidarRayPattern pattern_;
  std::vector<Eigen::Vector3f> camera_dirs_S_;
  PointPipeline pipeline_;

  RandomEngine lidar_rng_, camera_rng_, sample_rng_;
  DegradationStreams degrade_rng_{make_stream(0, 0, 0, StreamPurpose::kPointNoise),
                                  make_stream(0, 0, 0, StreamPurpose::kPointDropout),
                                  make_stream(0, 0, 0, StreamPurpose::kPointOutliers)};
  int lidar_lag_ = 0, camera_lag_ = 0;

  // completed frames are kept in the base frame of their own end (no re-registration later)
  double lidar_frame_start_s_ = 0.0;
  std::vector<Point> lidar_building_S_;  // the sweep in progress, sensor frame at capture
  FrameLagBuffer lidar_frames_{1}, front_frames_{1}, rear_frames_{1};
  int camera_frames_taken_ = 0;
  std::array<DepthImage, 2> depth_;
  PointCloud fused_B_;
  std::size_t rays_cast_ = 0;

  std::vector<Ray> rays_;
  std::vector<RayHit> hits_;
  std::vector<float> ranges_;
};

}  // namespace unipoint
