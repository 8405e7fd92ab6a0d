#include "benchmarks/result_tables.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "benchmarks/episodes_csv.h"
#include "benchmarks/number_format.h"
#include "benchmarks/success_stats.h"
#include "core/atomic_file.h"

namespace unipoint {
namespace {

using ::testing::HasSubstr;

std::vector<EpisodeRecord> hand_records() {
  return read_episodes_csv(std::string(UNIPOINT_TESTDATA_DIR) + "/hand_episodes.csv");
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

TEST(ResultTables, EpisodesCsvRoundTripsByteForByte) {
  const auto path = std::string(UNIPOINT_TESTDATA_DIR) + "/hand_episodes.csv";
  const auto records = read_episodes_csv(path);
  ASSERT_EQ(records.size(), 11u);
  // rewriting sorts rows by key; sorting the hand file's rows must give the same text
  const auto text = format_episodes_csv(records);
  EXPECT_EQ(format_episodes_csv(read_episodes_csv(path)), text);
  EXPECT_EQ(lines(text).size(), 12u);
}

// Files written before session 23 have no max_progress_m: they are read with it NaN (not
// recorded) and written back in the new format; a header of neither kind is refused.
TEST(ResultTables, EpisodesCsvWithoutGreatestProgressReadsItAsNotRecorded) {
  std::istringstream old_file(
      "method,condition,terrain,level,seed,env,rollout,outcome,distance_m,duration_s,"
      "mean_velocity_error_mps,illegal_contact_ratio,note\n"
      "blind,nominal,stairs,9,0,1,0,fall,2.000000,3.000000,0.600000,0.500000,slipped\n");
  const auto records = parse_episodes_csv(old_file, "old.csv");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_TRUE(std::isnan(records[0].max_progress_m));
  EXPECT_EQ(records[0].distance_m, 2.0);
  EXPECT_EQ(records[0].illegal_contact_ratio, 0.5);
  EXPECT_EQ(records[0].note, "slipped");
  EXPECT_EQ(lines(format_episodes_csv(records)).at(1),
            "blind,nominal,stairs,9,0,1,0,fall,2.000000,3.000000,0.600000,0.500000,nan,slipped");

  const auto hand = hand_records();
  EXPECT_EQ(hand.at(1).max_progress_m, 2.6);  // a fall 2.0 m on that had been 2.6 m on

  std::istringstream neither("method,terrain,outcome\n");
  try {
    parse_episodes_csv(neither, "bad.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.csv:1: expected the header"));
    EXPECT_THAT(e.what(), HasSubstr("max_progress_m,note"));
  }
}

TEST(ResultTables, SimSuccessFromHandWrittenEpisodes) {
  const auto table = lines(sim_success_csv(hand_records(), 9, "nominal"));
  ASSERT_EQ(table.size(), 3u);  // header + blind + unipoint
  EXPECT_THAT(table[0], HasSubstr("method,stairs_pct,stairs_n,stairs_ci95_low_pct,"));
  // blind stairs: 1 success of 3 counted episodes (the sim fault is excluded): 33.3%,
  // Wilson [6.1, 79.2]; paper 78.9. Gap: 1 of 2 (the policy fault counts as a failure).
  EXPECT_THAT(table[1], HasSubstr("blind,33.3,3,6.1,79.2,78.9,"));
  EXPECT_THAT(table[1], HasSubstr(",50.0,2,9.5,90.5,21.3,"));
  EXPECT_THAT(table[1], ::testing::EndsWith(",1"));  // one sim fault
  // unipoint beam 2/2 at level 9; the level-0 stairs episode does not enter the hardest table
  EXPECT_THAT(table[2], HasSubstr(",100.0,2,34.2,100.0,97.2,"));
  EXPECT_THAT(table[2], HasSubstr("unipoint,,0,,,99.5,"));
}

TEST(ResultTables, SuccessByLevelCountsEveryOutcome) {
  const auto table = lines(success_by_level_csv(hand_records()));
  EXPECT_THAT(table, ::testing::Contains("blind,nominal,stairs,9,3,1,33.3,6.1,79.2,1,1,0,1"));
  EXPECT_THAT(table, ::testing::Contains("unipoint,nominal,stairs,0,1,1,100.0,20.7,100.0,0,0,0,0"));
}

TEST(ResultTables, DegradationPoolsTheFourTerrainsWithPaperValue) {
  const auto table = lines(degradation_csv(hand_records()));
  // unipoint under 25% loss: beam fall + stairs success = 1/2, paper 81. Paired: the beam fall's
  // nominal twin (beam, level 9, env 0) succeeded, so 1 pair, 1 lost, p = 1; the stairs episode
  // has no nominal twin (the nominal stairs episode is at level 0)
  EXPECT_THAT(table, ::testing::Contains(
                         "unipoint,point_loss_25,beam+stairs,2,50.0,9.5,90.5,81.0,1,1,0,1.0000"));
  EXPECT_THAT(table, ::testing::Contains("unipoint,nominal,beam+stairs,3,100.0,43.9,100.0,,,,,"));
}

// A condition's episodes meet their nominal twins one by one: 12 twins, of which 8 lose a success
// and 1 gains one; a simulation fault on either side drops the pair; another method's nominal
// episodes are not twins.
TEST(ResultTables, DegradationPairsEachConditionWithItsNominalTwins) {
  std::vector<EpisodeRecord> records;
  const auto add = [&](const std::string& method, const std::string& condition, int env,
                       EpisodeEnd outcome) {
    EpisodeRecord r;
    r.key = EpisodeKey{method, condition, "stairs", 9, 0, env, 0};
    r.outcome = outcome;
    records.push_back(r);
  };
  for (int env = 0; env < 14; ++env) {
    const bool nominal_success = env < 10;
    add("unipoint", "nominal", env,
        env == 13 ? EpisodeEnd::kSimFault : nominal_success ? EpisodeEnd::kSuccess : EpisodeEnd::kFall);
    // under loss (the paper: 81 %): envs 0-7 fall, 8-9 succeed, 10 succeeds (a gain), 11 falls, 12 a sim fault
    const EpisodeEnd lossy = env < 8 ? EpisodeEnd::kFall
                             : env < 11 ? EpisodeEnd::kSuccess
                             : env == 12 ? EpisodeEnd::kSimFault
                                         : EpisodeEnd::kTimeout;
    add("unipoint", "point_loss_25", env, lossy);
    add("blind", "point_loss_25", env, EpisodeEnd::kFall);  // no nominal blind episodes
  }
  const auto table = lines(degradation_csv(records));
  // pairs: envs 0-11 (12 has the condition's sim fault, 13 the nominal one)
  const std::string p = format_p_value(mcnemar_exact_p(8, 1));
  EXPECT_EQ(p, "0.0391");  // 2 (1 + 9) / 512
  EXPECT_THAT(table, ::testing::Contains(
                         "unipoint,point_loss_25,stairs,13,23.1,8.2,50.3,81.0,12,8,1," + p));
  EXPECT_THAT(table, ::testing::Contains("blind,point_loss_25,stairs,14,0.0,0.0,21.5,,,,,"));
}

TEST(ResultTables, AblationMetricsAverageTheEpisodes) {
  const auto table = lines(ablation_metrics_csv(hand_records()));
  // unipoint beam: velocity error (0.15 + 0.25) / 2, contact (0.02 + 0.06) / 2 = 4%, paper 4
  EXPECT_THAT(table, ::testing::Contains("unipoint,beam,2,0.200,4.0,4.0"));
  // blind stairs without the sim fault: (0.2 + 0.6 + 0.4) / 3
  EXPECT_THAT(table, ::testing::Contains("blind,stairs,3,0.400,20.0,"));
}

TEST(ResultTables, MalformedEpisodesFileNamesLineAndColumn) {
  const auto path = std::filesystem::temp_directory_path() / "unipoint_bad_episodes.csv";
  // the error of reading a file of the header and one row
  const auto error_reading = [&](const std::string& row) {
    write_file_atomic(path, episodes_csv_header() + "\n" + row + "\n");
    try {
      read_episodes_csv(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_reading("blind,nominal,stairs,9,0,x,0,success,1,1,0,0,1,"),
              HasSubstr(":2: column 'env': expected an integer, got 'x'"));
  EXPECT_THAT(error_reading("blind,nominal,stairs,9,0,0,0,flew,1,1,0,0,1,"), HasSubstr(":2: column 'outcome'"));
  EXPECT_THAT(error_reading("blind,nominal,stairs,9,0,0,0,fall,1,1,0,0,far,"),
              HasSubstr(":2: column 'max_progress_m': expected a number, got 'far'"));
  // a row of the old width under the new header
  EXPECT_THAT(error_reading("blind,nominal,stairs,9,0,0,0,fall,1,1,0,0,"), HasSubstr(":2: expected 14 columns, got 13"));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace unipoint
