#pragma once
// Downward ray scans of the terrain: the privileged height scans of the reward and termination
// (1.1 x 1.1 m and 1.7 x 1.1 m grids around the base), the height-sampling baseline's 0.1 m
// height map in the base frame, and the 7 x 3 foot-sole scan. All cast vertical rays into the
// terrain's Embree scene (terrains/embree_scene.h) — the same triangles Bullet collides with.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

#include "terrains/embree_scene.h"

namespace unipoint {

// A rectangular grid of sample points in a frame aligned with the base's heading (yaw only:
// the scan stays horizontal when the base tilts), centred at (center_x, center_y) in that frame.
struct ScanGrid {
  int nx = 11;            // samples along the heading
  int ny = 11;            // samples to the left
  double spacing_m = 0.1;
  double center_x_m = 0.0;
  double center_y_m = 0.0;

  int size() const { return nx * ny; }
  // Sample (i, j) in the heading frame, i along x (back to front), j along y (right to left).
  Eigen::Vector2d offset(int i, int j) const;
};

// The paper's scans: 1.1 x 1.1 m (reward plane) and 1.7 x 1.1 m (termination plane), 0.1 m.
ScanGrid reward_plane_scan_grid();
ScanGrid termination_plane_scan_grid();
// The height map of the height-sampling baseline (docs/observation.md): 17 x 11 at 0.1 m.
ScanGrid height_map_scan_grid();

// Casts the grid's rays straight down from `ray_top_z_m` above the base and returns the hit
// points in the world (z = NaN where a ray found nothing within `max_drop_m`), row-major (i, j).
void scan_heights_W(const EmbreeScene& terrain, const Eigen::Vector3d& base_W, double yaw_rad,
                    const ScanGrid& grid, double ray_top_z_m, double max_drop_m,
                    std::vector<Eigen::Vector3d>* points_W, std::vector<Ray>* scratch_rays,
                    std::vector<RayHit>* scratch_hits);

// The foot-sole scan: a 7 x 3 grid at 4 cm in the sole frame F (x toe-ward, z up, origin at the
// sole's centre). Each ray starts `start_above_m` above the sole plane and goes down along -z_F;
// the result is the signed deviation of the terrain from the sole plane, positive above it, NaN
// when nothing was found within `start_above_m + max_below_m`.
struct SoleScanConfig {
  int nx = 7, ny = 3;
  double spacing_m = 0.04;
  double start_above_m = 0.10;
  double max_below_m = 0.50;
};
void scan_sole(const EmbreeScene& terrain, const Eigen::Isometry3d& X_WF, const SoleScanConfig& cfg,
               std::vector<double>* deviation_m, std::vector<Ray>* scratch_rays,
               std::vector<RayHit>* scratch_hits);

}  // namespace unipoint
