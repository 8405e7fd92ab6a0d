#pragma once
// The robot's exteroception inside an episode: the head JT128 swept over physics substeps and the
// two torso D435i cameras at 60 Hz, cast into the terrain's Embree scene, degraded, fused into the
// base frame and turned into the policy's point tokens (and the depth-CNN baseline's images, as
// late and as degraded as the camera points: sensors/depth_image_degradation.h).
//
// Rotational sweep: every LiDAR ray carries its firing time; each physics substep casts exactly
// the rays whose time falls inside it, from the head pose at that substep, and the frame's points
// stay in the sensor frame of their own capture. At the frame's end they are moved to the base
// frame with the head's mount pose of that moment — no motion compensation, as on the robot — so
// a moving robot sees the world sheared by its own motion during the sweep.
//
// Self-occlusion (config.self_occlusion): the caller passes a scene holding the robot's links
// (engine/self_occlusion_scene.h); rays that stop on the robot give no point. The LiDAR's rays
// then start at its minimum range, so its own housing on the head top is not seen. Depth images
// keep the robot's pixels (a real camera sees its own arm); only their points are dropped.
//
// Crop-aware casting (config.crop_aware_casting, on by default: training and evaluation): only
// the points in reach of the policy's crop box matter (the crop box grown by how far the point
// noise can carry a point into it, DegradationConfig::reach_m()), so a LiDAR ray that cannot reach
// that region (grown further by the head's motion until the frame ends and crop_margin_m) is not
// cast, and every other ray ends where it leaves it plus how far the range noise can move a return
// along the ray (a surface beyond that cannot be measured inside). The camera rays are all cast
// in full: the depth images stay exact for the policies that read them, and there is little to
// save (they hit the ground near the robot).
// The LiDAR's range noise is drawn per ray from a key (episode, frame, ray), not from a stream,
// and the degradation acts only on the points in reach (sensors/degradation.h), so crop-aware and
// full casting give the same points in reach, the same draws and the same tokens, bit for bit
// (test), up to a head motion faster than the margin allows for. Full casting (videos, `unipoint
// sensor dump`, point-cloud export: everything the sensors see) is crop_aware_casting: false.

#include <Eigen/Geometry>

#include <memory>
#include <vector>

#include "core/random_stream.h"
#include "sensors/camera_d435i.h"
#include "sensors/degradation.h"
#include "sensors/depth_image_degradation.h"
#include "sensors/frame_lag_buffer.h"
#include "sensors/lidar_jt128.h"
#include "sensors/point_pipeline.h"
#include "terrains/embree_scene.h"

namespace unipoint {

struct SensorRigConfig {
  bool lidar = true;
  bool cameras = true;
  // What the rig makes. `points`: the LiDAR's sweep, the cameras' point frames, fusion,
  // degradation and tokens. `images`: the depth images a policy reads. Off for a policy that
  // does not read them (the depth CNN reads no points; blind and height sampling, in a bench
  // beside a perceptive method, read neither), which otherwise paid for what it never reads; no
  // stream and nothing of the physics depends on them, so its episodes do not change. The
  // cameras cast when either is on. Set from the policy's inputs (the trainer, the benchmark's
  // runner), not from YAML.
  bool points = true;
  bool images = true;
  bool self_occlusion = false;      // rays stop on the robot's links and are dropped (see above)
  bool crop_aware_casting = true;   // cast only what can land in the crop box (see above)
  // crop-aware casting grows the region in reach of the crop box (degradation.reach_m(), 8 cm at
  // the paper's 2 cm point noise) by twice the head's motion relative to the base (measured over
  // the last substep) until the sweep ends (the points move to the base frame of the frame's end)
  // and by this slack, and casts each ray that meets it to where it leaves it plus the LiDAR's
  // range-noise reach (jt128.range_noise_reach_m(), 5.4 cm).
  float crop_margin_m = 0.02f;
  Jt128Config jt128;
  D435iConfig d435i;
  DegradationConfig degradation;  // the paper's training setting
  PointPipelineConfig pipeline;
};

// The scenes the sensors cast into: the terrain alone, or with self-occlusion each sensor's view
// of terrain and robot (hits on instances other than 0 are the robot's).
struct SensorScenes {
  const RayScene* lidar = nullptr;
  const RayScene* front = nullptr;
  const RayScene* rear = nullptr;
};

class SensorRig {
 public:
  explicit SensorRig(const SensorRigConfig& config);

  // New episode: calibration jitter, lags and every noise stream from the episode's seeds.
  void reset(std::uint64_t run_seed, std::uint64_t env, std::uint64_t episode);
  // After physics substep [t0, t1): casts the LiDAR rays fired in it and any camera frame due in
  // it. Poses are of the base and each sensor frame in the world (W), at t1.
  void on_substep(double t0_s, double t1_s, const SensorScenes& scenes,
                  const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_W_lidar,
                  const Eigen::Isometry3d& X_W_front, const Eigen::Isometry3d& X_W_rear);
  // Every sensor casts into one scene.
  void on_substep(double t0_s, double t1_s, const RayScene& scene,
                  const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_W_lidar,
                  const Eigen::Isometry3d& X_W_front, const Eigen::Isometry3d& X_W_rear) {
    on_substep(t0_s, t1_s, SensorScenes{&scene, &scene, &scene}, X_WB, X_W_lidar, X_W_front, X_W_rear);
  }
  // Whether on_substep(.., t1_s, ..) will take a camera frame (so the caller can skip preparing
  // the cameras' scenes otherwise).
  bool camera_frame_due(double t1_s) const {
    return cameras_cast() && camera_frames_taken_ / config_.d435i.rate_hz < t1_s;
  }
  // At the end of a control step: fuses the latest completed frames (after their lag), degrades,
  // and pushes one frame of tokens (when config().points); the depth images a policy reads are
  // due (policy_depth()).
  // `torso_B` is the robot's own box, dropped first.
  void end_control_step(const BoxB& torso_B);

  // The tokens of the last end_control_step(); a logic error when config().points is off.
  void write_tokens(float* tokens, float* mask) const;
  // The latest camera depth image as the camera formed it (m, 0 invalid), `camera` 0 front,
  // 1 rear; empty before the first.
  const DepthImage& depth(int camera) const;
  // The depth image a policy reads at the last end_control_step(): the camera's frame of the
  // episode's camera lag (the newest while there is no older one), degraded by the degradation
  // config (sensors/depth_image_degradation.h) with its own streams; empty before the first frame.
  // Formed, both cameras at once, at the first call after each end_control_step(): the two copies
  // and ~11,000 draws cost 8 % of a training control step with sensors (perf_sensor,
  // BM_DepthImageDegradation), which a policy that reads no image should not pay. A policy that
  // reads them does so every step, so the draws come in the same order as if formed every step.
  const DepthImage& policy_depth(int camera) const;  // a logic error when config().images is off
  // The episode's camera frame lag (frames), drawn at reset.
  int camera_lag() const { return camera_lag_; }
  // The fused, degraded cloud of the last control step (empty when config().points is off); its
  // last last_outlier_count() points are the degradation's outliers.
  const PointCloud& last_fused_cloud_B() const { return fused_B_; }
  std::size_t last_outlier_count() const { return fused_B_.points.size() - fused_kept_; }
  // The newest completed frame of one sensor, in the base frame at that frame's end (nullptr
  // before the first), without degradation.
  const std::vector<Point>* latest_frame_B(PointSource source) const;
  const SensorRigConfig& config() const { return config_; }
  void set_degradation(const DegradationConfig& d) { config_.degradation = d; }
  // config().points and config().images for the following episodes (call between episodes).
  void set_outputs(bool points, bool images) {
    config_.points = points;
    config_.images = images;
  }
  // Whether the LiDAR casts (it feeds the points only), and the cameras (points or images).
  bool lidar_casts() const { return config_.lidar && config_.points; }
  bool cameras_cast() const { return config_.cameras && (config_.points || config_.images); }
  // Since reset: rays handed to Embree, rays of the patterns (what full casting would cast), and
  // rays that stopped on the robot (dropped), per sensor kind.
  struct RayCounts {
    std::size_t lidar_cast = 0, lidar_pattern = 0, camera_cast = 0, camera_pattern = 0;
    std::size_t on_robot = 0;
  };
  const RayCounts& ray_counts() const { return counts_; }
  std::size_t rays_cast() const { return counts_.lidar_cast + counts_.camera_cast; }

 private:
  enum class Kind { kLidar, kCamera };
  // Casts dirs_S[first, last) from X_WS. (*ranges)[i]: range to the terrain, inf when the ray
  // missed, was not cast, or on_robot_[i] says it stopped on the robot at that range.
  // `margin_m`: how far the crop box is grown (crop-aware casting of the LiDAR only).
  void cast(Kind kind, const RayScene& scene, const Eigen::Isometry3d& X_WB,
            const Eigen::Isometry3d& X_WS, const std::vector<Eigen::Vector3f>& dirs_S,
            std::size_t first, std::size_t last, float margin_m, std::vector<float>* ranges);
  // How fast crop-box points seen by the head LiDAR move in the base frame (m/s), from the head's
  // pose now and at the previous substep; 0 at the first substep.
  double lidar_point_speed(const Eigen::Isometry3d& T_B_lidar, double t_s);
  // Both cameras' policy_depth_ from the lagged frames (end_control_step's last frames).
  void form_policy_depth() const;

  SensorRigConfig config_;
  std::vector<LidarChannel> nominal_channels_;
  LidarRayPattern pattern_;
  std::vector<Eigen::Vector3f> camera_dirs_S_;
  PointPipeline pipeline_;

  RandomEngine lidar_rng_, camera_rng_, sample_rng_;
  std::uint64_t lidar_noise_key_ = 0;  // the episode's key of the per-ray range noise
  std::uint64_t lidar_frame_index_ = 0;  // frames started since reset (part of the noise key)
  DegradationStreams degrade_rng_{make_stream(0, 0, 0, StreamPurpose::kPointNoise),
                                  make_stream(0, 0, 0, StreamPurpose::kPointDropout),
                                  make_stream(0, 0, 0, StreamPurpose::kPointOutliers)};
  int lidar_lag_ = 0, camera_lag_ = 0;

  // completed frames are kept in the base frame of their own end (no re-registration later)
  double lidar_frame_start_s_ = 0.0;
  // the head's pose in the base at the previous substep, for the crop margin's motion term
  Eigen::Isometry3d prev_T_B_lidar_ = Eigen::Isometry3d::Identity();
  double prev_lidar_t_s_ = -1.0;  // < 0: none yet
  std::vector<Point> lidar_building_S_;  // the sweep in progress, sensor frame at capture
  FrameLagBuffer lidar_frames_{1}, front_frames_{1}, rear_frames_{1};
  int camera_frames_taken_ = 0;
  std::array<LagBuffer<DepthImage>, 2> depth_frames_{LagBuffer<DepthImage>(1), LagBuffer<DepthImage>(1)};
  // policy_depth()'s cache (formed on demand, see there)
  mutable std::array<DepthImage, 2> policy_depth_;
  mutable bool policy_depth_due_ = false;  // end_control_step() ran since they were last formed
  mutable DegradationStreams depth_degrade_rng_ = make_depth_image_streams(0, 0, 0);
  PointCloud fused_B_;
  std::size_t fused_kept_ = 0;  // fused_B_ before the outliers
  RayCounts counts_;

  std::vector<Ray> rays_;
  std::vector<RayHit> hits_;
  std::vector<std::uint32_t> cast_index_;  // rays_[k] is pattern ray first + cast_index_[k]
  std::vector<float> ranges_;
  std::vector<std::uint8_t> on_robot_;       // per ray of the last cast: stopped on the robot
  DepthImage robot_free_;                   // scratch: a depth image without the robot's pixels
  std::vector<Point> camera_points_S_;      // scratch: one camera frame's points, sensor frame
};

}  // namespace unipoint
