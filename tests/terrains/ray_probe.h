#pragma once
// Measuring a tile from its mesh by Embree ray casts, for the terrain tests.

#include <cmath>
#include <limits>
#include <vector>

#include "terrains/embree_scene.h"

namespace unipoint::testing {

// Height of the terrain surface under (x, y): a ray straight down from z = 10 m; NaN on a miss.
inline double height_at(const EmbreeScene& scene, double x, double y) {
  const RayHit h = scene.intersect(Ray{Eigen::Vector3f(float(x), float(y), 10.0f),
                                       Eigen::Vector3f(0, 0, -1), 40.0f});
  return h.status == RayStatus::kHit ? 10.0 - h.distance : std::nan("");
}

// Distances along a ray of every surface it crosses (front and back faces: triangles are hit
// from both sides), found by casting again just past each hit.
inline std::vector<double> crossings(const EmbreeScene& scene, Eigen::Vector3f origin,
                                     const Eigen::Vector3f& dir, double tmax) {
  std::vector<double> out;
  double travelled = 0.0;
  constexpr double kStep = 1e-4;  // m past a hit before the next cast
  while (travelled < tmax) {
    const RayHit h = scene.intersect(Ray{origin, dir, float(tmax - travelled)});
    if (h.status != RayStatus::kHit) break;
    travelled += h.distance;
    out.push_back(travelled);
    origin += dir * float(h.distance + kStep);
    travelled += kStep;
  }
  return out;
}

// Lengths of the intervals between consecutive crossings, starting with the first pair
// (c[1]-c[0], c[3]-c[2], ...) when `from_first` is true, else (c[2]-c[1], c[4]-c[3], ...).
inline std::vector<double> interval_lengths(const std::vector<double>& c, bool from_first) {
  std::vector<double> out;
  for (std::size_t i = from_first ? 0 : 1; i + 1 < c.size(); i += 2) out.push_back(c[i + 1] - c[i]);
  return out;
}

// Plateau heights of a height profile: runs of samples within `tol` of each other, in order.
inline std::vector<double> plateaus(const std::vector<double>& profile, double tol = 1e-3) {
  std::vector<double> out;
  for (double h : profile) {
    if (out.empty() || std::abs(h - out.back()) > tol) out.push_back(h);
  }
  return out;
}

}  // namespace unipoint::testing
