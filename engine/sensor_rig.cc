#include "engine/sensor_rig.h"

#include <cmath>
#include <limits>

namespace unipoint {
namespace {

void move_to_base(const std::vector<Point>& points_S, const Eigen::Isometry3d& T_BS,
                  std::vector<Point>* points_B) {
  const Eigen::Isometry3f T = T_BS.cast<float>();
  points_B->clear();
  points_B->reserve(points_S.size());
  for (const Point& p : points_S) points_B->push_back(Point{T * p.p, p.time_s, p.source});
}

}  // namespace

SensorRig::SensorRig(const SensorRigConfig& config)
    : config_(config),
      nominal_channels_(load_lidar_channels(config.jt128.channel_file)),
      camera_dirs_S_(d435i_ray_directions(config.d435i)),
      pipeline_(config.pipeline) {}

void SensorRig::reset(std::uint64_t run_seed, std::uint64_t env, std::uint64_t episode) {
  auto calib = make_stream(run_seed, env, episode, StreamPurpose::kLidarNoise);
  pattern_ = make_jt128_pattern(
      config_.jt128, jitter_channels(nominal_channels_, config_.jt128.calibration_jitter_deg, calib));
  lidar_rng_ = make_stream(run_seed, env, mix64(episode), StreamPurpose::kLidarNoise);
  camera_rng_ = make_stream(run_seed, env, episode, StreamPurpose::kCameraNoise);
  sample_rng_ = make_stream(run_seed, env, episode, StreamPurpose::kVoxelSampling);
  degrade_rng_ = DegradationStreams::make(run_seed, env, episode);
  auto lag_rng = make_stream(run_seed, env, episode, StreamPurpose::kPointDegradation);
  const auto lags = static_cast<std::uint64_t>(config_.degradation.max_frame_lag) + 1;
  lidar_lag_ = static_cast<int>(uniform_index(lag_rng, lags));
  camera_lag_ = static_cast<int>(uniform_index(lag_rng, lags));
  lidar_frames_ = FrameLagBuffer(config_.degradation.max_frame_lag);
  front_frames_ = FrameLagBuffer(config_.degradation.max_frame_lag);
  rear_frames_ = FrameLagBuffer(config_.degradation.max_frame_lag);
  lidar_frame_start_s_ = 0.0;
  lidar_building_S_.clear();
  camera_frames_taken_ = 0;
  for (DepthImage& d : depth_) d = DepthImage{};
  pipeline_.reset();
  fused_B_.clear();
  rays_cast_ = 0;
}

void SensorRig::cast(const EmbreeScene& terrain, const Eigen::Isometry3d& X_WS,
                     const std::vector<Eigen::Vector3f>& dirs_S, std::size_t first,
                     std::size_t last, std::vector<float>* ranges) {
  const Eigen::Matrix3f R = X_WS.linear().cast<float>();
  const Eigen::Vector3f o = X_WS.translation().cast<float>();
  const std::size_t n = last - first;
  rays_.resize(n);
  hits_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    rays_[i].origin_W = o;
    rays_[i].dir_W = (R * dirs_S[first + i]).normalized();
    rays_[i].tmax = 30.0f;
  }
  terrain.intersect(rays_, hits_);
  rays_cast_ += n;
  ranges->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    (*ranges)[i] = hits_[i].status == RayStatus::kHit ? hits_[i].distance
                                                      : std::numeric_limits<float>::infinity();
  }
}

void SensorRig::on_substep(double t0_s, double t1_s, const EmbreeScene& terrain,
                           const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_W_lidar,
                           const Eigen::Isometry3d& X_W_front, const Eigen::Isometry3d& X_W_rear) {
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  if (config_.lidar) {
    const double period = config_.jt128.frame_period_s();
    // the sweep may cross a frame boundary inside the substep: finish the frame, start the next
    double t = t0_s;
    while (t < t1_s) {
      const double frame_end = lidar_frame_start_s_ + period;
      const double until = std::min(t1_s, frame_end);
      const auto [first, last] = pattern_.rays_between(static_cast<float>(t - lidar_frame_start_s_),
                                                       static_cast<float>(until - lidar_frame_start_s_));
      if (last > first) {
        cast(terrain, X_W_lidar, pattern_.direction_S, first, last, &ranges_);
        for (std::size_t i = 0; i < ranges_.size(); ++i) {
          const auto r = measure_lidar_range(config_.jt128, ranges_[i], lidar_rng_);
          if (!r) continue;
          lidar_building_S_.push_back(
              Point{pattern_.direction_S[first + i] * *r,
                    static_cast<float>(lidar_frame_start_s_ + pattern_.time_s[first + i]),
                    PointSource::kLidar});
        }
      }
      if (until >= frame_end - 1e-12) {
        // frame complete: into the base frame with the mount pose of this moment
        std::vector<Point> frame_B;
        move_to_base(lidar_building_S_, X_BW * X_W_lidar, &frame_B);
        lidar_frames_.push(std::move(frame_B));
        lidar_building_S_.clear();
        lidar_frame_start_s_ = frame_end;
      }
      t = until;
    }
  }
  if (config_.cameras) {
    // frames at k / rate; the substep that contains a capture instant takes it
    const double next = camera_frames_taken_ / config_.d435i.rate_hz;
    if (next < t1_s) {
      ++camera_frames_taken_;
      const Eigen::Isometry3d* poses[2] = {&X_W_front, &X_W_rear};
      FrameLagBuffer* buffers[2] = {&front_frames_, &rear_frames_};
      const PointSource sources[2] = {PointSource::kCameraFront, PointSource::kCameraRear};
      for (int c = 0; c < 2; ++c) {
        cast(terrain, *poses[c], camera_dirs_S_, 0, camera_dirs_S_.size(), &ranges_);
        depth_[static_cast<std::size_t>(c)] = form_depth_image(config_.d435i, camera_dirs_S_, ranges_, camera_rng_);
        std::vector<Point> pts_S;
        depth_image_to_points(config_.d435i, depth_[static_cast<std::size_t>(c)],
                              static_cast<float>(t1_s), sources[c], &pts_S);
        std::vector<Point> frame_B;
        move_to_base(pts_S, X_BW * *poses[c], &frame_B);
        buffers[c]->push(std::move(frame_B));
      }
    }
  }
}

const std::vector<Point>* SensorRig::latest_frame_B(PointSource source) const {
  switch (source) {
    case PointSource::kLidar: return lidar_frames_.get(0);
    case PointSource::kCameraFront: return front_frames_.get(0);
    case PointSource::kCameraRear: return rear_frames_.get(0);
    default: return nullptr;
  }
}

void SensorRig::end_control_step(const BoxB& torso_B) {
  fused_B_.clear();
  const auto add = [&](const FrameLagBuffer& buf, int lag, bool on) {
    if (!on) return;
    const std::vector<Point>* f = buf.get(lag);
    if (!f) f = buf.get(0);  // not enough history yet: the newest frame
    if (!f) return;
    for (const Point& p : *f) {
      if (!torso_B.contains(p.p)) fused_B_.points.push_back(p);
    }
  };
  add(lidar_frames_, lidar_lag_, config_.lidar);
  add(front_frames_, camera_lag_, config_.cameras);
  add(rear_frames_, camera_lag_, config_.cameras);
  // a blocked LiDAR sector is a sensor-frame operator; in the fused cloud it is applied by the
  // modality switches only (full cover = lidar_off)
  degrade_cloud(config_.degradation, config_.pipeline.crop_B, &degrade_rng_, &fused_B_);
  pipeline_.push_frame(fused_B_, sample_rng_);
}

}  // namespace unipoint
