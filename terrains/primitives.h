#pragma once
// The primitives every tile is made of, and their conversion into one indexed mesh with large
// triangles (a flat face is two triangles, whatever its size: Bullet's contact cost grows with
// triangle density, see MEASUREMENTS.md).
//
// One primitive covers boxes, ramps and plates: an axis-aligned block over the footprint
// [x0, x1] x [y0, y1], from z_bottom up to a top face that is a plane rising linearly in x from
// z_top_x0 (at x0) to z_top_x1 (at x1). Equal tops give a box; different tops a ramp (wedge);
// a top equal to the bottom a horizontal plate (only its top face is emitted).

#include <span>
#include <string_view>
#include <vector>

#include "terrains/terrain_mesh.h"

namespace unipoint {

struct Block {
  double x0 = 0.0, x1 = 0.0;  // m: footprint along x, x0 < x1
  double y0 = 0.0, y1 = 0.0;  // m: footprint along y, y0 < y1
  double z_bottom = 0.0;      // m: bottom face height
  double z_top_x0 = 0.0;      // m: top face height along the edge x = x0
  double z_top_x1 = 0.0;      // m: top face height along the edge x = x1
  SurfaceKind kind = SurfaceKind::kObstacle;
  // Emit the bottom face too. Off for blocks standing on something (a bottom face there would
  // coincide with the supporting top face); on for floating blocks of custom terrain.
  bool bottom_face = false;
};

// An axis-aligned box [x0, x1] x [y0, y1] x [z0, z1].
Block make_box(double x0, double x1, double y0, double y1, double z0, double z1,
               SurfaceKind kind = SurfaceKind::kObstacle);
// A ramp over [x0, x1] x [y0, y1] whose top goes from z_top_x0 to z_top_x1, standing on z_bottom.
Block make_ramp(double x0, double x1, double y0, double y1, double z_bottom, double z_top_x0,
                double z_top_x1, SurfaceKind kind = SurfaceKind::kObstacle);
// A horizontal plate (top face only) at height z.
Block make_plate(double x0, double x1, double y0, double y1, double z,
                 SurfaceKind kind = SurfaceKind::kObstacle);

// Throws std::runtime_error naming `what` when a block has an empty footprint, a top below its
// bottom, or a non-finite number.
void check_block(const Block& b, std::string_view what);

// Appends the block's faces to `mesh` (vertices, indices and surface kinds; metadata untouched).
// Outward faces are counter-clockwise seen from outside; faces of zero height are skipped.
void append_block(const Block& b, TerrainMesh* mesh);

// All blocks merged into one mesh (no metadata). Each block is checked with check_block().
TerrainMesh mesh_from_blocks(std::span<const Block> blocks, std::string_view what);

}  // namespace unipoint
