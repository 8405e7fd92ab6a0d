#include "terrains/terrain_types.h"

#include <stdexcept>
#include <string>

namespace unipoint {

std::string_view terrain_type_name(TerrainType t) {
  switch (t) {
    case TerrainType::kStairs: return "stairs";
    case TerrainType::kPlatform: return "platform";
    case TerrainType::kGap: return "gap";
    case TerrainType::kSlope: return "slope";
    case TerrainType::kDiscrete: return "discrete";
    case TerrainType::kBeam: return "beam";
    case TerrainType::kStones: return "stones";
    case TerrainType::kBarrier: return "barrier";
  }
  return "unknown";
}

TerrainType parse_terrain_type(std::string_view name) {
  for (TerrainType t : kAllTerrainTypes) {
    if (terrain_type_name(t) == name) return t;
  }
  std::string valid;
  for (TerrainType t : kAllTerrainTypes) {
    valid += (valid.empty() ? "" : ", ") + std::string(terrain_type_name(t));
  }
  throw std::runtime_error("unknown terrain type '" + std::string(name) + "' (expected one of " +
                           valid + ")");
}

void check_level(int level) {
  if (level < 0 || level >= kNumLevels) {
    throw std::runtime_error("terrain level " + std::to_string(level) +
                             " is out of range (expected 0.." + std::to_string(kNumLevels - 1) +
                             ")");
  }
}

}  // namespace unipoint
