#include "sensors/voxel_grid.h"

#include <algorithm>
#include <bit>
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
  dims_f_ = dims_.cast<float>().array();
  inv_voxel_m_ = 1.0f / voxel_m;
  cells_.resize(static_cast<std::size_t>(dims_.prod()));
  occupied_.reserve(cells_.size());
  occupied_bits_.assign((cells_.size() + 63) / 64, 0);
}

void VoxelGrid::clear() {
  for (std::uint32_t c : occupied_) cells_[c] = Cell{};
  occupied_.clear();
  occupied_sorted_ = true;
  std::fill(occupied_bits_.begin(), occupied_bits_.end(), 0);
}

std::size_t VoxelGrid::add(std::span<const Point> points_B) {
  std::size_t inside = 0;
  for (const Point& pt : points_B) inside += add(pt.p);
  return inside;
}

std::span<const std::uint32_t> VoxelGrid::occupied() const {
  if (!occupied_sorted_) {
    // the set bits in ascending order: the same list a sort would give
    std::size_t k = 0;
    for (std::size_t w = 0; w < occupied_bits_.size(); ++w) {
      for (std::uint64_t bits = occupied_bits_[w]; bits != 0; bits &= bits - 1) {
        occupied_[k++] = static_cast<std::uint32_t>(64 * w + static_cast<std::size_t>(std::countr_zero(bits)));
      }
    }
    occupied_sorted_ = true;
  }
  return occupied_;
}

Eigen::Vector3f VoxelGrid::mean_B(std::uint32_t cell) const {
  const Cell& c = cells_.at(cell);
  if (c.count == 0) throw std::out_of_range("voxel grid: mean of an empty cell");
  return c.sum / static_cast<float>(c.count);
}

}  // namespace unipoint
