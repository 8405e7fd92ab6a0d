#include "benchmarks/exact_setting.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <variant>

#include "terrains/difficulty_table.h"

namespace unipoint {

ExactSetting read_exact_setting(const ConfigNode& node) {
  MapReader r(node);
  ExactSetting s;
  s.name = r.require<std::string>("name");
  for (TerrainType t : kAllTerrainTypes) {
    // the terrain column would be ambiguous between a setting and a level of that type
    if (s.name == terrain_type_name(t)) {
      node.fail_key("name", "a setting may not be named like a terrain type ('" + s.name +
                                "'); name it by its value, e.g. '" + s.name + "_20cm'");
    }
  }
  const std::string terrain = r.require<std::string>("terrain");
  try {
    s.type = parse_terrain_type(terrain);
  } catch (const std::runtime_error& e) {
    node.fail_key("terrain", e.what());
  }
  for (const DifficultyRange& range : difficulty_ranges(s.type)) {
    const std::string key(range.parameter);
    double v = 0.0;
    if (s.type == TerrainType::kSlope && r.has("incline_deg")) {
      if (r.has(key)) node.fail("give either 'incline_deg' or '" + key + "', not both");
      const double deg = r.require<double>("incline_deg");
      if (!(deg > 0.0 && deg < 90.0)) node.fail_key("incline_deg", "expected 0 < degrees < 90");
      v = std::tan(deg * std::numbers::pi / 180.0);
    } else if (r.has(key)) {
      v = r.require<double>(key);
      if (!(v > 0.0) || !std::isfinite(v)) node.fail_key(key, "expected a positive value (SI)");
    } else {
      node.fail("setting '" + s.name + "': missing '" + key + "' (" + std::string(range.unit) +
                ") of terrain '" + terrain + "'" +
                (s.type == TerrainType::kSlope ? " (or 'incline_deg')" : ""));
    }
    s.values.push_back(v);
  }
  std::string direction = "forward";
  r.read("direction", &direction);
  if (direction != "forward" && direction != "backward") {
    node.fail_key("direction", "expected 'forward' or 'backward'");
  }
  s.backward = direction == "backward";
  if (r.has("tread")) {
    // a geometry value, not a difficulty parameter: how deep a tread is against the robot's
    // 0.27 m sole decides where a whole foot fits (robots/README.md)
    if (s.type != TerrainType::kStairs) {
      node.fail_key("tread", "only a stairs setting has a tread; this one is '" + terrain + "'");
    }
    s.stairs_tread_m = r.require<double>("tread");
    if (!(s.stairs_tread_m > 0.0) || !std::isfinite(s.stairs_tread_m)) {
      node.fail_key("tread", "expected a positive depth in metres");
    }
  }
  r.finish();
  return s;
}

TerrainMesh make_setting_tile(const ExactSetting& setting, std::uint64_t seed,
                              const TrackLayout& layout) {
  TerrainParams params = params_with_difficulty(setting.type, setting.values);
  if (setting.stairs_tread_m > 0.0) std::get<StairsParams>(params).tread_m = setting.stairs_tread_m;
  TerrainMesh mesh = generate_tile(params, seed, -1, layout);
  if (setting.backward) reverse_track_direction(&mesh);
  return mesh;
}

}  // namespace unipoint
