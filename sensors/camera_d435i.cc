#include "sensors/camera_d435i.h"

#include <cmath>
#include <limits>

#include "sensors/fast_normal.h"

namespace unipoint {
double D435iConfig::fx_px() const {
  return 0.5 * width_px / std::tan(0.5 * hfov_deg * M_PI / 180.0);
}
double D435iConfig::fy_px() const {
  return 0.5 * height_px / std::tan(0.5 * vfov_deg * M_PI / 180.0);
}
double D435iConfig::native_fx_px() const {
  return 0.5 * native_width_px / std::tan(0.5 * hfov_deg * M_PI / 180.0);
}
double D435iConfig::min_depth_m() const {
  return native_fx_px() * baseline_m / disparity_search_px;
}
double D435iConfig::depth_rms_m(double z_m) const {
  return z_m * z_m * subpixel_px / (native_fx_px() * baseline_m);
}

D435iConfig read_d435i_config(const ConfigNode& node) {
  D435iConfig cfg;
  MapReader r(node);
  r.read("width_px", &cfg.width_px);
  r.read("height_px", &cfg.height_px);
  r.read("hfov_deg", &cfg.hfov_deg);
  r.read("vfov_deg", &cfg.vfov_deg);
  r.read("rate_hz", &cfg.rate_hz);
  r.read("baseline_m", &cfg.baseline_m);
  r.read("subpixel_px", &cfg.subpixel_px);
  r.read("max_depth_m", &cfg.max_depth_m);
  r.read("native_width_px", &cfg.native_width_px);
  r.read("disparity_search_px", &cfg.disparity_search_px);
  r.read("noise", &cfg.noise);
  r.finish();
  if (cfg.width_px < 2 || cfg.height_px < 2 || cfg.width_px > 1280 || cfg.height_px > 800) {
    node.fail("expected 2 <= width_px <= 1280 and 2 <= height_px <= 800");
  }
  if (!(cfg.hfov_deg > 0 && cfg.hfov_deg < 170 && cfg.vfov_deg > 0 && cfg.vfov_deg < 170)) {
    node.fail("expected fields of view in (0, 170) degrees");
  }
  if (!(cfg.rate_hz > 0 && cfg.baseline_m > 0 && cfg.max_depth_m > 0 && cfg.subpixel_px >= 0)) {
    node.fail("expected positive rate_hz, baseline_m, max_depth_m and non-negative subpixel_px");
  }
  return cfg;
}

std::vector<Eigen::Vector3f> d435i_ray_directions(const D435iConfig& c) {
  const double fx = c.fx_px(), fy = c.fy_px();
  const double cx = 0.5 * c.width_px, cy = 0.5 * c.height_px;
  std::vector<Eigen::Vector3f> dirs;
  dirs.reserve(static_cast<std::size_t>(c.width_px) * c.height_px);
  for (int v = 0; v < c.height_px; ++v) {
    for (int u = 0; u < c.width_px; ++u) {
      // image u grows to the right (-y in S), v grows downward (-z in S)
      const Eigen::Vector3d d(1.0, -((u + 0.5) - cx) / fx, -((v + 0.5) - cy) / fy);
      dirs.push_back(d.normalized().cast<float>());
    }
  }
  return dirs;
}

DepthImage form_depth_image(const D435iConfig& c, const std::vector<Eigen::Vector3f>& dirs_S,
                            const std::vector<float>& true_range_m, RandomEngine& rng) {
  DepthImage img;
  img.width = c.width_px;
  img.height = c.height_px;
  const std::size_t n = static_cast<std::size_t>(c.width_px) * c.height_px;
  img.depth_m.assign(n, 0.0f);
  const double f = c.fx_px();
  const double min_depth = c.min_depth_m();
  // depth_rms_m(z) = z^2 * rms_per_z2; its tan() per pixel was 4% of a training step (perf)
  const double rms_per_z2 = c.depth_rms_m(1.0);

  // true depth along the optical axis
  std::vector<double> z(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(true_range_m[i])) z[i] = true_range_m[i] * dirs_S[i].x();
  }
  for (int v = 0; v < c.height_px; ++v) {
    // stereo occlusion, scanning right to left: with the left imager as reference and the right
    // one B to its right, a pixel is hidden from the right imager when some pixel u' > u has a
    // disparity larger by more than u' - u, i.e. max over u' > u of (d(u') - u') > d(u) - u
    double max_shifted = -std::numeric_limits<double>::infinity();
    for (int u = c.width_px - 1; u >= 0; --u) {
      const std::size_t i = static_cast<std::size_t>(v) * c.width_px + u;
      const double zi = z[i];
      const double disparity = std::isfinite(zi) ? f * c.baseline_m / zi : 0.0;
      const bool occluded = max_shifted > disparity - u;
      max_shifted = std::max(max_shifted, disparity - u);
      if (!std::isfinite(zi) || zi < min_depth || zi > c.max_depth_m || occluded) continue;
      // left band: the leftmost f*B/z columns have no match in the right imager
      if (u < disparity) continue;
      double depth = zi;
      if (c.noise && c.subpixel_px > 0) {
        depth += zi * zi * rms_per_z2 * fast_standard_normal(rng);
      }
      img.depth_m[i] = static_cast<float>(depth);
    }
  }
  return img;
}

void depth_image_to_points(const D435iConfig& c, const DepthImage& image, float time_s,
                           PointSource source, std::vector<Point>* points_S) {
  const double fx = c.fx_px(), fy = c.fy_px();
  const double cx = 0.5 * c.width_px, cy = 0.5 * c.height_px;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const float d = image.at(u, v);
      if (d <= 0.0f) continue;
      const Eigen::Vector3f p(d, static_cast<float>(-((u + 0.5) - cx) / fx * d),
                              static_cast<float>(-((v + 0.5) - cy) / fy * d));
      points_S->push_back(Point{p, time_s, source});
    }
  }
}

}  // namespace unipoint
