#include "terrains/primitives.h"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace unipoint {
namespace {

// Heights closer than this are the same height (a face of zero height is not emitted).
constexpr double kFlatEps = 1e-9;

struct FaceEmitter {
  TerrainMesh* mesh;
  std::array<std::uint32_t, 8> index{};  // vertex index per corner, or kUnused
  std::array<Eigen::Vector3d, 8> corner;
  static constexpr std::uint32_t kUnused = 0xffffffffu;

  std::uint32_t use(int c) {
    if (index[c] == kUnused) {
      index[c] = static_cast<std::uint32_t>(mesh->num_vertices());
      for (int k = 0; k < 3; ++k) mesh->vertices.push_back(static_cast<float>(corner[c][k]));
    }
    return index[c];
  }

  // one triangle, skipped when two of its corners coincide (a wedge's zero-height end)
  void triangle(int a, int b, int c, SurfaceKind kind) {
    const Eigen::Vector3d n = (corner[b] - corner[a]).cross(corner[c] - corner[a]);
    if (n.norm() < kFlatEps) return;
    const std::uint32_t ia = use(a), ib = use(b), ic = use(c);
    mesh->indices.insert(mesh->indices.end(), {ia, ib, ic});
    mesh->surface.push_back(kind);
  }

  // a planar quad a-b-c-d, counter-clockwise seen from outside
  void quad(int a, int b, int c, int d, SurfaceKind kind) {
    triangle(a, b, c, kind);
    triangle(a, c, d, kind);
  }
};

std::string block_text(const Block& b) {
  std::ostringstream s;
  s << "x [" << b.x0 << ", " << b.x1 << "], y [" << b.y0 << ", " << b.y1 << "], z_bottom "
    << b.z_bottom << ", top " << b.z_top_x0 << " .. " << b.z_top_x1;
  return s.str();
}

}  // namespace

Block make_box(double x0, double x1, double y0, double y1, double z0, double z1,
               SurfaceKind kind) {
  return Block{x0, x1, y0, y1, z0, z1, z1, kind, false};
}

Block make_ramp(double x0, double x1, double y0, double y1, double z_bottom, double z_top_x0,
                double z_top_x1, SurfaceKind kind) {
  return Block{x0, x1, y0, y1, z_bottom, z_top_x0, z_top_x1, kind, false};
}

Block make_plate(double x0, double x1, double y0, double y1, double z, SurfaceKind kind) {
  return Block{x0, x1, y0, y1, z, z, z, kind, false};
}

void check_block(const Block& b, std::string_view what) {
  for (double v : {b.x0, b.x1, b.y0, b.y1, b.z_bottom, b.z_top_x0, b.z_top_x1}) {
    if (!std::isfinite(v)) {
      throw std::runtime_error(std::string(what) + ": primitive has a non-finite coordinate (" +
                               block_text(b) + ")");
    }
  }
  if (!(b.x1 > b.x0) || !(b.y1 > b.y0)) {
    throw std::runtime_error(std::string(what) +
                             ": primitive has an empty footprint; expected x0 < x1 and y0 < y1 (" +
                             block_text(b) + ")");
  }
  if (b.z_top_x0 < b.z_bottom - kFlatEps || b.z_top_x1 < b.z_bottom - kFlatEps) {
    throw std::runtime_error(std::string(what) +
                             ": primitive top lies below its bottom; expected top >= z_bottom (" +
                             block_text(b) + ")");
  }
}

void append_block(const Block& b, TerrainMesh* mesh) {
  // corners: 0..3 bottom, 4..7 top; in each ring (x0,y0) (x1,y0) (x1,y1) (x0,y1)
  FaceEmitter e{mesh, {}, {}};
  e.index.fill(FaceEmitter::kUnused);
  const double xs[4] = {b.x0, b.x1, b.x1, b.x0};
  const double ys[4] = {b.y0, b.y0, b.y1, b.y1};
  const double tops[4] = {b.z_top_x0, b.z_top_x1, b.z_top_x1, b.z_top_x0};
  for (int i = 0; i < 4; ++i) {
    e.corner[i] = {xs[i], ys[i], b.z_bottom};
    e.corner[4 + i] = {xs[i], ys[i], tops[i]};
  }
  // the top is always there; a plate is nothing else
  e.quad(4, 5, 6, 7, b.kind);
  const bool plate = std::abs(b.z_top_x0 - b.z_bottom) < kFlatEps &&
                     std::abs(b.z_top_x1 - b.z_bottom) < kFlatEps;
  if (plate) return;
  // sides, outward: -y, +x, +y, -x (a wedge's zero-height end drops out in triangle())
  e.quad(0, 1, 5, 4, b.kind);
  e.quad(1, 2, 6, 5, b.kind);
  e.quad(2, 3, 7, 6, b.kind);
  e.quad(3, 0, 4, 7, b.kind);
  if (b.bottom_face) e.quad(0, 3, 2, 1, b.kind);
}

TerrainMesh mesh_from_blocks(std::span<const Block> blocks, std::string_view what) {
  TerrainMesh mesh;
  mesh.vertices.reserve(blocks.size() * 8 * 3);
  mesh.indices.reserve(blocks.size() * 12 * 3);
  mesh.surface.reserve(blocks.size() * 12);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    check_block(blocks[i], std::string(what) + ": primitive " + std::to_string(i));
    append_block(blocks[i], &mesh);
  }
  return mesh;
}

}  // namespace unipoint
