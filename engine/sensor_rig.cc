#include "engine/sensor_rig.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/observation.h"
#include "sensors/fast_normal.h"

namespace unipoint {
namespace {

// the cameras in index order: 0 front, 1 rear (depth_frames_, policy_depth_, the poses)
constexpr PointSource kCameraSources[2] = {PointSource::kCameraFront, PointSource::kCameraRear};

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
  lidar_noise_key_ = lidar_rng_();
  lidar_frame_index_ = 0;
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
  prev_lidar_t_s_ = -1.0;
  lidar_building_S_.clear();
  camera_frames_taken_ = 0;
  for (auto& b : depth_frames_) b = LagBuffer<DepthImage>(config_.degradation.max_frame_lag);
  for (DepthImage& d : policy_depth_) d = DepthImage{};
  policy_depth_due_ = false;
  depth_degrade_rng_ = make_depth_image_streams(run_seed, env, episode);
  pipeline_.reset();
  fused_B_.clear();
  fused_kept_ = 0;
  counts_ = RayCounts{};
}

void SensorRig::cast(Kind kind, const RayScene& scene, const Eigen::Isometry3d& X_WB,
                     const Eigen::Isometry3d& X_WS, const std::vector<Eigen::Vector3f>& dirs_S,
                     std::size_t first, std::size_t last, float margin_m,
                     std::vector<float>* ranges) {
  const Eigen::Matrix3f R = X_WS.linear().cast<float>();
  const Eigen::Vector3f o = X_WS.translation().cast<float>();
  const std::size_t n = last - first;
  constexpr float kMaxRange_m = 30.0f;
  const bool lidar = kind == Kind::kLidar;
  // the LiDAR's housing (on the head, within its minimum range) is no obstacle to its own rays
  const float tmin = config_.self_occlusion && lidar ? config_.jt128.range_min_m : 0.0f;
  // crop-aware casting (the LiDAR only) happens in the base frame of now: the box grown by the margin
  const bool crop = config_.crop_aware_casting && lidar;
  const Eigen::Isometry3f X_BS = (X_WB.inverse() * X_WS).cast<float>();
  const Eigen::Array3f lo_B = config_.pipeline.crop_B.min_B.array() - margin_m;
  const Eigen::Array3f hi_B = config_.pipeline.crop_B.max_B.array() + margin_m;
  rays_.resize(n);
  cast_index_.resize(n);
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& d_S = dirs_S[first + i];
    float tmax = kMaxRange_m;
    if (crop) {
      // slab test of the ray against the grown box, in B: [t_in, t_out] inside it
      const Eigen::Array3f d_B = (X_BS.linear() * d_S).array();
      const Eigen::Array3f o_B = X_BS.translation().array();
      const Eigen::Array3f inv = d_B.inverse();
      const Eigen::Array3f t_a = (lo_B - o_B) * inv, t_b = (hi_B - o_B) * inv;
      const float t_in = t_a.min(t_b).maxCoeff(), t_out = t_a.max(t_b).minCoeff();
      // missing the box, or leaving it before the minimum range: nothing to cast (range noise
      // moves a return along its ray, which never enters the box)
      if (!(t_out >= std::max(t_in, config_.jt128.range_min_m))) continue;
      // a surface beyond this cannot be measured inside the box
      tmax = std::min(tmax, t_out + config_.jt128.range_noise_reach_m());
    }
    Ray& r = rays_[m];
    r.origin_W = o;
    r.dir_W = (R * d_S).normalized();
    r.tmax = tmax;
    r.tmin = tmin;
    cast_index_[m] = static_cast<std::uint32_t>(i);
    ++m;
  }
  rays_.resize(m);
  hits_.resize(m);
  scene.intersect(rays_, hits_);
  (lidar ? counts_.lidar_cast : counts_.camera_cast) += m;
  (lidar ? counts_.lidar_pattern : counts_.camera_pattern) += n;
  ranges->assign(n, std::numeric_limits<float>::infinity());
  on_robot_.assign(n, 0);
  for (std::size_t k = 0; k < m; ++k) {
    const RayHit& h = hits_[k];
    if (h.status != RayStatus::kHit) continue;
    const std::uint32_t i = cast_index_[k];
    (*ranges)[i] = h.distance;
    // instance 0 is the terrain: anything else is the robot's own body
    if (h.instance != 0) {
      on_robot_[i] = 1;
      ++counts_.on_robot;
    }
  }
}

double SensorRig::lidar_point_speed(const Eigen::Isometry3d& T_B_lidar, double t_s) {
  double speed = 0.0;
  if (prev_lidar_t_s_ >= 0.0 && t_s > prev_lidar_t_s_) {
    // translation speed, plus rotation speed times the farthest reach of a ray in the crop box
    const double dt = t_s - prev_lidar_t_s_;
    const Eigen::Isometry3d delta = prev_T_B_lidar_.inverse() * T_B_lidar;
    const double w = Eigen::AngleAxisd(delta.linear()).angle() / dt;
    const double v = delta.translation().norm() / dt;
    const BoxB& box = config_.pipeline.crop_B;
    double reach = 0.0;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner((c & 1) ? box.max_B.x() : box.min_B.x(),
                                   (c & 2) ? box.max_B.y() : box.min_B.y(),
                                   (c & 4) ? box.max_B.z() : box.min_B.z());
      reach = std::max(reach, (corner - T_B_lidar.translation()).norm());
    }
    speed = v + w * (reach + config_.crop_margin_m);
  }
  prev_T_B_lidar_ = T_B_lidar;
  prev_lidar_t_s_ = t_s;
  return speed;
}

void SensorRig::on_substep(double t0_s, double t1_s, const SensorScenes& scenes,
                           const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_W_lidar,
                           const Eigen::Isometry3d& X_W_front, const Eigen::Isometry3d& X_W_rear) {
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  if (lidar_casts()) {
    const double period = config_.jt128.frame_period_s();
    const double point_speed =
        config_.crop_aware_casting ? lidar_point_speed(X_BW * X_W_lidar, t1_s) : 0.0;
    // the sweep may cross a frame boundary inside the substep: finish the frame, start the next
    double t = t0_s;
    while (t < t1_s) {
      const double frame_end = lidar_frame_start_s_ + period;
      const double until = std::min(t1_s, frame_end);
      const auto [first, last] = pattern_.rays_between(static_cast<float>(t - lidar_frame_start_s_),
                                                       static_cast<float>(until - lidar_frame_start_s_));
      if (last > first) {
        // these points move to the base frame of the frame's end: grow the box by twice the
        // motion at the current speed until then (the speed may grow meanwhile)
        const float margin = config_.degradation.reach_m() + config_.crop_margin_m +
                             static_cast<float>(2.0 * point_speed * std::max(0.0, frame_end - t1_s));
        cast(Kind::kLidar, *scenes.lidar, X_WB, X_W_lidar, pattern_.direction_S, first, last, margin, &ranges_);
        for (std::size_t i = 0; i < ranges_.size(); ++i) {
          if (on_robot_[i]) continue;  // stopped on the robot: no return
          const float true_r = ranges_[i];
          if (!(true_r >= config_.jt128.range_min_m && true_r <= config_.jt128.range_max_m)) continue;
          // the noise of ray (frame, index): the same whether or not its neighbours were cast
          const std::uint64_t ray = first + i;
          const double z = config_.jt128.range_noise_sigma_m > 0
                               ? keyed_standard_normal(draw_key(lidar_noise_key_, lidar_frame_index_, ray))
                               : 0.0;
          const auto r = measure_lidar_range(config_.jt128, true_r, z);
          if (!r) continue;
          lidar_building_S_.push_back(
              Point{pattern_.direction_S[first + i] * *r,
                    static_cast<float>(lidar_frame_start_s_ + pattern_.time_s[first + i]),
                    PointSource::kLidar});
        }
      }
      if (until >= frame_end - 1e-12) {
        // frame complete: into the base frame with the mount pose of this moment (into the
        // storage of the frame the buffer drops)
        std::vector<Point> frame_B = lidar_frames_.take_spare();
        move_to_base(lidar_building_S_, X_BW * X_W_lidar, &frame_B);
        lidar_frames_.push(std::move(frame_B));
        lidar_building_S_.clear();
        lidar_frame_start_s_ = frame_end;
        ++lidar_frame_index_;
      }
      t = until;
    }
  }
  if (cameras_cast()) {
    // frames at k / rate; the substep that contains a capture instant takes it
    const double next = camera_frames_taken_ / config_.d435i.rate_hz;
    if (next < t1_s) {
      ++camera_frames_taken_;
      const Eigen::Isometry3d* poses[2] = {&X_W_front, &X_W_rear};
      FrameLagBuffer* buffers[2] = {&front_frames_, &rear_frames_};
      const RayScene* camera_scenes[2] = {scenes.front, scenes.rear};
      for (int c = 0; c < 2; ++c) {
        cast(Kind::kCamera, *camera_scenes[c], X_WB, *poses[c], camera_dirs_S_, 0, camera_dirs_S_.size(),
             0.0f, &ranges_);
        DepthImage depth = form_depth_image(config_.d435i, camera_dirs_S_, ranges_, camera_rng_);
        if (!config_.points) {
          depth_frames_[static_cast<std::size_t>(c)].push(std::move(depth));
          continue;
        }
        // the image shows the robot where it is in view; its points are dropped
        const DepthImage* for_points = &depth;
        if (std::find(on_robot_.begin(), on_robot_.end(), 1) != on_robot_.end()) {
          robot_free_ = depth;
          for (std::size_t i = 0; i < on_robot_.size(); ++i) {
            if (on_robot_[i]) robot_free_.depth_m[i] = 0.0f;
          }
          for_points = &robot_free_;
        }
        camera_points_S_.clear();
        depth_image_to_points(config_.d435i, *for_points, static_cast<float>(t1_s), kCameraSources[c],
                              &camera_points_S_);
        std::vector<Point> frame_B = buffers[c]->take_spare();
        move_to_base(camera_points_S_, X_BW * *poses[c], &frame_B);
        buffers[c]->push(std::move(frame_B));
        depth_frames_[static_cast<std::size_t>(c)].push(std::move(depth));
      }
    }
  }
}

const DepthImage& SensorRig::depth(int camera) const {
  static const DepthImage kNone;
  const DepthImage* newest = depth_frames_[static_cast<std::size_t>(camera)].get(0);
  return newest ? *newest : kNone;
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
  policy_depth_due_ = true;
  fused_B_.clear();
  fused_kept_ = 0;
  if (!config_.points) return;
  // fusion, degradation and voxelization in one pass over the frames: the same points, draws and
  // grid sums as fusing the whole cloud, then degrade_cloud() and push_frame() (StreamingDegrader)
  pipeline_.begin_frame();
  StreamingDegrader degrade(config_.degradation, config_.pipeline.crop_B, &degrade_rng_);
  const auto add = [&](const FrameLagBuffer& buf, int lag, bool on) {
    if (!on) return;
    const std::vector<Point>* f = buf.get(lag);
    if (!f) f = buf.get(0);  // not enough history yet: the newest frame
    if (!f) return;
    for (Point p : *f) {
      if (torso_B.contains(p.p) || !degrade.apply(&p)) continue;
      fused_B_.points.push_back(p);
      pipeline_.add_point_B(p.p);
    }
  };
  add(lidar_frames_, lidar_lag_, config_.lidar);
  add(front_frames_, camera_lag_, config_.cameras);
  add(rear_frames_, camera_lag_, config_.cameras);
  // a blocked LiDAR sector is a sensor-frame operator; in the fused cloud it is applied by the
  // modality switches only (full cover = lidar_off)
  const std::size_t kept = fused_B_.points.size();
  fused_kept_ = kept;
  degrade.outliers(&fused_B_.points);
  for (std::size_t i = kept; i < fused_B_.points.size(); ++i) pipeline_.add_point_B(fused_B_.points[i].p);
  pipeline_.end_frame(sample_rng_);
}

void SensorRig::write_tokens(float* tokens, float* mask) const {
  if (!config_.points) {
    throw std::logic_error("SensorRig: point tokens read from a rig that makes no points (points: off)");
  }
  pipeline_.write_tokens(tokens, mask);
}

const DepthImage& SensorRig::policy_depth(int camera) const {
  if (!config_.images) {
    throw std::logic_error("SensorRig: depth images read from a rig that makes none (images: off)");
  }
  if (policy_depth_due_) {
    form_policy_depth();
    policy_depth_due_ = false;
  }
  return policy_depth_[static_cast<std::size_t>(camera)];
}

void SensorRig::form_policy_depth() const {
  // the images a policy reads: as old as the camera points and degraded as they are (the failed
  // camera, dropout, noise and outliers of the same config), up to what the encoder reads
  for (std::size_t c = 0; c < 2; ++c) {
    const DepthImage* frame = depth_frames_[c].get(camera_lag_);
    if (!frame) frame = depth_frames_[c].get(0);  // not enough history yet: the newest frame
    DepthImage& image = policy_depth_[c];
    if (!frame) {
      image = DepthImage{};
      continue;
    }
    image = *frame;  // copy assignment keeps the storage of the last step's image
    degrade_depth_image(config_.degradation, config_.degradation.source_off(kCameraSources[c]),
                        static_cast<float>(config_.d435i.min_depth_m()), kDepthMaxRange,
                        &depth_degrade_rng_, &image);
  }
}

}  // namespace unipoint
