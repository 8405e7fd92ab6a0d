#include "robots/mesh_loader.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <stdexcept>

namespace unipoint {
namespace fs = std::filesystem;

fs::path resolve_mesh_uri(const std::string& uri, const fs::path& urdf_dir,
                          const std::vector<fs::path>& search_path) {
  std::vector<fs::path> tried;
  auto first_existing = [&](const std::vector<fs::path>& candidates) -> fs::path {
    for (const fs::path& c : candidates) {
      tried.push_back(c);
      std::error_code ec;
      if (fs::is_regular_file(c, ec)) return c;
    }
    return {};
  };

  fs::path found;
  const std::string kPackage = "package://";
  const std::string kFile = "file://";
  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest = uri.substr(kPackage.size());
    const auto slash = rest.find('/');
    if (slash == std::string::npos || slash == 0)
      throw std::runtime_error("mesh '" + uri + "': expected package://NAME/PATH");
    const std::string package = rest.substr(0, slash);
    const fs::path inner = rest.substr(slash + 1);
    std::vector<fs::path> candidates;
    for (const fs::path& dir : search_path) {
      candidates.push_back(dir / package / inner);
      if (dir.filename() == package || dir.parent_path().filename() == package)
        candidates.push_back(dir / inner);
    }
    found = first_existing(candidates);
  } else if (uri.rfind(kFile, 0) == 0) {
    found = first_existing({fs::path(uri.substr(kFile.size()))});
  } else if (fs::path(uri).is_absolute()) {
    found = first_existing({fs::path(uri)});
  } else {
    std::vector<fs::path> candidates{urdf_dir / uri};
    for (const fs::path& dir : search_path) candidates.push_back(dir / uri);
    found = first_existing(candidates);
  }
  if (found.empty()) {
    std::string where;
    for (const fs::path& t : tried) where += (where.empty() ? "" : ", ") + t.string();
    throw std::runtime_error("mesh '" + uri + "' not found (tried: " +
                             (where.empty() ? std::string("an empty search path") : where) + ")");
  }
  return found;
}

namespace {

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
             TriangleMesh* out) {
  const aiMatrix4x4 X = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(out->vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = X * mesh->mVertices[v];
      out->vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      out->triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                  base + static_cast<int>(face.mIndices[1]),
                                  base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], X, out);
}

}  // namespace

TriangleMesh load_triangle_mesh(const fs::path& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw std::runtime_error("mesh file " + path.string() + ": " + importer.GetErrorString());
  TriangleMesh mesh;
  collect(scene, scene->mRootNode, aiMatrix4x4(), &mesh);
  if (mesh.triangles.empty())
    throw std::runtime_error("mesh file " + path.string() + ": no triangles");
  for (const Eigen::Vector3d& v : mesh.vertices)
    if (!v.allFinite())
      throw std::runtime_error("mesh file " + path.string() + ": non-finite vertex");
  return mesh;
}

}  // namespace unipoint
