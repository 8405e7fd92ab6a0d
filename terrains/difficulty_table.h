#pragma once
// The paper's difficulty ranges (Table "Difficulty curriculum ranges", also
// reference/paper_terrain_ranges.csv), written once. Level L of a type sets its parameter to
// easy + (hard - easy) * L / 9: ten uniformly spaced levels from easy to hard. Stepping stones
// have two parameters that move together (size shrinks while spacing grows).

#include <span>
#include <string_view>
#include <vector>

#include "terrains/terrain_types.h"

namespace unipoint {

struct DifficultyRange {
  TerrainType type;
  std::string_view parameter;  // name used in metadata, JSON and `terrain list`
  std::string_view unit;       // "m" or "1" (dimensionless)
  double easy;                 // value at level 0
  double hard;                 // value at level 9
};

// Every row of the paper's table, in its order.
std::span<const DifficultyRange> paper_difficulty_ranges();
// The rows of one type (one, or two for stepping stones), in table order.
std::vector<DifficultyRange> difficulty_ranges(TerrainType type);
// easy + (hard - easy) * level / 9; throws std::runtime_error unless 0 <= level <= 9.
double level_value(const DifficultyRange& range, int level);

}  // namespace unipoint
