#include "sensors/degradation.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "sensors/fast_normal.h"

namespace unipoint {

bool DegradationConfig::source_off(PointSource s) const {
  switch (s) {
    case PointSource::kLidar: return lidar_off;
    case PointSource::kCameraFront: return camera_front_off;
    case PointSource::kCameraRear: return camera_rear_off;
    default: return false;
  }
}

DegradationConfig read_degradation_config(const ConfigNode& node) {
  DegradationConfig c;
  MapReader r(node);
  r.read("noise_sigma_m", &c.noise_sigma_m);
  r.read("dropout", &c.dropout);
  r.read("outlier_fraction", &c.outlier_fraction);
  r.read("max_frame_lag", &c.max_frame_lag);
  r.read("lidar_off", &c.lidar_off);
  r.read("camera_front_off", &c.camera_front_off);
  r.read("camera_rear_off", &c.camera_rear_off);
  r.read("lidar_blocked_center_deg", &c.lidar_blocked_center_deg);
  r.read("lidar_blocked_width_deg", &c.lidar_blocked_width_deg);
  r.finish();
  const auto fail = [&](const char* key, const char* what) {
    auto n = node.find(key);
    (n ? *n : node).fail(what);
  };
  if (c.noise_sigma_m < 0) fail("noise_sigma_m", "expected a non-negative distance in metres");
  if (c.dropout < 0 || c.dropout > 1) fail("dropout", "expected a probability in [0, 1]");
  if (c.outlier_fraction < 0 || c.outlier_fraction > 1) {
    fail("outlier_fraction", "expected a fraction in [0, 1]");
  }
  if (c.max_frame_lag < 0 || c.max_frame_lag > 4) fail("max_frame_lag", "expected 0..4 frames");
  if (c.lidar_blocked_width_deg < 0 || c.lidar_blocked_width_deg > 360) {
    fail("lidar_blocked_width_deg", "expected a width in [0, 360] degrees");
  }
  return c;
}

std::uint64_t fold_degradation_fingerprint(std::uint64_t h, const DegradationConfig& d) {
  // 5 floats, an int and 3 bools (padded): a new field must be folded in below (and read in
  // read_degradation_config) before this size is updated
  static_assert(sizeof(DegradationConfig) == 28, "a DegradationConfig field is missing from the fingerprint");
  for (double v : {double{d.noise_sigma_m}, double{d.dropout}, double{d.outlier_fraction},
                   double{d.lidar_blocked_center_deg}, double{d.lidar_blocked_width_deg}}) {
    h = mix64(h ^ static_cast<std::uint64_t>(std::llround(v * 1e9)));
  }
  for (int v : {d.max_frame_lag, int{d.lidar_off}, int{d.camera_front_off}, int{d.camera_rear_off}}) {
    h = mix64(h ^ static_cast<std::uint64_t>(v));
  }
  return h;
}

DegradationStreams DegradationStreams::make(std::uint64_t run_seed, std::uint64_t env,
                                            std::uint64_t episode) {
  return {make_stream(run_seed, env, episode, StreamPurpose::kPointNoise),
          make_stream(run_seed, env, episode, StreamPurpose::kPointDropout),
          make_stream(run_seed, env, episode, StreamPurpose::kPointOutliers)};
}

void remove_source(PointSource source, PointCloud* cloud) {
  std::erase_if(cloud->points, [source](const Point& p) { return p.source == source; });
}

void remove_azimuth_sector(float center_deg, float width_deg, std::vector<Point>* points_S) {
  if (width_deg <= 0.0f) return;
  if (width_deg >= 360.0f) {
    points_S->clear();
    return;
  }
  const float half = 0.5f * width_deg;
  std::erase_if(*points_S, [&](const Point& p) {
    const float az = std::atan2(p.p.y(), p.p.x()) * static_cast<float>(180.0 / M_PI);
    // signed angular distance to the centre, in (-180, 180]
    float d = std::fmod(az - center_deg + 540.0f, 360.0f) - 180.0f;
    return std::abs(d) <= half;
  });
}

void apply_dropout(float p, RandomEngine& rng, PointCloud* cloud) {
  if (p <= 0.0f) return;
  // one draw per point, in order, whether kept or not: the stream position depends only on count
  std::erase_if(cloud->points, [&](const Point&) { return bernoulli(rng, p); });
}

void apply_noise(float sigma_m, RandomEngine& rng, PointCloud* cloud) {
  if (sigma_m <= 0.0f) return;
  for (Point& pt : cloud->points) {
    for (int a = 0; a < 3; ++a) pt.p[a] += static_cast<float>(sigma_m * fast_standard_normal(rng));
  }
}

namespace {

// round(fraction * n_s) points uniformly inside the crop box per source s, in source order
void draw_outliers(float fraction, const BoxB& crop_B, RandomEngine& rng,
                   const std::array<std::size_t, 4>& per_source,
                   const std::array<float, 4>& latest_time, std::vector<Point>* out) {
  for (std::size_t s = 0; s < per_source.size(); ++s) {
    const auto n = static_cast<std::size_t>(std::lround(fraction * per_source[s]));
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Vector3f p;
      for (int a = 0; a < 3; ++a) p[a] = static_cast<float>(uniform(rng, crop_B.min_B[a], crop_B.max_B[a]));
      out->push_back(Point{p, latest_time[s], static_cast<PointSource>(s)});
    }
  }
}

}  // namespace

void add_outliers(float fraction, const BoxB& crop_B, RandomEngine& rng, PointCloud* cloud_B) {
  if (fraction <= 0.0f) return;
  // the rate is per point in the crop box (the header says why), and the outliers carry the
  // latest time of those points
  std::array<std::size_t, 4> per_source{};
  std::array<float, 4> latest_time{};
  for (const Point& p : cloud_B->points) {
    if (!crop_B.contains(p.p)) continue;
    const auto s = static_cast<std::size_t>(p.source);
    ++per_source[s];
    latest_time[s] = std::max(latest_time[s], p.time_s);
  }
  draw_outliers(fraction, crop_B, rng, per_source, latest_time, &cloud_B->points);
}

bool StreamingDegrader::apply(Point* p) {
  if (config_.source_off(p->source)) return false;
  const auto s = static_cast<std::size_t>(p->source);
  // out of the crop box's reach: left as measured, no draws (the header says why)
  const bool near = config_.in_reach(crop_B_, p->p);
  if (!near) return true;
  if (config_.dropout > 0.0f && bernoulli(rng_->dropout, config_.dropout)) return false;
  if (config_.noise_sigma_m > 0.0f) {
    for (int a = 0; a < 3; ++a) {
      p->p[a] += static_cast<float>(config_.noise_sigma_m * fast_standard_normal(rng_->noise));
    }
  }
  if (crop_B_.contains(p->p)) {
    ++per_source_[s];
    latest_time_[s] = std::max(latest_time_[s], p->time_s);
  }
  return true;
}

void StreamingDegrader::outliers(std::vector<Point>* out) {
  if (config_.outlier_fraction <= 0.0f) return;
  draw_outliers(config_.outlier_fraction, crop_B_, rng_->outliers, per_source_, latest_time_, out);
}

void degrade_cloud(const DegradationConfig& c, const BoxB& crop_B, DegradationStreams* rng,
                   PointCloud* cloud_B) {
  std::erase_if(cloud_B->points, [&](const Point& p) { return c.source_off(p.source); });
  // dropout and noise on the points in reach, each operator over the whole cloud in order; the
  // others pass untouched, in place
  PointCloud near, far;
  std::vector<std::uint8_t> is_near;
  is_near.reserve(cloud_B->points.size());
  for (const Point& p : cloud_B->points) {
    const bool n = c.in_reach(crop_B, p.p);
    is_near.push_back(n);
    (n ? near : far).points.push_back(p);
  }
  std::vector<std::uint8_t> dropped(near.points.size(), 0);
  if (c.dropout > 0.0f) {
    for (std::uint8_t& d : dropped) d = bernoulli(rng->dropout, c.dropout);
  }
  PointCloud kept;
  for (std::size_t i = 0; i < near.points.size(); ++i) {
    if (!dropped[i]) kept.points.push_back(near.points[i]);
  }
  apply_noise(c.noise_sigma_m, rng->noise, &kept);
  std::vector<Point> out;
  std::size_t i_near = 0, i_kept = 0, i_far = 0;
  for (const std::uint8_t n : is_near) {
    if (!n) {
      out.push_back(far.points[i_far++]);
    } else if (!dropped[i_near++]) {
      out.push_back(kept.points[i_kept++]);
    }
  }
  cloud_B->points = std::move(out);
  add_outliers(c.outlier_fraction, crop_B, rng->outliers, cloud_B);
}

}  // namespace unipoint
