#pragma once
// Fusion of the sensors' frames into one base-frame cloud. Each source's points are moved from
// its sensor frame S to the base frame B with the sensor's pose in B at that frame's capture
// (T_BS: a fixed mount for the cameras, mount x head joints for the head LiDAR). Nothing
// re-registers frames against each other or compensates motion within a sweep — as on the robot.

#include <Eigen/Geometry>

#include <span>

#include "sensors/box_B.h"
#include "sensors/point_cloud.h"

namespace unipoint {

struct SensorFrameView {
  std::span<const Point> points_S;  // in the sensor frame at capture
  Eigen::Isometry3f T_BS;           // sensor pose in the base frame at capture
};

// Appends every frame's points to `cloud_B`, dropping those inside `torso_B` (the robot's own
// body). Returns the number of points dropped by the torso box.
std::size_t fuse_to_base(std::span<const SensorFrameView> frames, const BoxB& torso_B,
                         PointCloud* cloud_B);

}  // namespace unipoint
