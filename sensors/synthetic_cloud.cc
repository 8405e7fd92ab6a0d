#include "sensors/synthetic_cloud.h"

#include <cmath>

#include "core/random_stream.h"

namespace unipoint {

std::vector<Point> synthetic_terrain_frame(std::size_t n, PointSource source, std::uint64_t seed) {
  auto rng = make_stream(seed, 0, 0, StreamPurpose::kGeneric);
  std::vector<Point> pts(n);
  for (Point& p : pts) {
    const double far = uniform01(rng) < 0.3 ? 3.0 : 1.0;  // 30% fall outside the box
    const double x = uniform(rng, -1.1 * far, 1.3 * far);
    const double y = uniform(rng, -0.7 * far, 0.7 * far);
    const double step = std::floor((x + 1.1) / 0.3) * 0.15;
    const double z = uniform01(rng) < 0.8 ? -0.9 + step : uniform(rng, -0.9, 0.1);
    p.p = Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    p.source = source;
  }
  return pts;
}

SyntheticSensorSet synthetic_sensor_set(std::size_t lidar_points, std::size_t points_per_camera) {
  SyntheticSensorSet set;
  set.lidar = synthetic_terrain_frame(lidar_points, PointSource::kLidar, 1);
  set.front = synthetic_terrain_frame(points_per_camera, PointSource::kCameraFront, 2);
  set.rear = synthetic_terrain_frame(points_per_camera, PointSource::kCameraRear, 3);
  return set;
}

}  // namespace unipoint
