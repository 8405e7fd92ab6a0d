#pragma once
// TerrainMetadata <-> JSON: the FILE.json written beside every exported mesh, and read back when
// a mesh file is loaded as a tile. Every field is in SI units (m, s, rad).

#include <string>
#include <string_view>

#include "terrains/terrain_mesh.h"

namespace unipoint {

// The JSON document of `mesh` (metadata, mesh counts, per-triangle surface kinds as runs).
// `mesh_file` is the mesh's file name stored in the document; `up_axis` is "z" or "y" (glTF).
// Deterministic: the same mesh gives the same bytes.
std::string metadata_to_json(const TerrainMesh& mesh, std::string_view mesh_file,
                             std::string_view up_axis = "z");

// Reads a document written by metadata_to_json into mesh->meta and, when it lists surface runs,
// mesh->surface (the mesh's triangles must already be loaded: the triangle count must match).
// Throws std::runtime_error "<source>: key '<key>': expected ..." on a bad document.
void metadata_from_json(std::string_view text, const std::string& source, TerrainMesh* mesh);

}  // namespace unipoint
