#pragma once
// CPU-side geometry for the renderer: unshared, flat-shaded triangle arrays (one normal per
// face, so large terrain faces and low-poly links read crisply) and the grid texture. Kept apart
// from OpenGL so that tests can check it without a context.

#include <cstdint>
#include <vector>

#include "engine/render/image.h"

namespace unipoint {

struct TerrainMesh;
struct Shape;

struct FlatGeometry {
  std::vector<float> position;       // x, y, z per vertex, m                      (n x 3)
  std::vector<float> normal;         // unit face normal per vertex               (n x 3)
  std::vector<float> uv;             // grid-texture coordinates, 1 per metre     (n x 2)
  std::vector<std::uint8_t> rgba;    // vertex colour                             (n x 4)
  std::size_t num_vertices() const { return position.size() / 3; }
};

// The terrain's triangles coloured by height (blue low, sand high, pit floors dark red) with
// texture coordinates projected along each face's dominant axis, so the 1 m grid is square on
// treads, risers and slopes alike.
FlatGeometry terrain_geometry(const TerrainMesh& mesh);

// A link's visual shape in its own frame (mesh scale applied), in one colour.
FlatGeometry shape_geometry(const Shape& shape, const std::uint8_t rgba[4]);

// The grid texture of one square metre: light with dark lines on the metre boundary and faint
// ones every 0.25 m, `size` x `size` pixels (a power of two).
RgbImage grid_texture(int size = 128);

}  // namespace unipoint
