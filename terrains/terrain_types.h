#pragma once
// The eight terrain types of the paper, their names, and the difficulty levels 0..9.

#include <array>
#include <string_view>

namespace unipoint {

// In the column order of the paper's success table (reference/paper_sim_success.csv); the
// integer value is the critic's terrain-type flag.
enum class TerrainType : int {
  kStairs = 0,
  kPlatform = 1,
  kGap = 2,
  kSlope = 3,
  kDiscrete = 4,
  kBeam = 5,
  kStones = 6,
  kBarrier = 7,
};

inline constexpr int kNumTerrainTypes = 8;
inline constexpr int kNumLevels = 10;  // levels 0 (easy) .. 9 (hard)

inline constexpr std::array<TerrainType, kNumTerrainTypes> kAllTerrainTypes = {
    TerrainType::kStairs, TerrainType::kPlatform, TerrainType::kGap,  TerrainType::kSlope,
    TerrainType::kDiscrete, TerrainType::kBeam,  TerrainType::kStones, TerrainType::kBarrier};

inline constexpr int terrain_index(TerrainType t) { return static_cast<int>(t); }

// "stairs", "platform", "gap", "slope", "discrete", "beam", "stones", "barrier".
std::string_view terrain_type_name(TerrainType t);
// Inverse of terrain_type_name; throws std::runtime_error listing the valid names.
TerrainType parse_terrain_type(std::string_view name);
// Throws std::runtime_error unless 0 <= level < kNumLevels.
void check_level(int level);

}  // namespace unipoint
