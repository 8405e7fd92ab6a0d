#pragma once
// Export of a tile: the mesh through assimp's exporter, format by extension, and FILE.json
// beside it with every metadata field (terrains/terrain_metadata_json.h). Nothing half-written:
// the mesh is exported into a temporary folder beside the destination and renamed into place,
// then the JSON is written atomically. The same mesh gives byte-identical files.
//
//   .obj  Wavefront OBJ without a material file (text, 9 significant digits: float32 exact)
//   .ply  binary little-endian PLY
//   .stl  binary STL (no shared vertices; the loader joins them again)
//   .gltf glTF 2 with its .bin buffer beside it;  .glb  binary glTF 2
// glTF is y up by its specification, so glTF files are written y up (x, z, -y) and read back z up.

#include <filesystem>
#include <string>
#include <vector>

#include "terrains/terrain_mesh.h"

namespace unipoint {

// The extensions export_terrain accepts, with their assimp format ids.
struct ExportFormat {
  std::string extension;  // ".obj"
  std::string assimp_id;  // "objnomtl"
};
const std::vector<ExportFormat>& export_formats();

// Writes `path` (and path + ".json"); returns every file written. Throws std::runtime_error
// naming the path for an unknown extension, an invalid mesh or a failed write.
std::vector<std::filesystem::path> export_terrain(const TerrainMesh& mesh,
                                                  const std::filesystem::path& path);

}  // namespace unipoint
