// The curriculum state machine on scripted episode outcomes.

#include "terrains/curriculum.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace unipoint {
namespace {

// an episode on a track whose midpoint is at x = 5 m, start at x = 1.5 m
EpisodeOutcome walked(double final_x, double commanded) {
  return EpisodeOutcome{final_x, 5.0, std::abs(final_x - 1.5), commanded};
}

class CurriculumTest : public ::testing::Test {
 protected:
  RandomEngine rng_ = make_stream(1, 0, 0, StreamPurpose::kTerrain);
  TerrainCurriculum cur_{16, CurriculumConfig{}, rng_};
};

TEST_F(CurriculumTest, StartsAtLevelZeroWithTypesRoundRobin) {
  for (int e = 0; e < 16; ++e) {
    EXPECT_EQ(cur_.level(e), 0);
    EXPECT_EQ(cur_.type(e), kAllTerrainTypes[e % 8]);
  }
}

TEST_F(CurriculumTest, PassingTheMidpointMovesUpOneLevel) {
  EXPECT_EQ(cur_.update(3, walked(5.0, 8.0), rng_), CurriculumMove::kUp);
  EXPECT_EQ(cur_.level(3), 1);
  EXPECT_EQ(cur_.update(3, walked(9.0, 8.0), rng_), CurriculumMove::kUp);
  EXPECT_EQ(cur_.level(3), 2);
  EXPECT_EQ(cur_.level(2), 0);  // others untouched
}

TEST_F(CurriculumTest, LessThanHalfTheCommandedDistanceMovesDown) {
  cur_.set_level(0, 4);
  // walked 1.5 m of 4 m commanded: < half
  EXPECT_EQ(cur_.update(0, walked(3.0, 4.0), rng_), CurriculumMove::kDown);
  EXPECT_EQ(cur_.level(0), 3);
  // walked 2.5 m of 4 m commanded: more than half, but not past the midpoint: stay
  EXPECT_EQ(cur_.update(0, walked(4.0, 4.0), rng_), CurriculumMove::kStay);
  EXPECT_EQ(cur_.level(0), 3);
  // exactly half is not "less than half"
  EXPECT_EQ(cur_.update(0, walked(3.5, 4.0), rng_), CurriculumMove::kStay);
}

TEST_F(CurriculumTest, LevelZeroIsTheFloor) {
  EXPECT_EQ(cur_.update(1, walked(1.5, 10.0), rng_), CurriculumMove::kStay);
  EXPECT_EQ(cur_.level(1), 0);
}

TEST_F(CurriculumTest, AZeroCommandTimeoutIsNeverDemoted) {
  cur_.set_level(5, 6);
  // stood still for the whole episode because the command was zero
  EXPECT_EQ(cur_.update(5, walked(1.5, 0.0), rng_), CurriculumMove::kStay);
  // a tiny command (numerical noise) counts as standing still too
  EXPECT_EQ(cur_.update(5, walked(1.5, 0.01), rng_), CurriculumMove::kStay);
  EXPECT_EQ(cur_.level(5), 6);
  // but the same timeout under a real command is demoted
  EXPECT_EQ(cur_.update(5, walked(1.5, 5.0), rng_), CurriculumMove::kDown);
  EXPECT_EQ(cur_.level(5), 5);
}

TEST_F(CurriculumTest, TheTopLevelSucceedingGoesToARandomLevel) {
  std::vector<int> seen(10, 0);
  for (int trial = 0; trial < 400; ++trial) {
    cur_.set_level(7, 9);
    EXPECT_EQ(cur_.update(7, walked(6.0, 8.0), rng_), CurriculumMove::kRandom);
    ++seen.at(cur_.level(7));
  }
  // uniform over all ten levels: each one appears (400 draws, p(miss one) ~ 1e-17)
  for (int l = 0; l < 10; ++l) EXPECT_GT(seen[l], 10) << "level " << l;
  // failing at the top level follows the ordinary rules
  cur_.set_level(7, 9);
  EXPECT_EQ(cur_.update(7, walked(2.0, 8.0), rng_), CurriculumMove::kDown);
  EXPECT_EQ(cur_.level(7), 8);
}

TEST_F(CurriculumTest, AScriptedRunClimbsAndFallsBack) {
  // env 2 (gap) over ten episodes: up x4, timeout with zero command, fail, up, stay, fail x2
  const EpisodeOutcome script[] = {walked(6, 8), walked(7, 8), walked(5.1, 8), walked(8, 8),
                                   walked(1.6, 0), walked(2, 8), walked(6, 8), walked(4.5, 4),
                                   walked(2, 8), walked(1.5, 8)};
  const int want[] = {1, 2, 3, 4, 4, 3, 4, 4, 3, 2};
  for (int i = 0; i < 10; ++i) {
    cur_.update(2, script[i], rng_);
    EXPECT_EQ(cur_.level(2), want[i]) << "after episode " << i;
  }
  EXPECT_EQ(cur_.level_histogram(TerrainType::kGap), (std::vector<int>{1, 0, 1, 0, 0, 0, 0, 0, 0, 0}));
}

TEST_F(CurriculumTest, DecideDoesNotChangeState) {
  cur_.set_level(4, 3);
  EXPECT_EQ(cur_.decide(4, walked(9, 8)), CurriculumMove::kUp);
  EXPECT_EQ(cur_.level(4), 3);
}

TEST(Curriculum, InitialLevelsAreDrawnFromTheStream) {
  CurriculumConfig cfg;
  cfg.max_initial_level = 4;
  RandomEngine a = make_stream(9, 0, 0, StreamPurpose::kTerrain);
  RandomEngine b = make_stream(9, 0, 0, StreamPurpose::kTerrain);
  TerrainCurriculum ca(64, cfg, a), cb(64, cfg, b);
  int max_level = 0;
  for (int e = 0; e < 64; ++e) {
    EXPECT_EQ(ca.level(e), cb.level(e));
    EXPECT_LE(ca.level(e), 4);
    max_level = std::max(max_level, ca.level(e));
  }
  EXPECT_EQ(max_level, 4);
  EXPECT_THROW(ca.set_level(0, 10), std::runtime_error);
}

// One MPI rank's slice [first_env, first_env + n) of a run's environments: the same types and
// initial levels as those environments have in one curriculum over the whole run.
TEST(Curriculum, ASliceIsThatPartOfTheWholeSet) {
  CurriculumConfig cfg;
  cfg.max_initial_level = 6;
  RandomEngine a = make_stream(9, 0, 0, StreamPurpose::kTerrain);
  const TerrainCurriculum whole(24, cfg, a);
  for (int first : {0, 5, 12}) {
    RandomEngine b = make_stream(9, 0, 0, StreamPurpose::kTerrain);
    const TerrainCurriculum slice(12, cfg, b, first);
    for (int e = 0; e < 12; ++e) {
      EXPECT_EQ(slice.type(e), whole.type(first + e)) << first << " + " << e;
      EXPECT_EQ(slice.level(e), whole.level(first + e)) << first << " + " << e;
    }
  }
  RandomEngine c = make_stream(9, 0, 0, StreamPurpose::kTerrain);
  EXPECT_THROW(TerrainCurriculum(4, cfg, c, -1), std::invalid_argument);
}

// Type weights: each type appears its weight's times per cycle, spread evenly; equal weights are
// the plain round robin the curriculum always had; a slice is still the whole set's part.
TEST(Curriculum, TypeWeightsGiveEachTypeItsShareOfTheEnvironments) {
  CurriculumConfig cfg;
  EXPECT_EQ(terrain_type_cycle(cfg.type_weights),
            std::vector<TerrainType>(kAllTerrainTypes.begin(), kAllTerrainTypes.end()));
  cfg.type_weights = {3, 1, 1, 1, 1, 1, 1, 0};  // stairs x3, no barrier: a cycle of 9
  const std::vector<TerrainType> cycle = terrain_type_cycle(cfg.type_weights);
  ASSERT_EQ(cycle.size(), 9u);
  // worked by hand: credits +w each slot, the largest (first on a tie) takes it and pays 9
  const std::vector<TerrainType> want = {
      TerrainType::kStairs, TerrainType::kPlatform, TerrainType::kGap,
      TerrainType::kSlope,  TerrainType::kStairs,   TerrainType::kDiscrete,
      TerrainType::kBeam,   TerrainType::kStones,   TerrainType::kStairs};
  EXPECT_EQ(cycle, want);

  RandomEngine a = make_stream(9, 0, 0, StreamPurpose::kTerrain);
  const TerrainCurriculum whole(36, cfg, a);
  std::array<int, kNumTerrainTypes> count{};
  for (int e = 0; e < 36; ++e) ++count[static_cast<std::size_t>(terrain_index(whole.type(e)))];
  EXPECT_EQ(count, (std::array<int, kNumTerrainTypes>{12, 4, 4, 4, 4, 4, 4, 0}));
  EXPECT_EQ(whole.level_histogram(TerrainType::kBarrier), std::vector<int>(kNumLevels, 0));
  RandomEngine b = make_stream(9, 0, 0, StreamPurpose::kTerrain);
  const TerrainCurriculum slice(10, cfg, b, 13);
  for (int e = 0; e < 10; ++e) EXPECT_EQ(slice.type(e), whole.type(13 + e)) << e;

  cfg.type_weights = {0, 0, 0, 0, 0, 0, 0, 0};
  RandomEngine c = make_stream(9, 0, 0, StreamPurpose::kTerrain);
  EXPECT_THROW(TerrainCurriculum(4, cfg, c), std::invalid_argument);
  cfg.type_weights = {1, 1, -1, 1, 1, 1, 1, 1};
  try {
    terrain_type_cycle(cfg.type_weights);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "curriculum: the weight of gap is -1; expected 0 to 1000");
  }
  cfg.type_weights = {1, 1, 1, 1, 1, 1, 1, 1001};
  EXPECT_THROW(terrain_type_cycle(cfg.type_weights), std::invalid_argument);
}

}  // namespace
}  // namespace unipoint
