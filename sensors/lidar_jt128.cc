#include "sensors/lidar_jt128.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace unipoint {
namespace {


float parse_field(const std::string& text, const std::filesystem::path& csv, int line,
                  const char* field) {
  try {
    std::size_t used = 0;
    const float v = std::stof(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw std::runtime_error(csv.string() + ":" + std::to_string(line) + ": field '" + field +
                           "': expected a number, got '" + text + "'");
}

}  // namespace

std::filesystem::path default_jt128_channel_file() {
  return std::filesystem::path(UNIPOINT_SENSOR_DATA_DIR) / "jt128_channels.csv";
}

std::vector<LidarChannel> load_lidar_channels(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error(csv.string() + ": cannot open LiDAR channel table");
  std::string line;
  int line_no = 0;
  std::vector<LidarChannel> channels;
  const std::string expected_header =
      "channel,elev_mean_deg,elev_min_deg,elev_max_deg,az_offset_mean_deg,firetime_us";
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (channels.empty() && line.rfind("channel", 0) == 0) {
      if (line != expected_header) {
        throw std::runtime_error(csv.string() + ":" + std::to_string(line_no) +
                                 ": header: expected '" + expected_header + "'");
      }
      continue;
    }
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    if (fields.size() != 6) {
      throw std::runtime_error(csv.string() + ":" + std::to_string(line_no) + ": expected 6 fields, got " +
                               std::to_string(fields.size()));
    }
    LidarChannel c{};
    c.elevation_deg = parse_field(fields[1], csv, line_no, "elev_mean_deg");
    c.azimuth_offset_deg = parse_field(fields[4], csv, line_no, "az_offset_mean_deg");
    c.fire_time_s = parse_field(fields[5], csv, line_no, "firetime_us") * 1e-6f;
    if (c.elevation_deg < -90.0f || c.elevation_deg > 90.0f) {
      throw std::runtime_error(csv.string() + ":" + std::to_string(line_no) +
                               ": field 'elev_mean_deg': expected a value in [-90, 90]");
    }
    channels.push_back(c);
  }
  if (channels.empty()) throw std::runtime_error(csv.string() + ": no channels");
  return channels;
}

int Jt128Config::columns_per_frame() const {
  return static_cast<int>(std::lround(1.0 / (rate_hz * column_period_s)));
}

Jt128Config read_jt128_config(const ConfigNode& node) {
  Jt128Config cfg;
  MapReader r(node);
  r.read("rate_hz", &cfg.rate_hz);
  r.read("range_min_m", &cfg.range_min_m);
  r.read("range_max_m", &cfg.range_max_m);
  r.read("range_quantum_m", &cfg.range_quantum_m);
  r.read("range_noise_sigma_m", &cfg.range_noise_sigma_m);
  r.read("calibration_jitter_deg", &cfg.calibration_jitter_deg);
  std::string channel_file;
  r.read("channel_file", &channel_file);
  r.finish();
  if (cfg.rate_hz != 10.0 && cfg.rate_hz != 20.0) {
    node.fail_key("rate_hz", "expected 10 or 20 (Hz), the JT128's two spin rates");
  }
  if (!(cfg.range_min_m >= 0 && cfg.range_max_m > cfg.range_min_m)) {
    node.fail("expected 0 <= range_min_m < range_max_m");
  }
  if (cfg.range_quantum_m < 0 || cfg.range_noise_sigma_m < 0 || cfg.calibration_jitter_deg < 0) {
    node.fail("range_quantum_m, range_noise_sigma_m and calibration_jitter_deg must be >= 0");
  }
  if (!channel_file.empty()) {
    // relative to the YAML file that names it
    const std::filesystem::path p(channel_file);
    cfg.channel_file = p.is_absolute() ? p : std::filesystem::path(node.source()).parent_path() / p;
  }
  return cfg;
}

std::pair<std::size_t, std::size_t> LidarRayPattern::rays_between(float t0_s, float t1_s) const {
  const auto first = std::lower_bound(time_s.begin(), time_s.end(), t0_s);
  const auto last = std::lower_bound(first, time_s.end(), t1_s);
  return {static_cast<std::size_t>(first - time_s.begin()),
          static_cast<std::size_t>(last - time_s.begin())};
}

LidarRayPattern make_jt128_pattern(const Jt128Config& config,
                                   std::span<const LidarChannel> channels) {
  const int columns = config.columns_per_frame();
  const double column_deg = 360.0 / columns;
  struct Ray {
    float t;
    std::uint16_t channel, column;
  };
  std::vector<Ray> rays;
  rays.reserve(static_cast<std::size_t>(columns) * channels.size());
  for (int col = 0; col < columns; ++col) {
    for (std::size_t ch = 0; ch < channels.size(); ++ch) {
      const double t = col * config.column_period_s + channels[ch].fire_time_s;
      rays.push_back({static_cast<float>(t), static_cast<std::uint16_t>(ch),
                      static_cast<std::uint16_t>(col)});
    }
  }
  // stable on (time, column, channel) so equal firing times keep a fixed order
  std::stable_sort(rays.begin(), rays.end(), [](const Ray& a, const Ray& b) { return a.t < b.t; });

  LidarRayPattern p;
  p.direction_S.reserve(rays.size());
  p.time_s.reserve(rays.size());
  p.channel.reserve(rays.size());
  p.column.reserve(rays.size());
  for (const Ray& r : rays) {
    const LidarChannel& c = channels[r.channel];
    // the head turns counter-clockwise seen from +z: azimuth grows with the column
    const double az = (r.column * column_deg + c.azimuth_offset_deg) * M_PI / 180.0;
    const double el = c.elevation_deg * M_PI / 180.0;
    p.direction_S.emplace_back(static_cast<float>(std::cos(el) * std::cos(az)),
                               static_cast<float>(std::cos(el) * std::sin(az)),
                               static_cast<float>(std::sin(el)));
    p.time_s.push_back(r.t);
    p.channel.push_back(r.channel);
    p.column.push_back(r.column);
  }
  return p;
}

std::vector<LidarChannel> jitter_channels(std::span<const LidarChannel> nominal, float jitter_deg,
                                          RandomEngine& rng) {
  std::vector<LidarChannel> out(nominal.begin(), nominal.end());
  for (LidarChannel& c : out) {
    c.elevation_deg += static_cast<float>(uniform(rng, -jitter_deg, jitter_deg));
    c.azimuth_offset_deg += static_cast<float>(uniform(rng, -jitter_deg, jitter_deg));
  }
  return out;
}

std::optional<float> measure_lidar_range(const Jt128Config& config, float true_range_m,
                                         double standard_normal_draw) {
  if (!(true_range_m >= config.range_min_m && true_range_m <= config.range_max_m)) {
    return std::nullopt;
  }
  float r = true_range_m;
  if (config.range_noise_sigma_m > 0) {
    r += static_cast<float>(config.range_noise_sigma_m * standard_normal_draw);
  }
  if (config.range_quantum_m > 0) {
    r = std::round(r / config.range_quantum_m) * config.range_quantum_m;
  }
  return std::max(r, config.range_min_m);
}

std::optional<float> measure_lidar_range(const Jt128Config& config, float true_range_m,
                                         RandomEngine& rng) {
  if (!(true_range_m >= config.range_min_m && true_range_m <= config.range_max_m)) {
    return std::nullopt;
  }
  return measure_lidar_range(config, true_range_m,
                             config.range_noise_sigma_m > 0 ? standard_normal(rng) : 0.0);
}

}  // namespace unipoint
