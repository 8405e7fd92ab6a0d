#pragma once
// The RealSense D435i depth camera as a pinhole ray pattern and a stereo depth-formation model.
// Sensor frame S: x the optical axis (forward), y left, z up — the robot's convention, so camera
// and LiDAR points go through the same transforms. Depth is the distance along x.
// Stereo model (active IR stereo, baseline B = 50 mm, subpixel accuracy s = 0.08 px):
//   depth RMS error      = z^2 * s / (f * B)        (f in pixels)
//   minimum depth        = f * B / 126               (the 126-pixel disparity search range)
//   left invalid band    = f * B / z pixels wide      (seen by the left imager only)
//   holes at occlusion edges, where the right imager cannot see what the left one does.
// The simulated image is a low-resolution view of the camera's native 848 x 480 depth stream
// (rendering 848 x 480 per step is unaffordable in training): the noise and minimum depth are
// the native stream's (f of 848 px), while the band and occlusion holes, being geometric, are
// computed at the simulated resolution.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "core/config_yaml.h"
#include "core/random_stream.h"
#include "sensors/point_cloud.h"

namespace unipoint {

struct D435iConfig {
  int width_px = 88;     // the observation spec's 88 x 64 (docs/observation.md); 848 x 480 native
  int height_px = 64;
  double hfov_deg = 87.0;
  double vfov_deg = 58.0;
  double rate_hz = 60.0;
  double baseline_m = 0.050;
  double subpixel_px = 0.08;
  double disparity_search_px = 126.0;  // of the native stream
  int native_width_px = 848;           // the stream whose stereo matching is modelled
  double max_depth_m = 10.0;
  bool noise = true;

  double fx_px() const;         // focal length of the simulated image, pixels
  double fy_px() const;
  double native_fx_px() const;  // focal length of the native stream, pixels
  // f*B/126 of the native stream: about 0.18 m at 848 x 480 and 87 deg.
  double min_depth_m() const;
  // z^2 s / (f B) of the native stream.
  double depth_rms_m(double z_m) const;
};

D435iConfig read_d435i_config(const ConfigNode& node);

// Unit ray directions in S for every pixel, row-major (v * width + u), through pixel centres.
std::vector<Eigen::Vector3f> d435i_ray_directions(const D435iConfig& config);

// A depth image in metres, 0 = invalid.
struct DepthImage {
  int width = 0, height = 0;
  std::vector<float> depth_m;  // row-major, height x width
  float at(int u, int v) const { return depth_m[static_cast<std::size_t>(v) * width + u]; }
};

// Forms the camera's depth image from the true range along each pixel ray (infinity = no hit):
// converts range to depth, applies min/max depth, the left invalid band, stereo-occlusion holes
// and stereo noise (drawn from `rng`, right to left within each row, rows top to bottom).
DepthImage form_depth_image(const D435iConfig& config, const std::vector<Eigen::Vector3f>& dirs_S,
                            const std::vector<float>& true_range_m, RandomEngine& rng);

// Back-projects the valid pixels to points in S, stamped with `time_s` and `source`.
void depth_image_to_points(const D435iConfig& config, const DepthImage& image, float time_s,
                           PointSource source, std::vector<Point>* points_S);

}  // namespace unipoint
