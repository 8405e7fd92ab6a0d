#pragma once
// SSE2 helpers of the fusion loops (point_fusion.cc, point_pipeline.cc): a sensor pose applied to a
// point and the torso-box test on 4-lane vectors (x, y, z, 1). Lane by lane this is the scalar
// arithmetic of `R_BS * p + t_BS` and BoxB::contains, in Eigen's operation order, so fused points
// are the same bit for bit (tests/sensors/point_pipeline_test.cc).

#include <Eigen/Geometry>

#include <cstddef>

#include "sensors/box_B.h"
#include "sensors/point_cloud.h"
#include "sensors/voxel_grid.h"  // UNIPOINT_VOXEL_SSE2, <emmintrin.h>

#if UNIPOINT_VOXEL_SSE2
namespace unipoint::simd {

static_assert(offsetof(Point, p) == 0 && offsetof(Point, time_s) == 12 && sizeof(Point) >= 16,
              "one 16-byte load reads a Point's x, y, z and time");

struct Pose {
  __m128 c0, c1, c2, t;  // the columns of R (lane 3: 0) and t (lane 3: 1)

  explicit Pose(const Eigen::Isometry3f& T) {
    const auto& m = T.matrix();
    c0 = _mm_setr_ps(m(0, 0), m(1, 0), m(2, 0), 0.0f);
    c1 = _mm_setr_ps(m(0, 1), m(1, 1), m(2, 1), 0.0f);
    c2 = _mm_setr_ps(m(0, 2), m(1, 2), m(2, 2), 0.0f);
    t = _mm_setr_ps(m(0, 3), m(1, 3), m(2, 3), 1.0f);
  }
  // (R * p + t, 1) for a finite point (lane 3 is NaN for a non-finite one, which is then outside
  // every box, as its scalar result is)
  __m128 apply(const Point& pt) const {
    const __m128 s = _mm_loadu_ps(pt.p.data());
    const __m128 x = _mm_shuffle_ps(s, s, 0x00), y = _mm_shuffle_ps(s, s, 0x55), z = _mm_shuffle_ps(s, s, 0xAA);
    // Eigen's fixed 3 x 3 product sums each row as a0 + (a1 + a2)
    return _mm_add_ps(_mm_add_ps(_mm_mul_ps(x, c0), _mm_add_ps(_mm_mul_ps(y, c1), _mm_mul_ps(z, c2))), t);
  }
};

struct Box {
  __m128 lo, hi;  // lane 3: 0 and 2, so that lane 3 = 1 passes

  explicit Box(const BoxB& b)
      : lo(_mm_setr_ps(b.min_B.x(), b.min_B.y(), b.min_B.z(), 0.0f)),
        hi(_mm_setr_ps(b.max_B.x(), b.max_B.y(), b.max_B.z(), 2.0f)) {}
  bool contains(__m128 p) const {
    return _mm_movemask_ps(_mm_and_ps(_mm_cmpge_ps(p, lo), _mm_cmplt_ps(p, hi))) == 0xF;
  }
};

// The same for four points at once, their coordinates as lanes (x, y, z).
struct PoseLanes {
  __m128 r[3][3], t[3];  // each entry of R and t broadcast

  explicit PoseLanes(const Eigen::Isometry3f& T) {
    const auto& m = T.matrix();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) r[i][j] = _mm_set1_ps(m(i, j));
      t[i] = _mm_set1_ps(m(i, 3));
    }
  }
  // row i of R * p + t: (r_i0 x + (r_i1 y + r_i2 z)) + t_i, the order of Pose::apply
  __m128 row(int i, __m128 x, __m128 y, __m128 z) const {
    return _mm_add_ps(_mm_add_ps(_mm_mul_ps(x, r[i][0]), _mm_add_ps(_mm_mul_ps(y, r[i][1]), _mm_mul_ps(z, r[i][2]))),
                      t[i]);
  }
};

struct BoxLanes {
  __m128 lo[3], hi[3];

  explicit BoxLanes(const BoxB& b) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = _mm_set1_ps(b.min_B[a]);
      hi[a] = _mm_set1_ps(b.max_B[a]);
    }
  }
  // all-ones in the lanes of the points inside
  __m128 contains(__m128 x, __m128 y, __m128 z) const {
    const __m128 in_x = _mm_and_ps(_mm_cmpge_ps(x, lo[0]), _mm_cmplt_ps(x, hi[0]));
    const __m128 in_y = _mm_and_ps(_mm_cmpge_ps(y, lo[1]), _mm_cmplt_ps(y, hi[1]));
    const __m128 in_z = _mm_and_ps(_mm_cmpge_ps(z, lo[2]), _mm_cmplt_ps(z, hi[2]));
    return _mm_and_ps(in_x, _mm_and_ps(in_y, in_z));
  }
};

}  // namespace unipoint::simd
#endif
