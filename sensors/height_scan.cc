#include "sensors/height_scan.h"

#include <cmath>
#include <limits>

namespace unipoint {

Eigen::Vector2d ScanGrid::offset(int i, int j) const {
  return Eigen::Vector2d(center_x_m + (i - 0.5 * (nx - 1)) * spacing_m,
                         center_y_m + (j - 0.5 * (ny - 1)) * spacing_m);
}

ScanGrid reward_plane_scan_grid() { return ScanGrid{12, 12, 0.1, 0.0, 0.0}; }
ScanGrid termination_plane_scan_grid() { return ScanGrid{18, 12, 0.1, 0.0, 0.0}; }
ScanGrid height_map_scan_grid() { return ScanGrid{17, 11, 0.1, 0.0, 0.0}; }

void scan_heights_W(const EmbreeScene& terrain, const Eigen::Vector3d& base_W, double yaw_rad,
                    const ScanGrid& grid, double ray_top_z_m, double max_drop_m,
                    std::vector<Eigen::Vector3d>* points_W, std::vector<Ray>* rays,
                    std::vector<RayHit>* hits) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  rays->resize(static_cast<std::size_t>(grid.size()));
  hits->resize(rays->size());
  const float top = static_cast<float>(base_W.z() + ray_top_z_m);
  for (int i = 0; i < grid.nx; ++i) {
    for (int j = 0; j < grid.ny; ++j) {
      const Eigen::Vector2d o = grid.offset(i, j);
      Ray& r = (*rays)[static_cast<std::size_t>(i * grid.ny + j)];
      r.origin_W = Eigen::Vector3f(static_cast<float>(base_W.x() + c * o.x() - s * o.y()),
                                   static_cast<float>(base_W.y() + s * o.x() + c * o.y()), top);
      r.dir_W = Eigen::Vector3f(0.0f, 0.0f, -1.0f);
      r.tmax = static_cast<float>(ray_top_z_m + max_drop_m);
    }
  }
  terrain.intersect(*rays, *hits);
  points_W->resize(rays->size());
  for (std::size_t k = 0; k < rays->size(); ++k) {
    const Ray& r = (*rays)[k];
    const RayHit& h = (*hits)[k];
    (*points_W)[k] = Eigen::Vector3d(
        r.origin_W.x(), r.origin_W.y(),
        h.status == RayStatus::kHit ? static_cast<double>(r.origin_W.z()) - h.distance
                                    : std::numeric_limits<double>::quiet_NaN());
  }
}

void scan_sole(const EmbreeScene& terrain, const Eigen::Isometry3d& X_WF, const SoleScanConfig& cfg,
               std::vector<double>* deviation_m, std::vector<Ray>* rays, std::vector<RayHit>* hits) {
  const std::size_t n = static_cast<std::size_t>(cfg.nx * cfg.ny);
  rays->resize(n);
  hits->resize(n);
  const Eigen::Vector3d down_W = -X_WF.linear().col(2);
  for (int i = 0; i < cfg.nx; ++i) {
    for (int j = 0; j < cfg.ny; ++j) {
      const Eigen::Vector3d p_F((i - 0.5 * (cfg.nx - 1)) * cfg.spacing_m,
                                (j - 0.5 * (cfg.ny - 1)) * cfg.spacing_m, cfg.start_above_m);
      Ray& r = (*rays)[static_cast<std::size_t>(i * cfg.ny + j)];
      r.origin_W = (X_WF * p_F).cast<float>();
      r.dir_W = down_W.cast<float>();
      r.tmax = static_cast<float>(cfg.start_above_m + cfg.max_below_m);
    }
  }
  terrain.intersect(*rays, *hits);
  deviation_m->resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const RayHit& h = (*hits)[k];
    (*deviation_m)[k] = h.status == RayStatus::kHit
                            ? cfg.start_above_m - h.distance
                            : std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace unipoint
