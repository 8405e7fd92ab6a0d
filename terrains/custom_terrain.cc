#include "terrains/custom_terrain.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/config_yaml.h"
#include "terrains/primitives.h"
#include "terrains/terrain_metadata_json.h"
#include "terrains/track_layout.h"

namespace unipoint {
namespace {

// the defaults of a generated tile's track, written once in TrackLayout
const TrackLayout kTrack{};
const double kDefaultStartInset_m = kTrack.start_x_m;
const double kDefaultGoalInset_m = kTrack.goal_length_m - kTrack.goal_past_obstacle_m;
const double kReferenceSpeed_mps = kTrack.reference_speed_mps;

std::vector<double> fixed_vector(const ConfigNode& n, std::size_t size) {
  std::vector<double> v = n.as<std::vector<double>>();
  if (v.size() != size) {
    n.fail("expected " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
  }
  return v;
}

ConfigNode require_child(MapReader& r, const ConfigNode& n, std::string_view key) {
  auto c = r.child(key);
  if (!c) n.fail("required key '" + std::string(key) + "' is missing");
  return *c;
}

SurfaceKind read_surface(MapReader& r, SurfaceKind fallback) {
  if (auto s = r.child("surface")) {
    try {
      return parse_surface_kind(s->as<std::string>(), "surface");
    } catch (const std::runtime_error&) {
      s->fail("expected ground, obstacle or pit_floor, got '" + s->as<std::string>() + "'");
    }
  }
  return fallback;
}

Block read_box(const ConfigNode& n) {
  MapReader r(n);
  std::vector<double> lo, hi;
  if (r.has("center") || r.has("size")) {
    const std::vector<double> c = fixed_vector(require_child(r, n, "center"), 3);
    const std::vector<double> s = fixed_vector(require_child(r, n, "size"), 3);
    for (int k = 0; k < 3; ++k) {
      lo.push_back(c[k] - 0.5 * s[k]);
      hi.push_back(c[k] + 0.5 * s[k]);
    }
  } else {
    auto lo_node = r.child("min"), hi_node = r.child("max");
    if (!lo_node || !hi_node) n.fail("expected either min and max, or center and size");
    lo = fixed_vector(*lo_node, 3);
    hi = fixed_vector(*hi_node, 3);
  }
  Block b = make_box(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2], read_surface(r, SurfaceKind::kObstacle));
  r.read("bottom", &b.bottom_face);
  r.finish();
  if (!(hi[0] > lo[0] && hi[1] > lo[1] && hi[2] > lo[2])) {
    n.fail("expected max > min along x, y and z");
  }
  return b;
}

Block read_ramp(const ConfigNode& n) {
  MapReader r(n);
  const std::vector<double> lo = fixed_vector(require_child(r, n, "min"), 3);
  const std::vector<double> hi = fixed_vector(require_child(r, n, "max"), 2);
  const std::vector<double> top = fixed_vector(require_child(r, n, "top_z"), 2);
  Block b = make_ramp(lo[0], hi[0], lo[1], hi[1], lo[2], top[0], top[1],
                      read_surface(r, SurfaceKind::kObstacle));
  r.read("bottom", &b.bottom_face);
  r.finish();
  if (!(hi[0] > lo[0] && hi[1] > lo[1])) n.fail("expected max > min along x and y");
  if (top[0] < lo[2] || top[1] < lo[2]) n.fail("expected top_z >= the bottom height min[2]");
  return b;
}

Block read_plate(const ConfigNode& n) {
  MapReader r(n);
  const std::vector<double> lo = fixed_vector(require_child(r, n, "min"), 2);
  const std::vector<double> hi = fixed_vector(require_child(r, n, "max"), 2);
  const double z = r.require<double>("z");
  Block b = make_plate(lo[0], hi[0], lo[1], hi[1], z, read_surface(r, SurfaceKind::kObstacle));
  r.finish();
  if (!(hi[0] > lo[0] && hi[1] > lo[1])) n.fail("expected max > min along x and y");
  return b;
}

}  // namespace

void complete_custom_metadata(TerrainMesh* mesh, bool has_start, bool has_goal,
                              bool has_time_limit, bool has_bounds, const std::string& source) {
  validate_mesh(*mesh, source);
  TerrainMetadata& m = mesh->meta;
  const auto [lo, hi] = mesh->aabb();
  if (!has_bounds) m.bounds = TrackBounds{lo.x(), hi.x(), lo.y(), hi.y()};
  if (!has_start) {
    m.start.x = m.bounds.x_min + kDefaultStartInset_m;
    m.start.y = 0.5 * (m.bounds.y_min + m.bounds.y_max);
    m.start.yaw = 0.0;
  }
  if (!has_goal) m.goal_x = m.bounds.x_max - kDefaultGoalInset_m;
  if (!(m.goal_x > m.start.x)) {
    std::ostringstream s;
    s << source << ": the goal line (x = " << m.goal_x << " m) does not lie ahead of the start (x = "
      << m.start.x << " m); expected a track at least "
      << kDefaultStartInset_m + kDefaultGoalInset_m
      << " m long along +x, or explicit start and goal_x";
    throw std::runtime_error(s.str());
  }
  if (!has_time_limit) m.time_limit_s = std::ceil((m.goal_x - m.start.x) / kReferenceSpeed_mps);
  if (!(m.time_limit_s > 0.0)) throw std::runtime_error(source + ": time_limit_s must be positive");
  // the start height: the terrain surface under the start point
  EmbreeScene scene(EmbreeDevice::shared(), *mesh, source);
  const float z_top = hi.z() + 1.0f;
  const RayHit hit = scene.intersect(Ray{Eigen::Vector3f(m.start.x, m.start.y, z_top),
                                         Eigen::Vector3f(0, 0, -1), z_top - lo.z() + 1.0f});
  if (hit.status != RayStatus::kHit) {
    std::ostringstream s;
    s << source << ": no terrain under the start point (x = " << m.start.x << " m, y = "
      << m.start.y << " m); expected the start on the terrain";
    throw std::runtime_error(s.str());
  }
  m.start.z = z_top - hit.distance;
}

TerrainMesh parse_custom_terrain_yaml(std::string_view text, const std::string& source) {
  const ConfigNode root = ConfigNode::parse(text, source);
  MapReader r(root);
  // primitives first: the mesh must exist before defaults are derived from it
  auto prims = r.child("primitives");
  if (!prims) root.fail("required key 'primitives' is missing (expected a list of box, ramp or plate)");
  if (!prims->is_sequence() || prims->elements().empty()) {
    prims->fail("expected a non-empty list of primitives (box, ramp or plate)");
  }
  std::vector<Block> blocks;
  for (const ConfigNode& p : prims->elements()) {
    if (!p.is_map() || p.keys().size() != 1) {
      p.fail("expected a map with one key: box, ramp or plate");
    }
    const std::string kind = p.keys()[0];
    const ConfigNode body = *p.find(kind);
    if (kind == "box") {
      blocks.push_back(read_box(body));
    } else if (kind == "ramp") {
      blocks.push_back(read_ramp(body));
    } else if (kind == "plate") {
      blocks.push_back(read_plate(body));
    } else {
      p.fail("unknown primitive '" + kind + "' (expected box, ramp or plate)");
    }
  }
  TerrainMesh mesh = mesh_from_blocks(blocks, source);
  TerrainMetadata& m = mesh.meta;
  m.type = "custom";
  m.source = source;

  bool has_start = false, has_goal = false, has_time = false, has_bounds = false;
  if (auto s = r.child("start")) {
    MapReader sr(*s);
    m.start.x = sr.require<double>("x");
    m.start.y = sr.require<double>("y");
    sr.read("yaw", &m.start.yaw);
    sr.finish();
    has_start = true;
  }
  if (auto g = r.child("goal_x")) {
    m.goal_x = g->as<double>();
    has_goal = true;
  }
  if (auto t = r.child("time_limit_s")) {
    m.time_limit_s = t->as<double>();
    if (!(m.time_limit_s > 0.0)) t->fail("expected a positive number of seconds");
    has_time = true;
  }
  if (auto b = r.child("track_bounds")) {
    MapReader br(*b);
    m.bounds = TrackBounds{br.require<double>("x_min"), br.require<double>("x_max"),
                           br.require<double>("y_min"), br.require<double>("y_max")};
    br.finish();
    if (!(m.bounds.x_max > m.bounds.x_min && m.bounds.y_max > m.bounds.y_min)) {
      b->fail("expected x_max > x_min and y_max > y_min");
    }
    has_bounds = true;
  }
  if (auto p = r.child("pit_floor_z")) m.pit_floor_z = p->as<double>();
  if (auto d = r.child("difficulty")) {
    MapReader dr(*d);
    for (const std::string& k : d->keys()) m.difficulty.push_back({k, dr.require<double>(k)});
    dr.finish();
  }
  r.finish();
  complete_custom_metadata(&mesh, has_start, has_goal, has_time, has_bounds, source);
  return mesh;
}

TerrainMesh load_custom_terrain_yaml(const std::filesystem::path& path) {
  return parse_custom_terrain_yaml(read_file(path), path.string());
}

TerrainMesh load_mesh_terrain(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error(name + ": cannot read mesh: no such file");
  }
  if (std::filesystem::file_size(path, ec) == 0) {
    throw std::runtime_error(name + ": cannot read mesh: the file is empty");
  }
  Assimp::Importer importer;
  // no aiProcess_FindDegenerates / FindInvalidData: a bad mesh is reported, not quietly mended
  const aiScene* scene = importer.ReadFile(
      name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                aiProcess_PreTransformVertices | aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    throw std::runtime_error(name + ": cannot read mesh: " + importer.GetErrorString());
  }
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool y_up = ext == ".gltf" || ext == ".glb";

  TerrainMesh mesh;
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* am = scene->mMeshes[mi];
    const auto base = static_cast<std::uint32_t>(mesh.num_vertices());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      // glTF is y up: (x, y, z)_gltf = (x, z, -y)_ours
      const float xyz[3] = {p.x, y_up ? -p.z : p.y, y_up ? p.y : p.z};
      mesh.vertices.insert(mesh.vertices.end(), xyz, xyz + 3);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) {
        throw std::runtime_error(name + ": mesh " + std::to_string(mi) + " face " +
                                 std::to_string(f) + " has " + std::to_string(face.mNumIndices) +
                                 " vertices; expected triangles (points and lines are no terrain)");
      }
      for (int k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
    }
  }
  if (mesh.num_triangles() == 0) {
    throw std::runtime_error(name + ": cannot use mesh: it has no triangles");
  }
  mesh.surface.assign(mesh.num_triangles(), SurfaceKind::kObstacle);
  validate_mesh(mesh, name);

  const std::filesystem::path sidecar = path.string() + ".json";
  if (std::filesystem::is_regular_file(sidecar, ec)) {
    metadata_from_json(read_file(sidecar), sidecar.string(), &mesh);
    mesh.meta.source = name;
    return mesh;
  }
  mesh.meta.type = "custom";
  mesh.meta.source = name;
  complete_custom_metadata(&mesh, false, false, false, false, name);
  return mesh;
}

TerrainMesh load_custom_terrain(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".yaml" || ext == ".yml") return load_custom_terrain_yaml(path);
  return load_mesh_terrain(path);
}

}  // namespace unipoint
