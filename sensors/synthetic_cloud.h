#pragma once
// Terrain-like synthetic sensor frames for benchmarks of the point pipeline: points on a stepped
// floor 0.9 m below the base plus vertical faces, 30% of them beyond the crop box (the shape of a
// crop-aware JT128 frame or a D435i frame), in the base frame.

#include <array>
#include <cstdint>
#include <vector>

#include "sensors/box_B.h"
#include "sensors/point_cloud.h"
#include "sensors/point_fusion.h"

namespace unipoint {

std::vector<Point> synthetic_terrain_frame(std::size_t n, PointSource source, std::uint64_t seed);

// One policy step's frames: LiDAR and the two cameras (identity mounts), and a torso box.
// The defaults are the training setting: a crop-aware JT128 frame and two 96 x 64 D435i frames.
struct SyntheticSensorSet {
  std::vector<Point> lidar, front, rear;
  BoxB torso_B{Eigen::Vector3f(-0.15f, -0.2f, -0.1f), Eigen::Vector3f(0.15f, 0.2f, 0.2f)};

  std::array<SensorFrameView, 3> views() const {
    return {SensorFrameView{lidar, Eigen::Isometry3f::Identity()},
            SensorFrameView{front, Eigen::Isometry3f::Identity()},
            SensorFrameView{rear, Eigen::Isometry3f::Identity()}};
  }
  std::size_t size() const { return lidar.size() + front.size() + rear.size(); }
};

SyntheticSensorSet synthetic_sensor_set(std::size_t lidar_points = 10000,
                                        std::size_t points_per_camera = 6144);

}  // namespace unipoint
