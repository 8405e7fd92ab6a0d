#pragma once
// Dense voxel grid over the crop box: each occupied voxel is replaced by the mean of its points.
// The box is small and fixed (24 x 14 x 16 = 5,376 cells at 0.1 m), so a dense array beats
// hashing: no allocation per frame, and clearing touches only the cells the last frame occupied.

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

#include "sensors/box_B.h"
#include "sensors/point_cloud.h"

namespace unipoint {

class VoxelGrid {
 public:
  // `voxel_m` must divide the box extents to within 1e-4 m (the paper's 0.05, 0.1, 0.2 m do).
  VoxelGrid(const BoxB& crop_B, float voxel_m);

  // Empties the grid (O(occupied cells)).
  void clear();
  // Adds base-frame points; points outside the half-open crop box are ignored.
  // Returns how many were inside.
  std::size_t add(std::span<const Point> points_B);
  std::size_t add(const Eigen::Vector3f& p_B);

  // Occupied cells in ascending linear-index order (canonical: independent of point order).
  std::span<const std::uint32_t> occupied() const;
  // Mean of the points in a cell (base frame, m).
  Eigen::Vector3f mean_B(std::uint32_t cell) const;
  std::uint32_t count(std::uint32_t cell) const { return cells_[cell].count; }

  // Linear index of the cell holding p_B, or -1 when outside the crop box.
  std::int64_t cell_of(const Eigen::Vector3f& p_B) const;

  const Eigen::Vector3i& dims() const { return dims_; }
  float voxel_m() const { return voxel_m_; }
  const BoxB& crop_B() const { return crop_B_; }

 private:
  struct Cell {
    // float sums: a cell holds at most a few thousand points within 0.1 m, so the mean's
    // rounding error stays below a micrometre
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    std::uint32_t count = 0;
  };

  BoxB crop_B_;
  float voxel_m_;
  Eigen::Vector3i dims_;
  Eigen::Array3f dims_f_;  // dims_ as floats, for the inside test in voxel coordinates
  float inv_voxel_m_;
  std::vector<Cell> cells_;
  mutable std::vector<std::uint32_t> occupied_;  // in first-hit order until sorted
  mutable bool occupied_sorted_ = true;
  // one bit per cell: the ascending occupied list is read off it in O(cells / 64 + occupied)
  // instead of sorting the first-hit list
  std::vector<std::uint64_t> occupied_bits_;
};

// per point, in the caller's loop: kept inline

inline std::int64_t VoxelGrid::cell_of(const Eigen::Vector3f& p_B) const {
  // voxel coordinates; the half-open test 0 <= u < dims is the crop test too (and rejects NaN,
  // for which every comparison is false), so inside the box truncation is floor
  const Eigen::Array3f u = (p_B - crop_B_.min_B).array() * inv_voxel_m_;
  if (!((u >= 0.0f).all() && (u < dims_f_).all())) return -1;
  const int ix = static_cast<int>(u.x()), iy = static_cast<int>(u.y()), iz = static_cast<int>(u.z());
  return (static_cast<std::int64_t>(iz) * dims_.y() + iy) * dims_.x() + ix;
}

inline std::size_t VoxelGrid::add(const Eigen::Vector3f& p_B) {
  const std::int64_t c = cell_of(p_B);
  if (c < 0) return 0;
  Cell& cell = cells_[static_cast<std::size_t>(c)];
  if (cell.count == 0) {
    if (!occupied_.empty() && occupied_.back() > c) occupied_sorted_ = false;
    occupied_.push_back(static_cast<std::uint32_t>(c));
    occupied_bits_[static_cast<std::size_t>(c) >> 6] |= std::uint64_t{1} << (c & 63);
  }
  ++cell.count;
  cell.sum += p_B;
  return 1;
}

}  // namespace unipoint
