// The one table of the paper's difficulty ranges against the paper's CSV, and the level mapping.

#include "terrains/difficulty_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace unipoint {
namespace {

TEST(DifficultyTable, EqualsThePapersCsv) {
  std::ifstream in(std::string(UNIPOINT_TESTDATA_DIR) + "/paper_terrain_ranges.csv");
  ASSERT_TRUE(in) << "missing testdata/paper_terrain_ranges.csv";
  std::string line;
  std::size_t row = 0;
  bool header = true;
  const auto table = paper_difficulty_ranges();
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      EXPECT_EQ(line, "terrain,parameter,unit,easy,hard");
      header = false;
      continue;
    }
    std::stringstream s(line);
    std::string terrain, parameter, unit, easy, hard;
    std::getline(s, terrain, ',');
    std::getline(s, parameter, ',');
    std::getline(s, unit, ',');
    std::getline(s, easy, ',');
    std::getline(s, hard, ',');
    ASSERT_LT(row, table.size());
    EXPECT_EQ(terrain_type_name(table[row].type), terrain);
    EXPECT_EQ(table[row].parameter, parameter);
    EXPECT_EQ(table[row].unit, unit);
    EXPECT_DOUBLE_EQ(table[row].easy, std::stod(easy));
    EXPECT_DOUBLE_EQ(table[row].hard, std::stod(hard));
    ++row;
  }
  EXPECT_EQ(row, table.size());
}

TEST(DifficultyTable, TenUniformLevelsFromEasyToHard) {
  const DifficultyRange gap = difficulty_ranges(TerrainType::kGap).at(0);
  EXPECT_DOUBLE_EQ(level_value(gap, 0), 0.20);
  EXPECT_DOUBLE_EQ(level_value(gap, 9), 1.20);
  for (int l = 1; l < 10; ++l) {
    EXPECT_NEAR(level_value(gap, l) - level_value(gap, l - 1), 1.0 / 9.0, 1e-12);
  }
  // the beam narrows and the stones shrink while their spacing grows
  const auto stones = difficulty_ranges(TerrainType::kStones);
  ASSERT_EQ(stones.size(), 2u);
  EXPECT_LT(level_value(stones[0], 9), level_value(stones[0], 0));
  EXPECT_GT(level_value(stones[1], 9), level_value(stones[1], 0));
  EXPECT_DOUBLE_EQ(level_value(difficulty_ranges(TerrainType::kBeam)[0], 9), 0.30);
  EXPECT_THROW(level_value(gap, 10), std::runtime_error);
  EXPECT_THROW(level_value(gap, -1), std::runtime_error);
}

TEST(TerrainTypes, NamesRoundTripAndUnknownNamesAreErrors) {
  for (TerrainType t : kAllTerrainTypes) EXPECT_EQ(parse_terrain_type(terrain_type_name(t)), t);
  try {
    parse_terrain_type("lava");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "unknown terrain type 'lava' (expected one of stairs, platform, gap, "
                           "slope, discrete, beam, stones, barrier)");
  }
}

// A training grid's own level 0 (LevelZeroValues): the named parameter's levels run uniformly
// from it to the paper's hard end; the other parameters keep the paper's levels.
TEST(DifficultyTable, LevelZeroValuesMoveOnlyTheEasyEndOfTheirParameter) {
  const DifficultyRange stairs = difficulty_ranges(TerrainType::kStairs, {{"step_height", 0.03}}).at(0);
  EXPECT_DOUBLE_EQ(level_value(stairs, 0), 0.03);
  EXPECT_DOUBLE_EQ(level_value(stairs, 9), 0.30);
  EXPECT_NEAR(level_value(stairs, 3), 0.03 + 0.27 * 3 / 9, 1e-12);  // 0.12: the paper's level 1 is 0.122
  EXPECT_DOUBLE_EQ(level_value(difficulty_ranges(TerrainType::kGap, {{"step_height", 0.03}}).at(0), 0), 0.20);
  // stones: one of its two parameters moved, the other the paper's
  const auto stones = difficulty_ranges(TerrainType::kStones, {{"stone_size", 0.8}});
  EXPECT_DOUBLE_EQ(level_value(stones.at(0), 0), 0.8);
  EXPECT_DOUBLE_EQ(level_value(stones.at(1), 0), 0.10);
  // a wider beam is easier (its width shrinks with the level); one narrower than level 9's is not
  EXPECT_DOUBLE_EQ(level_value(difficulty_ranges(TerrainType::kBeam, {{"beam_width", 0.7}}).at(0), 0), 0.7);
  auto message = [](const LevelZeroValues& v) {
    try {
      check_level_zero_values(v);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{"step_height", 0.03}, {"beam_width", 0.7}}), "no error");
  const std::string unknown = message({{"stair_height", 0.03}});
  EXPECT_NE(unknown.find("stair_height"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("step_height"), std::string::npos) << unknown;  // the valid names
  EXPECT_NE(message({{"beam_width", 0.2}}).find("beam_width"), std::string::npos);
  EXPECT_NE(message({{"step_height", 0.30}}).find("easy side"), std::string::npos) << "level 0 = level 9";
  EXPECT_NE(message({{"step_height", 0.5}}).find("easy side"), std::string::npos);
  EXPECT_NE(message({{"step_height", -0.01}}).find("positive"), std::string::npos);
  EXPECT_NE(message({{"step_height", std::nan("")}}).find("positive"), std::string::npos);
}

}  // namespace
}  // namespace unipoint
