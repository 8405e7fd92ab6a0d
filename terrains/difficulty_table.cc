#include "terrains/difficulty_table.h"

#include <stdexcept>

namespace unipoint {
namespace {

// The single copy of the paper's numbers (tests/terrains/difficulty_table_test.cc checks it
// against the CSV).
constexpr DifficultyRange kRanges[] = {
    {TerrainType::kStairs, "step_height", "m", 0.10, 0.30},
    {TerrainType::kPlatform, "platform_height", "m", 0.25, 0.85},
    {TerrainType::kGap, "gap_width", "m", 0.20, 1.20},
    {TerrainType::kSlope, "incline_rise_over_run", "1", 0.20, 0.60},
    {TerrainType::kDiscrete, "obstacle_height", "m", 0.10, 0.23},
    {TerrainType::kBeam, "beam_width", "m", 0.50, 0.30},
    {TerrainType::kStones, "stone_size", "m", 0.60, 0.35},
    {TerrainType::kStones, "stone_spacing", "m", 0.10, 0.50},
    {TerrainType::kBarrier, "barrier_height", "m", 0.25, 0.60},
};

}  // namespace

std::span<const DifficultyRange> paper_difficulty_ranges() { return kRanges; }

std::vector<DifficultyRange> difficulty_ranges(TerrainType type) {
  std::vector<DifficultyRange> out;
  for (const DifficultyRange& r : kRanges) {
    if (r.type == type) out.push_back(r);
  }
  return out;
}

double level_value(const DifficultyRange& range, int level) {
  check_level(level);
  return range.easy + (range.hard - range.easy) * static_cast<double>(level) / (kNumLevels - 1);
}

}  // namespace unipoint
