// The one table of the paper's difficulty ranges against the paper's CSV, and the level mapping.

#include "terrains/difficulty_table.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace unipoint
