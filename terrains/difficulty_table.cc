#include "terrains/difficulty_table.h"

#include <cmath>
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

std::vector<DifficultyRange> difficulty_ranges(TerrainType type, const LevelZeroValues& level0) {
  std::vector<DifficultyRange> out = difficulty_ranges(type);
  for (DifficultyRange& r : out) {
    const auto it = level0.find(r.parameter);
    if (it == level0.end()) continue;
    const double easy = it->second;
    const std::string what = std::string(r.parameter) + ": level-0 value " + std::to_string(easy);
    if (!(std::isfinite(easy) && easy > 0)) throw std::invalid_argument(what + ": expected a positive value");
    // easier lies on the far side of level 9's value from where the paper's level 0 does
    if (!((r.hard - easy) * (r.hard - r.easy) > 0)) {
      throw std::invalid_argument(what + ": expected a value on the easy side of level 9's " +
                                  std::to_string(r.hard) + " (the paper's level 0 is " +
                                  std::to_string(r.easy) + ")");
    }
    r.easy = easy;
  }
  return out;
}

void check_level_zero_values(const LevelZeroValues& level0) {
  std::string names;
  for (const DifficultyRange& r : kRanges) names += (names.empty() ? "" : ", ") + std::string(r.parameter);
  for (const auto& [name, value] : level0) {
    bool known = false;
    for (const DifficultyRange& r : kRanges) {
      if (r.parameter != name) continue;
      known = true;
      (void)difficulty_ranges(r.type, LevelZeroValues{{name, value}});
    }
    if (!known) throw std::invalid_argument(name + ": no such difficulty parameter; expected one of " + names);
  }
}

double level_value(const DifficultyRange& range, int level) {
  check_level(level);
  return range.easy + (range.hard - range.easy) * static_cast<double>(level) / (kNumLevels - 1);
}

}  // namespace unipoint
