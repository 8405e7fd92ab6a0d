#include "terrains/terrain_metadata_json.h"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace unipoint {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "unipoint-terrain";
constexpr int kFormatVersion = 1;

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw std::runtime_error(source + ": key '" + key + "': " + what);
}

const Json& require(const Json& j, const std::string& key, const std::string& source) {
  if (!j.is_object() || !j.contains(key)) fail(source, key, "required key is missing");
  return j.at(key);
}

double number(const Json& j, const std::string& key, const std::string& source) {
  const Json& v = require(j, key, source);
  if (!v.is_number()) fail(source, key, "expected a number, got " + v.dump());
  return v.get<double>();
}

Json named_values(const std::vector<NamedValue>& values) {
  Json j = Json::object();
  for (const NamedValue& v : values) j[v.name] = v.value;
  return j;
}

std::vector<NamedValue> read_named_values(const Json& j, const std::string& key,
                                          const std::string& source) {
  std::vector<NamedValue> out;
  if (!j.contains(key)) return out;
  const Json& m = j.at(key);
  if (!m.is_object()) fail(source, key, "expected an object of name: value");
  for (auto it = m.begin(); it != m.end(); ++it) {
    if (!it.value().is_number()) fail(source, key + "." + it.key(), "expected a number");
    out.push_back({it.key(), it.value().get<double>()});
  }
  return out;
}

}  // namespace

std::string metadata_to_json(const TerrainMesh& mesh, std::string_view mesh_file,
                             std::string_view up_axis) {
  const TerrainMetadata& m = mesh.meta;
  Json j;
  j["format"] = kFormat;
  j["format_version"] = kFormatVersion;
  j["units"] = "SI: m, s, rad";
  j["type"] = m.type;
  j["level"] = m.level;
  j["exact_parameters"] = m.exact_parameters;
  j["direction"] = m.direction;
  j["terrain_flag"] = m.terrain_flag;
  j["seed"] = m.seed;
  j["difficulty"] = named_values(m.difficulty);
  j["geometry"] = named_values(m.geometry);
  j["start_pose"] = {{"x", m.start.x}, {"y", m.start.y}, {"z", m.start.z}, {"yaw", m.start.yaw}};
  j["goal_x"] = m.goal_x;
  j["midpoint_x"] = m.midpoint_x();
  j["time_limit_s"] = m.time_limit_s;
  j["track_bounds"] = {{"x_min", m.bounds.x_min},
                       {"x_max", m.bounds.x_max},
                       {"y_min", m.bounds.y_min},
                       {"y_max", m.bounds.y_max}};
  j["pit_floor_z"] = m.pit_floor_z ? Json(*m.pit_floor_z) : Json(nullptr);
  j["source"] = m.source;
  j["mesh"] = {{"file", std::string(mesh_file)},
               {"vertices", mesh.num_vertices()},
               {"triangles", mesh.num_triangles()},
               {"up_axis", std::string(up_axis)}};
  // surface kinds as runs of equal kind over consecutive triangles (generators emit per block)
  Json runs = Json::array();
  for (std::size_t t = 0; t < mesh.surface.size();) {
    std::size_t end = t;
    while (end < mesh.surface.size() && mesh.surface[end] == mesh.surface[t]) ++end;
    runs.push_back({{"first", t}, {"count", end - t},
                    {"kind", std::string(surface_kind_name(mesh.surface[t]))}});
    t = end;
  }
  j["surface_runs"] = std::move(runs);
  return j.dump(2) + "\n";
}

void metadata_from_json(std::string_view text, const std::string& source, TerrainMesh* mesh) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw std::runtime_error(source + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(source + ": expected a JSON object");
  if (j.value("format", std::string()) != kFormat) {
    fail(source, "format", std::string("expected \"") + kFormat + "\"");
  }
  TerrainMetadata m;
  const Json& type = require(j, "type", source);
  if (!type.is_string()) fail(source, "type", "expected a string");
  m.type = type.get<std::string>();
  m.level = j.contains("level") ? static_cast<int>(number(j, "level", source)) : -1;
  if (j.contains("exact_parameters")) {
    if (!j.at("exact_parameters").is_boolean()) fail(source, "exact_parameters", "expected true or false");
    m.exact_parameters = j.at("exact_parameters").get<bool>();
  }
  if (j.contains("direction")) {
    m.direction = static_cast<int>(number(j, "direction", source));
    if (m.direction != 1 && m.direction != -1) fail(source, "direction", "expected 1 or -1");
  }
  m.terrain_flag =
      j.contains("terrain_flag") ? static_cast<int>(number(j, "terrain_flag", source)) : -1;
  if (j.contains("seed")) {
    if (!j.at("seed").is_number_unsigned()) fail(source, "seed", "expected a non-negative integer");
    m.seed = j.at("seed").get<std::uint64_t>();
  }
  m.difficulty = read_named_values(j, "difficulty", source);
  m.geometry = read_named_values(j, "geometry", source);
  const Json& start = require(j, "start_pose", source);
  m.start = StartPose{number(start, "x", source + " start_pose"),
                      number(start, "y", source + " start_pose"),
                      number(start, "z", source + " start_pose"),
                      number(start, "yaw", source + " start_pose")};
  m.goal_x = number(j, "goal_x", source);
  m.time_limit_s = number(j, "time_limit_s", source);
  const Json& b = require(j, "track_bounds", source);
  m.bounds = TrackBounds{number(b, "x_min", source + " track_bounds"),
                         number(b, "x_max", source + " track_bounds"),
                         number(b, "y_min", source + " track_bounds"),
                         number(b, "y_max", source + " track_bounds")};
  if (j.contains("pit_floor_z") && !j.at("pit_floor_z").is_null()) {
    m.pit_floor_z = number(j, "pit_floor_z", source);
  }
  if (j.contains("source") && j.at("source").is_string()) m.source = j.at("source");

  // surface runs must cover exactly the mesh's triangles
  if (j.contains("surface_runs")) {
    const Json& runs = j.at("surface_runs");
    if (!runs.is_array()) fail(source, "surface_runs", "expected an array");
    std::vector<SurfaceKind> surface;
    for (const Json& r : runs) {
      const auto count = static_cast<std::size_t>(number(r, "count", source + " surface_runs"));
      const Json& kind = require(r, "kind", source + " surface_runs");
      if (!kind.is_string()) fail(source, "surface_runs.kind", "expected a string");
      surface.insert(surface.end(), count,
                     parse_surface_kind(kind.get<std::string>(), source + " surface_runs"));
    }
    if (surface.size() != mesh->num_triangles()) {
      fail(source, "surface_runs",
           "covers " + std::to_string(surface.size()) + " triangles but the mesh has " +
               std::to_string(mesh->num_triangles()));
    }
    mesh->surface = std::move(surface);
  }
  mesh->meta = std::move(m);
}

}  // namespace unipoint
