#include "terrains/terrain_mesh.h"

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace unipoint {
namespace {

[[noreturn]] void fail(std::string_view what, const std::string& message) {
  throw std::runtime_error(std::string(what) + ": " + message);
}

}  // namespace

std::string_view surface_kind_name(SurfaceKind kind) {
  switch (kind) {
    case SurfaceKind::kGround: return "ground";
    case SurfaceKind::kObstacle: return "obstacle";
    case SurfaceKind::kPitFloor: return "pit_floor";
  }
  return "unknown";
}

SurfaceKind parse_surface_kind(std::string_view name, std::string_view where) {
  if (name == "ground") return SurfaceKind::kGround;
  if (name == "obstacle") return SurfaceKind::kObstacle;
  if (name == "pit_floor") return SurfaceKind::kPitFloor;
  throw std::runtime_error(std::string(where) + ": unknown surface kind '" + std::string(name) +
                           "' (expected ground, obstacle or pit_floor)");
}

double TerrainMetadata::difficulty_value(std::string_view name) const {
  for (const NamedValue& v : difficulty) {
    if (v.name == name) return v.value;
  }
  throw std::out_of_range("terrain '" + type + "' has no difficulty parameter '" +
                          std::string(name) + "'");
}

std::pair<Eigen::Vector3f, Eigen::Vector3f> TerrainMesh::aabb() const {
  if (num_vertices() == 0) return {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  Eigen::Vector3f lo = vertex(0), hi = vertex(0);
  for (std::size_t i = 1; i < num_vertices(); ++i) {
    lo = lo.cwiseMin(vertex(i));
    hi = hi.cwiseMax(vertex(i));
  }
  return {lo, hi};
}

std::size_t TerrainMesh::memory_bytes() const {
  std::size_t bytes = sizeof(TerrainMesh) + vertices.capacity() * sizeof(float) +
                      indices.capacity() * sizeof(std::uint32_t) +
                      surface.capacity() * sizeof(SurfaceKind);
  bytes += meta.type.capacity() + meta.source.capacity();
  for (const auto* list : {&meta.difficulty, &meta.geometry}) {
    for (const NamedValue& v : *list) bytes += sizeof(NamedValue) + v.name.capacity();
  }
  return bytes;
}

void validate_mesh(const TerrainMesh& mesh, std::string_view what, const MeshLimits& limits) {
  // shapes of the arrays
  if (mesh.vertices.size() % 3 != 0) {
    fail(what, "vertex array has " + std::to_string(mesh.vertices.size()) +
                   " floats; expected a multiple of 3 (x, y, z per vertex)");
  }
  if (mesh.indices.size() % 3 != 0) {
    fail(what, "index array has " + std::to_string(mesh.indices.size()) +
                   " entries; expected a multiple of 3 (three per triangle)");
  }
  if (mesh.num_triangles() == 0 || mesh.num_vertices() == 0) {
    fail(what, "mesh is empty (" + std::to_string(mesh.num_vertices()) + " vertices, " +
                   std::to_string(mesh.num_triangles()) + " triangles); expected at least one "
                   "triangle");
  }
  if (mesh.num_triangles() > limits.max_triangles) {
    fail(what, "mesh has " + std::to_string(mesh.num_triangles()) + " triangles; expected at most " +
                   std::to_string(limits.max_triangles));
  }
  if (!mesh.surface.empty() && mesh.surface.size() != mesh.num_triangles()) {
    fail(what, "surface kinds given for " + std::to_string(mesh.surface.size()) +
                   " triangles; expected one per triangle (" +
                   std::to_string(mesh.num_triangles()) + ")");
  }
  // vertices: finite and not huge
  for (std::size_t i = 0; i < mesh.num_vertices(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const float c = mesh.vertices[3 * i + k];
      if (!std::isfinite(c)) {
        fail(what, "vertex " + std::to_string(i) + " has a non-finite coordinate (" +
                       "xyz"[k] + " = " + std::to_string(c) + "); expected finite numbers");
      }
      if (std::abs(c) > limits.max_abs_coordinate_m) {
        std::ostringstream s;
        s << "vertex " << i << " has a huge coordinate (" << "xyz"[k] << " = " << c
          << " m); expected |coordinate| <= " << limits.max_abs_coordinate_m << " m";
        fail(what, s.str());
      }
    }
  }
  // triangles: indices in range, not degenerate
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    const std::uint32_t* tri = &mesh.indices[3 * t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] >= mesh.num_vertices()) {
        fail(what, "triangle " + std::to_string(t) + " refers to vertex " +
                       std::to_string(tri[k]) + "; expected an index below " +
                       std::to_string(mesh.num_vertices()));
      }
    }
    const Eigen::Vector3d a = mesh.vertex(tri[0]).cast<double>();
    const Eigen::Vector3d b = mesh.vertex(tri[1]).cast<double>();
    const Eigen::Vector3d c = mesh.vertex(tri[2]).cast<double>();
    // smallest altitude = 2 * area / longest edge: catches zero area, collinear and repeated
    // vertices, and needles that no ray can hit reliably
    const double twice_area = (b - a).cross(c - a).norm();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const double altitude = longest > 0.0 ? twice_area / longest : 0.0;
    if (!(altitude >= limits.min_altitude_m)) {
      std::ostringstream s;
      s << "triangle " << t << " (vertices " << tri[0] << ", " << tri[1] << ", " << tri[2]
        << ") is degenerate (smallest altitude " << altitude << " m); expected at least "
        << limits.min_altitude_m << " m";
      fail(what, s.str());
    }
  }
}

}  // namespace unipoint
