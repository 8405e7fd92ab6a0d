#include "sensors/voxel_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace unipoint {

VoxelGrid::VoxelGrid(const BoxB& crop_B, float voxel_m) : crop_B_(crop_B), voxel_m_(voxel_m) {
  if (!(voxel_m > 0.0f) || !std::isfinite(voxel_m)) {
    throw std::invalid_argument("voxel grid: voxel size must be a positive number of metres, got " +
                                std::to_string(voxel_m));
  }
  const Eigen::Vector3f extent = crop_B.extent();
  for (int a = 0; a < 3; ++a) {
    const double cells = static_cast<double>(extent[a]) / voxel_m;
    const double rounded = std::round(cells);
    if (rounded < 1 || std::abs(cells - rounded) * voxel_m > 1e-4) {
      throw std::invalid_argument("voxel grid: voxel size " + std::to_string(voxel_m) +
                                  " m does not divide the crop box extent " +
                                  std::to_string(extent[a]) + " m on axis " + "xyz"[a]);
    }
    dims_[a] = static_cast<int>(rounded);
  }
  cells_.resize(static_cast<std::size_t>(dims_.prod()));
  occupied_.reserve(cells_.size());
}

void VoxelGrid::clear() {
  for (std::uint32_t c : occupied_) cells_[c] = Cell{};
  occupied_.clear();
  occupied_sorted_ = true;
}

std::int64_t VoxelGrid::cell_of(const Eigen::Vector3f& p_B) const {
  if (!crop_B_.contains(p_B)) return -1;  // also rejects NaN: every comparison is false
  std::int64_t index = 0;
  for (int a = 2; a >= 0; --a) {
    // double keeps the floor exact enough that a cell boundary maps one way, consistently
    const double u = (static_cast<double>(p_B[a]) - crop_B_.min_B[a]) / voxel_m_;
    const int i = std::clamp(static_cast<int>(std::floor(u)), 0, dims_[a] - 1);
    index = index * dims_[a] + i;
  }
  return index;
}

std::size_t VoxelGrid::add(const Eigen::Vector3f& p_B) {
  const std::int64_t c = cell_of(p_B);
  if (c < 0) return 0;
  Cell& cell = cells_[static_cast<std::size_t>(c)];
  if (cell.count == 0) {
    if (!occupied_.empty() && occupied_.back() > c) occupied_sorted_ = false;
    occupied_.push_back(static_cast<std::uint32_t>(c));
  }
  ++cell.count;
  cell.sum[0] += p_B.x();
  cell.sum[1] += p_B.y();
  cell.sum[2] += p_B.z();
  return 1;
}

std::size_t VoxelGrid::add(std::span<const Point> points_B) {
  std::size_t inside = 0;
  for (const Point& pt : points_B) inside += add(pt.p);
  return inside;
}

std::span<const std::uint32_t> VoxelGrid::occupied() const {
  if (!occupied_sorted_) {
    std::sort(occupied_.begin(), occupied_.end());
    occupied_sorted_ = true;
  }
  return occupied_;
}

Eigen::Vector3f VoxelGrid::mean_B(std::uint32_t cell) const {
  const Cell& c = cells_.at(cell);
  if (c.count == 0) throw std::out_of_range("voxel grid: mean of an empty cell");
  const double n = c.count;
  return Eigen::Vector3f(static_cast<float>(c.sum[0] / n), static_cast<float>(c.sum[1] / n),
                         static_cast<float>(c.sum[2] / n));
}

}  // namespace unipoint
