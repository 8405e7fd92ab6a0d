#include "sensors/voxel_grid.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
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
  const auto cells = static_cast<std::size_t>(dims_.prod());
  if (cells >= (std::size_t{1} << 31)) {
    throw std::invalid_argument("voxel grid: " + std::to_string(cells) + " cells are too many for one dense grid");
  }
  sink_ = static_cast<std::uint32_t>(cells);
#if UNIPOINT_VOXEL_SSE2
  lanes_.min = _mm_setr_ps(crop_B_.min_B.x(), crop_B_.min_B.y(), crop_B_.min_B.z(), 0.0f);
  lanes_.inv = _mm_setr_ps(inv_voxel_m_, inv_voxel_m_, inv_voxel_m_, 0.0f);
  lanes_.dims = _mm_setr_ps(dims_f_.x(), dims_f_.y(), dims_f_.z(), 1.0f);
  lanes_.min_x = _mm_set1_ps(crop_B_.min_B.x());
  lanes_.min_y = _mm_set1_ps(crop_B_.min_B.y());
  lanes_.min_z = _mm_set1_ps(crop_B_.min_B.z());
  lanes_.inv4 = _mm_set1_ps(inv_voxel_m_);
  lanes_.dims_x = _mm_set1_ps(dims_f_.x());
  lanes_.dims_y = _mm_set1_ps(dims_f_.y());
  lanes_.dims_z = _mm_set1_ps(dims_f_.z());
  lanes_.sink4 = _mm_set1_epi32(static_cast<int>(sink_));
#else
  lanes_.min_B = crop_B_.min_B;
  lanes_.inv = inv_voxel_m_;
  lanes_.dims_f = dims_f_;
#endif
  lanes_.dx = static_cast<std::uint32_t>(dims_.x());
  lanes_.dy = static_cast<std::uint32_t>(dims_.y());
  lanes_.sink = sink_;
  lanes_.wide = sink_ < (std::uint32_t{1} << 24);
  cells_.resize(cells + 1);
  touched_.assign((cells + 1 + 15) / 16 * 16, Mark::kUntouched);
  occupied_.resize(cells + 1);
}

namespace {

// Calls f(i) for every nonzero byte of `flags` (size a multiple of 16), in ascending order.
template <class Flag, class F>
void for_each_set(const std::vector<Flag>& flags, F&& f) {
  static_assert(sizeof(Flag) == 1);
  const auto* b = reinterpret_cast<const std::uint8_t*>(flags.data());
  for (std::size_t w = 0; w < flags.size(); w += 16) {
#if UNIPOINT_VOXEL_SSE2
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + w));
    auto m = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_setzero_si128()))) ^ 0xFFFFu;
#else
    unsigned m = 0;
    for (unsigned k = 0; k < 16; ++k) m |= static_cast<unsigned>(b[w + k] != 0) << k;
#endif
    for (; m != 0; m &= m - 1) f(w + static_cast<std::size_t>(std::countr_zero(m)));
  }
}

}  // namespace

void VoxelGrid::clear() {
  // every touched cell (the sink among them) back to zero, then the marks
  for_each_set(touched_, [&](std::size_t c) { cells_[c] = Cell{}; });
  std::fill(touched_.begin(), touched_.end(), Mark::kUntouched);
  occupied_count_ = 0;
  occupied_valid_ = true;
}

std::size_t VoxelGrid::add(std::span<const Point> points_B) {
  const Adder a = adder();
  std::size_t inside = 0;
#if UNIPOINT_VOXEL_SSE2
  // x, y, z and time_s in one load; lane 3 replaced by 1
  static_assert(offsetof(Point, p) == 0 && offsetof(Point, time_s) == 12 && sizeof(Point) >= 16);
  const __m128 xyz_mask = _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0));
  const __m128 w1 = _mm_setr_ps(0.0f, 0.0f, 0.0f, 1.0f);
  const Point* pts = points_B.data();
  const std::size_t n = points_B.size();
  std::size_t i = 0;
  if (a.wide()) {
    static constexpr std::uint8_t kBits[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
    const __m128 all = _mm_castsi128_ps(_mm_set1_epi32(-1));
    for (; i + 4 <= n; i += 4) {
      const __m128 p[4] = {_mm_or_ps(_mm_and_ps(_mm_loadu_ps(pts[i].p.data()), xyz_mask), w1),
                           _mm_or_ps(_mm_and_ps(_mm_loadu_ps(pts[i + 1].p.data()), xyz_mask), w1),
                           _mm_or_ps(_mm_and_ps(_mm_loadu_ps(pts[i + 2].p.data()), xyz_mask), w1),
                           _mm_or_ps(_mm_and_ps(_mm_loadu_ps(pts[i + 3].p.data()), xyz_mask), w1)};
      __m128 x = p[0], y = p[1], z = p[2], w = p[3];
      _MM_TRANSPOSE4_PS(x, y, z, w);
      inside += kBits[a.add4(x, y, z, all, p)];
    }
  }
  for (; i < n; ++i) {
    const __m128 p = _mm_or_ps(_mm_and_ps(_mm_loadu_ps(pts[i].p.data()), xyz_mask), w1);
    inside += a.add_xyz1(p, true);
  }
#else
  for (const Point& pt : points_B) inside += a.add(pt.p);
#endif
  return inside;
}

std::span<const std::uint32_t> VoxelGrid::occupied() const {
  if (!occupied_valid_) {
    // the marked cells in ascending order (the sink, the last one, left out): the same list a
    // sort of the cells in first-hit order would give
    // (written unconditionally, counted unless the sink)
    std::uint32_t* out = occupied_.data();
    std::size_t n = 0;
    for_each_set(touched_, [&](std::size_t c) {
      out[n] = static_cast<std::uint32_t>(c);
      n += c != sink_;
    });
    occupied_count_ = n;
    occupied_valid_ = true;
  }
  return {occupied_.data(), occupied_count_};
}

Eigen::Vector3f VoxelGrid::mean_B(std::uint32_t cell) const {
  if (cell >= sink_) throw std::out_of_range("voxel grid: cell index out of range");
  const Cell& c = cells_[cell];
  if (c.v[3] == 0.0f) throw std::out_of_range("voxel grid: mean of an empty cell");
  return Eigen::Vector3f(c.v[0], c.v[1], c.v[2]) / c.v[3];
}

}  // namespace unipoint
