#pragma once
// Dense voxel grid over the crop box: each occupied voxel is replaced by the mean of its points.
// The box is small and fixed (24 x 14 x 16 = 5,376 cells at 0.1 m), so a dense array beats
// hashing: no allocation per frame, and clearing touches only the cells the last frame occupied.
//
// Adding a point has no data-dependent branch (a third of a frame's points fall outside the box,
// in no predictable order): a point outside the box goes to one extra sink cell that is never
// read, a cell is (sum x, sum y, sum z, count) in one 16-byte vector so that one SSE add updates
// it, and a byte per cell marks the touched ones: the canonical occupied list and what to clear.
// The arithmetic is the scalar one lane by lane: the same sums, means and tokens bit for bit.

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

// UNIPOINT_NO_SIMD (CMake option UNIPOINT_SCALAR_POINT_PIPELINE) selects the scalar path on x86
// too, so that it is built and tested (the ASan preset)
#if defined(__SSE2__) && !defined(UNIPOINT_NO_SIMD)
#include <emmintrin.h>
#define UNIPOINT_VOXEL_SSE2 1
#else
#define UNIPOINT_VOXEL_SSE2 0
#endif

#include "sensors/box_B.h"
#include "sensors/point_cloud.h"

namespace unipoint {

class VoxelGrid {
  struct alignas(16) Cell {
    // float sums: a cell holds at most a few thousand points within 0.1 m, so the mean's rounding
    // error stays below a micrometre. The count is a float too (exact below 2^24 points in one
    // cell in one frame; a whole JT128 frame is 57,600 points), so that one vector add updates
    // sums and count together.
    float v[4] = {0.0f, 0.0f, 0.0f, 0.0f};  // sum x, sum y, sum z, count
  };
  // a touched cell's mark (not a char type: a store to it cannot alias the floats and pointers
  // of the loop around it)
  enum class Mark : std::uint8_t { kUntouched = 0, kTouched = 1 };
  // the constants of the per-point add, computed once
  struct Lanes {
#if UNIPOINT_VOXEL_SSE2
    __m128 min, inv, dims;  // (x, y, z) of the box min, 1 / voxel, cell counts; lane 3: 0, 0, 1
    __m128 min_x, min_y, min_z, inv4, dims_x, dims_y, dims_z;  // broadcast, for Adder::add4
    __m128i sink4;
#else
    Eigen::Vector3f min_B;
    float inv;
    Eigen::Array3f dims_f;
#endif
    std::uint32_t dx, dy, sink;
    bool wide;  // Adder::add4 may be used (fewer than 2^24 cells)
  };

 public:
  // `voxel_m` must divide the box extents to within 1e-4 m (the paper's 0.05, 0.1, 0.2 m do).
  VoxelGrid(const BoxB& crop_B, float voxel_m);

  // Empties the grid (O(occupied cells)).
  void clear();
  // Adds base-frame points; points outside the half-open crop box are ignored.
  // Returns how many were inside.
  std::size_t add(std::span<const Point> points_B);
  std::size_t add(const Eigen::Vector3f& p_B);

  // The per-point add with the grid's constants and storage held by value, for loops over points
  // (PointPipeline::push_frames). Valid while the grid lives and is not assigned to.
  class Adder;
  Adder adder();

  // Occupied cells in ascending linear-index order (canonical: independent of point order).
  std::span<const std::uint32_t> occupied() const;
  // Mean of the points in a cell (base frame, m).
  Eigen::Vector3f mean_B(std::uint32_t cell) const;
  std::uint32_t count(std::uint32_t cell) const {
    return static_cast<std::uint32_t>(cells_.at(cell).v[3]);
  }

  // Linear index of the cell holding p_B, or -1 when outside the crop box.
  std::int64_t cell_of(const Eigen::Vector3f& p_B) const;

  const Eigen::Vector3i& dims() const { return dims_; }
  float voxel_m() const { return voxel_m_; }
  const BoxB& crop_B() const { return crop_B_; }

 private:
#if UNIPOINT_VOXEL_SSE2
  // p = (x, y, z, 1) in the base frame. `keep` false sends the point to the sink (the torso box
  // test of the fusion loop, without a branch). Returns whether the point went into a cell.
  static std::size_t add_xyz1(const Lanes& k, Cell* cells, Mark* touched, __m128 p, bool keep) {
    // voxel coordinates; the half-open test 0 <= u < dims is the crop test too (and rejects NaN,
    // for which every comparison is false), so inside the box truncation is floor. Lane 3:
    // (1 - 0) * 0 = 0, inside [0, 1).
    const __m128 u = _mm_mul_ps(_mm_sub_ps(p, k.min), k.inv);
    const __m128 in = _mm_and_ps(_mm_cmpge_ps(u, _mm_setzero_ps()), _mm_cmplt_ps(u, k.dims));
    const bool inside = keep & (_mm_movemask_ps(in) == 0xF);
    // truncation of an out-of-range lane gives 0x80000000: unsigned arithmetic, then discarded
    const __m128i ijk = _mm_cvttps_epi32(u);
    const auto ix = static_cast<std::uint32_t>(_mm_cvtsi128_si32(ijk));
    const auto iy = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_shuffle_epi32(ijk, 0x55)));
    const auto iz = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_shuffle_epi32(ijk, 0xAA)));
    // select by mask, not `inside ? : `, which the compiler turns into a branch
    const std::uint32_t m = 0u - static_cast<std::uint32_t>(inside);
    const std::uint32_t c = (((iz * k.dy + iy) * k.dx + ix) & m) | (k.sink & ~m);
    float* cell = cells[c].v;
    _mm_store_ps(cell, _mm_add_ps(_mm_load_ps(cell), p));  // sums += (x, y, z), count += 1
    touched[c] = Mark::kTouched;
    return inside;
  }
#else
  static std::size_t add_one(const Lanes& k, Cell* cells, Mark* touched, const Eigen::Vector3f& p_B) {
    const Eigen::Array3f u = (p_B - k.min_B).array() * k.inv;
    const bool inside = (u >= 0.0f).all() && (u < k.dims_f).all();
    const std::uint32_t c =
        inside ? (static_cast<std::uint32_t>(u.z()) * k.dy + static_cast<std::uint32_t>(u.y())) * k.dx +
                     static_cast<std::uint32_t>(u.x())
               : k.sink;
    float* cell = cells[c].v;
    cell[0] += p_B.x();
    cell[1] += p_B.y();
    cell[2] += p_B.z();
    cell[3] += 1.0f;
    touched[c] = Mark::kTouched;
    return inside;
  }
#endif

  BoxB crop_B_;
  float voxel_m_;
  Eigen::Vector3i dims_;
  Eigen::Array3f dims_f_;  // dims_ as floats, for the inside test in voxel coordinates
  float inv_voxel_m_;
  std::uint32_t sink_;  // index of the extra cell that points outside the box go to (= cell count)
  Lanes lanes_;
  std::vector<Cell> cells_;  // dims_.prod() cells, then the sink
  // one mark per cell (the sink's included), set when a point lands there: one store per point,
  // and the ascending occupied list is read off it 16 cells per compare; clear() zeroes exactly
  // the cells it marks. Padded to a multiple of 16.
  std::vector<Mark> touched_;
  mutable std::vector<std::uint32_t> occupied_;  // room for every cell and the sink; the first
  mutable std::size_t occupied_count_ = 0;       // occupied_count_ are the list
  mutable bool occupied_valid_ = true;
};

// One point's add, in the caller's loop: kept inline.
class VoxelGrid::Adder {
 public:
#if UNIPOINT_VOXEL_SSE2
  std::size_t add_xyz1(__m128 p, bool keep) const { return VoxelGrid::add_xyz1(k_, cells_, touched_, p, keep); }
  std::size_t add(const Eigen::Vector3f& p_B) const {
    return add_xyz1(_mm_setr_ps(p_B.x(), p_B.y(), p_B.z(), 1.0f), true);
  }

  // Four points at once: their coordinates as lanes (x, y, z), `keep` all-ones in the lanes of
  // the points to add, and the same points as (x, y, z, 1) vectors for the cell updates, which
  // run in lane order (so each cell sums in point order, as add_xyz1 point by point would).
  // Returns the inside mask (bit k: point k went into a cell). Only when wide() is true.
  int add4(__m128 x, __m128 y, __m128 z, __m128 keep, const __m128 (&p)[4]) const {
    const __m128 ux = _mm_mul_ps(_mm_sub_ps(x, k_.min_x), k_.inv4);
    const __m128 uy = _mm_mul_ps(_mm_sub_ps(y, k_.min_y), k_.inv4);
    const __m128 uz = _mm_mul_ps(_mm_sub_ps(z, k_.min_z), k_.inv4);
    const __m128 zero = _mm_setzero_ps();
    __m128 in = _mm_and_ps(keep, _mm_and_ps(_mm_cmpge_ps(ux, zero), _mm_cmplt_ps(ux, k_.dims_x)));
    in = _mm_and_ps(in, _mm_and_ps(_mm_cmpge_ps(uy, zero), _mm_cmplt_ps(uy, k_.dims_y)));
    in = _mm_and_ps(in, _mm_and_ps(_mm_cmpge_ps(uz, zero), _mm_cmplt_ps(uz, k_.dims_z)));
    // the cell index ix + dx * (iy + dy * iz) from the truncated coordinates in float: exact,
    // every intermediate being an integer below the cell count (< 2^24, wide())
    const __m128 fx = _mm_cvtepi32_ps(_mm_cvttps_epi32(ux));
    const __m128 fy = _mm_cvtepi32_ps(_mm_cvttps_epi32(uy));
    const __m128 fz = _mm_cvtepi32_ps(_mm_cvttps_epi32(uz));
    const __m128i idx =
        _mm_cvttps_epi32(_mm_add_ps(fx, _mm_mul_ps(k_.dims_x, _mm_add_ps(fy, _mm_mul_ps(k_.dims_y, fz)))));
    const __m128i in_i = _mm_castps_si128(in);
    alignas(16) std::uint32_t c[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(c),
                    _mm_or_si128(_mm_and_si128(in_i, idx), _mm_andnot_si128(in_i, k_.sink4)));
    for (int i = 0; i < 4; ++i) {
      float* cell = cells_[c[i]].v;
      _mm_store_ps(cell, _mm_add_ps(_mm_load_ps(cell), p[i]));
      touched_[c[i]] = Mark::kTouched;
    }
    return _mm_movemask_ps(in);
  }
#else
  std::size_t add(const Eigen::Vector3f& p_B) const { return VoxelGrid::add_one(k_, cells_, touched_, p_B); }
#endif
  bool wide() const { return k_.wide; }

 private:
  friend class VoxelGrid;
  Lanes k_;
  Cell* cells_;
  Mark* touched_;
};

inline VoxelGrid::Adder VoxelGrid::adder() {
  occupied_valid_ = false;
  Adder a;
  a.k_ = lanes_;
  a.cells_ = cells_.data();
  a.touched_ = touched_.data();
  return a;
}

inline std::size_t VoxelGrid::add(const Eigen::Vector3f& p_B) {
  occupied_valid_ = false;
#if UNIPOINT_VOXEL_SSE2
  return add_xyz1(lanes_, cells_.data(), touched_.data(), _mm_setr_ps(p_B.x(), p_B.y(), p_B.z(), 1.0f), true);
#else
  return add_one(lanes_, cells_.data(), touched_.data(), p_B);
#endif
}

inline std::int64_t VoxelGrid::cell_of(const Eigen::Vector3f& p_B) const {
  // the same test and truncation as Adder::add
  const Eigen::Array3f u = (p_B - crop_B_.min_B).array() * inv_voxel_m_;
  if (!((u >= 0.0f).all() && (u < dims_f_).all())) return -1;
  const int ix = static_cast<int>(u.x()), iy = static_cast<int>(u.y()), iz = static_cast<int>(u.z());
  return (static_cast<std::int64_t>(iz) * dims_.y() + iy) * dims_.x() + ix;
}

}  // namespace unipoint
