#pragma once
// The Hesai JT128 hyper-hemispherical LiDAR as a ray pattern with firing times.
// 128 channels (elevation, azimuth offset and firing time within a column from
// sensors/data/jt128_channels.csv, averaged from public calibration files) fire once per column;
// the head spins about the sensor's z axis, one column every 111.1 us, so a 20 Hz frame has
// 450 columns of 0.8 deg and a 10 Hz frame 900 columns of 0.4 deg (115,200 points, as the
// datasheet). Sensor frame S: z the spin axis, x the zero-azimuth direction, elevation measured
// from the x-y plane (the dome spans about -5 to +89 deg).

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "core/config_yaml.h"
#include "core/random_stream.h"

namespace unipoint {

struct LidarChannel {
  float elevation_deg;   // from the sensor's x-y plane, positive toward +z
  float azimuth_offset_deg;
  float fire_time_s;     // within its column
};

// Reads the channel table; errors name the file, the line and the field.
std::vector<LidarChannel> load_lidar_channels(const std::filesystem::path& csv);
// The table shipped with the project (sensors/data/jt128_channels.csv).
std::filesystem::path default_jt128_channel_file();

struct Jt128Config {
  double rate_hz = 20.0;             // frame rate: 20 (0.8 deg columns) or 10 (0.4 deg)
  double column_period_s = 1.0 / 9000.0;  // fixed firing cycle: 450 columns at 20 Hz
  float range_min_m = 0.1f;
  float range_max_m = 30.0f;
  float range_quantum_m = 0.004f;
  float range_noise_sigma_m = 0.01f;
  float calibration_jitter_deg = 0.2f;  // per channel, per episode, uniform in +-this
  std::filesystem::path channel_file = default_jt128_channel_file();

  int columns_per_frame() const;
  double frame_period_s() const { return 1.0 / rate_hz; }
  // How far range noise and quantization can move a return along its ray (5 sigma plus one
  // quantum): crop-aware casting clips rays this far beyond the region whose points matter.
  float range_noise_reach_m() const { return 5.0f * range_noise_sigma_m + range_quantum_m; }
};

// Reads {rate_hz, range_min_m, range_max_m, range_quantum_m, range_noise_sigma_m,
// calibration_jitter_deg, channel_file}; rate must be 10 or 20.
Jt128Config read_jt128_config(const ConfigNode& node);

// One frame's rays, sorted by firing time so that the rays of any time interval are one
// contiguous range (the rotational sweep: each physics substep casts exactly its own range).
struct LidarRayPattern {
  std::vector<Eigen::Vector3f> direction_S;  // unit vectors, sensor frame      (R)
  std::vector<float> time_s;                 // firing time from frame start     (R)
  std::vector<std::uint16_t> channel;        // 0-based channel index            (R)
  std::vector<std::uint16_t> column;         // column index                      (R)

  std::size_t size() const { return time_s.size(); }
  // Index range [first, last) of rays with t0 <= time < t1 (times relative to frame start).
  std::pair<std::size_t, std::size_t> rays_between(float t0_s, float t1_s) const;
};

// The frame pattern for a set of channel elevations/offsets (after calibration jitter).
LidarRayPattern make_jt128_pattern(const Jt128Config& config,
                                   std::span<const LidarChannel> channels);

// Per-episode calibration: each channel's elevation and azimuth offset moved by a uniform draw in
// +-jitter (the spread of real units' calibration files).
std::vector<LidarChannel> jitter_channels(std::span<const LidarChannel> nominal, float jitter_deg,
                                          RandomEngine& rng);

// The range a real unit reports for a true range: nullopt outside [min, max]; else with Gaussian
// noise and quantized to the range quantum.
std::optional<float> measure_lidar_range(const Jt128Config& config, float true_range_m,
                                         RandomEngine& rng);
// The same with the noise's standard-normal draw given (the sensor rig draws it per ray from a
// key, so that a ray's noise does not depend on which other rays were cast).
std::optional<float> measure_lidar_range(const Jt128Config& config, float true_range_m,
                                         double standard_normal_draw);

}  // namespace unipoint
