#pragma once
// Point clouds as the sensors hand them to the point pipeline.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace unipoint {

// Which sensor a point came from (kept per point, so a failed modality removes exactly its own).
enum class PointSource : std::uint8_t { kLidar = 0, kCameraFront = 1, kCameraRear = 2, kOutlier = 3 };

// One point: position, capture time and source. Frame is given by the container's name.
struct Point {
  Eigen::Vector3f p;     // position (m), in the frame the owning cloud names
  float time_s = 0.0f;   // capture time (s, simulation clock)
  PointSource source = PointSource::kLidar;
};

// A cloud in one frame; the frame is part of the variable name at use sites (cloud_B, cloud_S).
struct PointCloud {
  std::vector<Point> points;

  void clear() { points.clear(); }
  std::size_t size() const { return points.size(); }
};

}  // namespace unipoint
