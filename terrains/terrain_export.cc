#include "terrains/terrain_export.h"

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <stdexcept>

#include "core/atomic_file.h"
#include "terrains/terrain_metadata_json.h"

namespace unipoint {
namespace {

bool is_gltf(const std::string& ext) { return ext == ".gltf" || ext == ".glb"; }

// One aiScene: one mesh, one default material, a root node that shows the mesh.
std::unique_ptr<aiScene> make_scene(const TerrainMesh& mesh, bool y_up) {
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode();
  scene->mRootNode->mName = aiString(mesh.meta.type.empty() ? "terrain" : mesh.meta.type);
  scene->mRootNode->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial*[1]{new aiMaterial()};
  const aiString material_name("terrain");
  scene->mMaterials[0]->AddProperty(&material_name, AI_MATKEY_NAME);

  auto* am = new aiMesh();
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh*[1]{am};
  am->mName = aiString("terrain");
  am->mMaterialIndex = 0;
  am->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  am->mNumVertices = static_cast<unsigned>(mesh.num_vertices());
  am->mVertices = new aiVector3D[am->mNumVertices];
  for (unsigned v = 0; v < am->mNumVertices; ++v) {
    const float x = mesh.vertices[3 * v], y = mesh.vertices[3 * v + 1], z = mesh.vertices[3 * v + 2];
    am->mVertices[v] = y_up ? aiVector3D(x, z, -y) : aiVector3D(x, y, z);
  }
  am->mNumFaces = static_cast<unsigned>(mesh.num_triangles());
  am->mFaces = new aiFace[am->mNumFaces];
  for (unsigned f = 0; f < am->mNumFaces; ++f) {
    am->mFaces[f].mNumIndices = 3;
    am->mFaces[f].mIndices = new unsigned[3]{mesh.indices[3 * f], mesh.indices[3 * f + 1],
                                             mesh.indices[3 * f + 2]};
  }
  return scene;
}

std::filesystem::path make_temp_dir(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  // (built piecewise: GCC 12 warns falsely on a chain of string additions here)
  std::string name = ".";
  name += path.filename().string();
  name += ".export.";
  name += std::to_string(::getpid());
  name += ".";
  name += std::to_string(counter++);
  const std::filesystem::path dir = path.parent_path() / name;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw std::runtime_error(path.string() + ": cannot create temporary folder '" + dir.string() +
                             "': " + ec.message());
  }
  return dir;
}

}  // namespace

const std::vector<ExportFormat>& export_formats() {
  static const std::vector<ExportFormat> formats = {
      {".obj", "objnomtl"}, {".ply", "plyb"}, {".stl", "stlb"}, {".gltf", "gltf2"}, {".glb", "glb2"}};
  return formats;
}

std::vector<std::filesystem::path> export_terrain(const TerrainMesh& mesh,
                                                  const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const auto& formats = export_formats();
  const auto format = std::find_if(formats.begin(), formats.end(),
                                   [&](const ExportFormat& f) { return f.extension == ext; });
  if (format == formats.end()) {
    std::string valid;
    for (const ExportFormat& f : formats) valid += (valid.empty() ? "" : ", ") + f.extension;
    throw std::runtime_error(path.string() + ": unknown mesh format '" + ext + "' (expected " +
                             valid + ")");
  }
  validate_mesh(mesh, path.string());
  if (path.filename().empty()) throw std::runtime_error("export: empty output file name");
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());

  // export into a private folder under the final file name (a .gltf names its .bin after
  // itself, so the name must be final), then move each file into place
  const std::unique_ptr<aiScene> scene = make_scene(mesh, is_gltf(ext));
  const std::filesystem::path tmp_dir = make_temp_dir(path);
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } cleanup{tmp_dir};
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), format->assimp_id, (tmp_dir / path.filename()).string()) !=
      aiReturn_SUCCESS) {
    throw std::runtime_error(path.string() + ": assimp export (" + format->assimp_id +
                             ") failed: " + exporter.GetErrorString());
  }
  std::vector<std::filesystem::path> written;
  std::vector<std::filesystem::path> produced;
  for (const auto& entry : std::filesystem::directory_iterator(tmp_dir)) produced.push_back(entry.path());
  std::sort(produced.begin(), produced.end());
  const std::filesystem::path out_dir = path.has_parent_path() ? path.parent_path() : ".";
  for (const std::filesystem::path& p : produced) {
    const std::filesystem::path dest = out_dir / p.filename();
    std::error_code ec;
    std::filesystem::rename(p, dest, ec);
    if (ec) {
      throw std::runtime_error(dest.string() + ": cannot move the exported file into place: " +
                               ec.message());
    }
    written.push_back(dest);
  }
  const std::filesystem::path json = path.string() + ".json";
  write_file_atomic(json, metadata_to_json(mesh, path.filename().string(),
                                           is_gltf(ext) ? "y" : "z"));
  written.push_back(json);
  return written;
}

}  // namespace unipoint
