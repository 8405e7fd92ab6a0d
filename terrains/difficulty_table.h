#pragma once
// The paper's difficulty ranges (Table "Difficulty curriculum ranges", also
// reference/paper_terrain_ranges.csv), written once. Level L of a type sets its parameter to
// easy + (hard - easy) * L / 9: ten uniformly spaced levels from easy to hard. Stepping stones
// have two parameters that move together (size shrinks while spacing grows).

#include <functional>
#include <map>
#include <span>
#include <string>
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

// A training grid's own level 0 for some parameters, by DifficultyRange::parameter name (e.g.
// {"step_height": 0.03}): such a parameter's levels then run uniformly from this value to the
// paper's hard one, and the others keep the paper's. Not the paper's curriculum, whose level 0
// is already a 10 cm step: a deviation for runs that never learn to climb it (session 20).
// Evaluation always uses the paper's levels.
using LevelZeroValues = std::map<std::string, double, std::less<>>;
// The rows of `type` with `level0` applied to their easy end. Throws std::invalid_argument
// naming the parameter when a value is not finite and positive, or is not easier than the hard
// end (a level 0 at or beyond level 9).
std::vector<DifficultyRange> difficulty_ranges(TerrainType type, const LevelZeroValues& level0);
// Throws std::invalid_argument naming a key of `level0` that is no parameter of the table, or
// whose value difficulty_ranges rejects ("expected ..." with the valid names).
void check_level_zero_values(const LevelZeroValues& level0);

}  // namespace unipoint
