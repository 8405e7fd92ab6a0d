#include "benchmarks/exact_setting.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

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
  r.finish();
  return s;
}

TerrainMesh make_setting_tile(const ExactSetting& setting, std::uint64_t seed,
                              const TrackLayout& layout) {
  TerrainMesh mesh =
      generate_tile(params_with_difficulty(setting.type, setting.values), seed, -1, layout);
  if (setting.backward) reverse_track_direction(&mesh);
  return mesh;
}

}  // namespace unipoint
