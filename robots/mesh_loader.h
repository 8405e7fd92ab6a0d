#pragma once
// Mesh files of robot models: resolving `package://` and relative URIs through a search path, and
// reading triangle meshes through assimp (OBJ, STL, glTF, DAE, ...).

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace unipoint {

// A triangle mesh in its file's own frame and units (the URDF's <mesh scale> is applied later).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;   // positions                      (nv)
  std::vector<Eigen::Vector3i> triangles;  // vertex indices, counter-clockwise (nt)
};

// Resolves a mesh URI of a URDF:
//  - `package://NAME/REST`: the first existing DIR/NAME/REST, or DIR/REST where DIR's own name is
//    NAME, over `search_path` in order;
//  - `file:///abs/path` and absolute paths as they are;
//  - a relative path: against `urdf_dir` first, then against each search-path entry.
// Throws std::runtime_error naming the URI and every place tried when nothing exists.
std::filesystem::path resolve_mesh_uri(const std::string& uri,
                                       const std::filesystem::path& urdf_dir,
                                       const std::vector<std::filesystem::path>& search_path);

// Reads every mesh of a file (all its nodes' transforms applied), triangulated. Throws
// std::runtime_error naming the file on a read error, an empty mesh or a non-finite vertex.
TriangleMesh load_triangle_mesh(const std::filesystem::path& path);

}  // namespace unipoint
