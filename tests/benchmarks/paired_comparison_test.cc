#include "benchmarks/paired_comparison.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <functional>

#include "benchmarks/number_format.h"
#include "benchmarks/success_stats.h"
#include "core/atomic_file.h"

namespace unipoint {
namespace {

using ::testing::HasSubstr;

EpisodeRecord record(const std::string& method, const std::string& terrain, int env,
                     EpisodeEnd outcome, double distance_m, double duration_s) {
  EpisodeRecord r;
  r.key = EpisodeKey{method, "nominal", terrain, 0, 0, env, 0};
  r.outcome = outcome;
  r.distance_m = distance_m;
  r.duration_s = duration_s;
  return r;
}

constexpr auto S = EpisodeEnd::kSuccess;
constexpr auto F = EpisodeEnd::kFall;
constexpr auto T = EpisodeEnd::kTimeout;

// A hand-made pair of runs; every expected figure below is worked out by hand.
std::vector<EpisodeRecord> run_a() {
  return {record("x", "stairs", 0, S, 8, 10), record("x", "stairs", 1, F, 2, 3),
          record("x", "stairs", 2, T, 4, 20), record("x", "stairs", 3, F, 1, 2),
          record("x", "gap", 0, F, 1, 1),     record("x", "gap", 1, F, 2, 2),
          record("x", "gap", 2, EpisodeEnd::kSimFault, 0, 0.1)};
}
std::vector<EpisodeRecord> run_b() {
  return {record("y", "stairs", 0, S, 8, 10), record("y", "stairs", 1, T, 5, 20),
          record("y", "stairs", 2, F, 3, 4),  record("y", "stairs", 3, F, 1, 2),
          record("y", "gap", 0, S, 8.5, 9),   record("y", "gap", 1, F, 2.5, 2),
          record("y", "gap", 2, F, 1, 1),     record("y", "stones", 0, F, 1, 1)};
}

TEST(PairedComparison, CountsTheChangesOfEachPairAndTheirStatistics) {
  const PairedComparisonResult r = compare_episodes(run_a(), "", run_b(), "");
  ASSERT_EQ(r.rows.size(), 3u);
  const PairedComparison& stairs = r.rows[0];
  EXPECT_EQ(stairs.terrain, "stairs");
  EXPECT_EQ(stairs.pairs, 4u);
  EXPECT_EQ(stairs.identical, 2u);  // env 0 and 3
  EXPECT_EQ(stairs.success_lost + stairs.success_gained, 0u);
  EXPECT_EQ(stairs.falls_a, 2u);
  EXPECT_EQ(stairs.falls_b, 2u);
  EXPECT_EQ(stairs.falls_added, 1u);    // env 2: time-out -> fall
  EXPECT_EQ(stairs.falls_removed, 1u);  // env 1: fall -> time-out
  EXPECT_DOUBLE_EQ(stairs.distance_a_m, 3.75);
  EXPECT_DOUBLE_EQ(stairs.distance_b_m, 4.25);
  EXPECT_DOUBLE_EQ(stairs.distance_diff_m, 0.5);
  EXPECT_NEAR(stairs.distance_diff_se_m, std::sqrt(3.0 / 4.0), 1e-12);  // diffs 0, 3, -1, 0

  const PairedComparison& gap = r.rows[1];  // env 2's simulation fault drops its pair
  EXPECT_EQ(gap.pairs, 2u);
  EXPECT_EQ(gap.success_gained, 1u);
  EXPECT_EQ(gap.success_p, 1.0);  // one discordant pair: 2 x 1/2
  EXPECT_EQ(gap.falls_removed, 1u);
  EXPECT_DOUBLE_EQ(gap.distance_diff_m, 4.0);
  EXPECT_NEAR(gap.distance_diff_se_m, 3.5, 1e-12);  // diffs 7.5, 0.5

  const PairedComparison& all = r.rows[2];
  EXPECT_EQ(all.terrain, "all");
  EXPECT_EQ(all.pairs, 6u);
  EXPECT_EQ(all.successes_a, 1u);
  EXPECT_EQ(all.successes_b, 2u);
  EXPECT_EQ(all.falls_added, 1u);
  EXPECT_EQ(all.falls_removed, 2u);
  EXPECT_DOUBLE_EQ(all.fall_p, 1.0);
  EXPECT_NEAR(all.distance_diff_m, 10.0 / 6.0, 1e-12);
  EXPECT_NEAR(all.distance_diff_se_m, std::sqrt((66.5 - 6.0 * (10.0 / 6.0) * (10.0 / 6.0)) / 5.0 / 6.0), 1e-12);
  EXPECT_EQ(r.unpaired_a, 1u);  // the simulation fault
  EXPECT_EQ(r.unpaired_b, 2u);  // its twin and stones, which A does not have

  const std::string csv = paired_comparison_csv(r);
  EXPECT_THAT(csv, HasSubstr("stairs,4,2,1,1,0,0,1.0000,2,2,1,1,1.0000,3.750,4.250,0.500,0.866,"
                              "4,0.000,0.000,0.000,0.000\n"));
}

// The greatest progress is compared over the pairs where both sides recorded it; an episode read
// from a file written before the column existed (NaN) leaves its pair out of those columns only.
TEST(PairedComparison, GreatestProgressIsComparedWhereBothSidesRecordedIt) {
  std::vector<EpisodeRecord> a = {record("x", "stairs", 0, T, 0.1, 20),
                                  record("x", "stairs", 1, F, 1.0, 5),
                                  record("x", "stairs", 2, T, 2.0, 20)};
  std::vector<EpisodeRecord> b = {record("y", "stairs", 0, T, 0.2, 20),
                                  record("y", "stairs", 1, T, 2.0, 20),
                                  record("y", "stairs", 2, S, 8.0, 12)};
  a[0].max_progress_m = 2.0;
  a[1].max_progress_m = 3.0;
  a[2].max_progress_m = std::nan("");
  b[0].max_progress_m = 2.5;
  b[1].max_progress_m = 4.5;
  b[2].max_progress_m = 8.0;
  const PairedComparison all = compare_episodes(a, "", b, "").rows.back();
  EXPECT_EQ(all.pairs, 3u);
  EXPECT_EQ(all.progress_pairs, 2u);
  EXPECT_DOUBLE_EQ(all.max_progress_a_m, 2.5);
  EXPECT_DOUBLE_EQ(all.max_progress_b_m, 3.5);
  EXPECT_DOUBLE_EQ(all.max_progress_diff_m, 1.0);
  EXPECT_NEAR(all.max_progress_diff_se_m, 0.5, 1e-12);  // diffs 0.5, 1.5: sd 0.707 / sqrt 2
  EXPECT_NEAR(all.distance_diff_m, (0.1 + 1.0 + 6.0) / 3.0, 1e-12);  // the end: all three pairs

  for (auto& r : a) r.max_progress_m = std::nan("");
  const PairedComparisonResult none = compare_episodes(a, "", b, "");
  EXPECT_EQ(none.rows.back().progress_pairs, 0u);
  EXPECT_TRUE(std::isnan(none.rows.back().max_progress_diff_m));
  EXPECT_THAT(paired_comparison_csv(none), HasSubstr(",0,nan,nan,nan,nan\n"));
}

TEST(PairedComparison, TenNewFallsInTenPairsAreSignificant) {
  std::vector<EpisodeRecord> a, b;
  for (int env = 0; env < 12; ++env) {
    a.push_back(record("m", "beam", env, env < 10 ? T : F, 3, 20));
    b.push_back(record("m", "beam", env, F, 1, 2));
  }
  const PairedComparison all = compare_episodes(a, "m", b, "m").rows.back();
  EXPECT_EQ(all.falls_added, 10u);
  EXPECT_EQ(all.falls_removed, 0u);
  EXPECT_NEAR(all.fall_p, 2.0 / 1024.0, 1e-12);
  EXPECT_EQ(format_p_value(all.fall_p), "0.0020");
  EXPECT_EQ(format_p_value(mcnemar_exact_p(0, 40)), "1.8e-12") << "2 / 2^40, not 0.0000";
  EXPECT_DOUBLE_EQ(all.distance_diff_m, -2.0);
  EXPECT_EQ(all.distance_diff_se_m, 0.0);  // every difference the same
}

// Two pairs of runs pooled (one per training seed, say): the first is run_a/run_b above, the
// second twelve beam episodes of which ten fall only in B.
TEST(PairedComparison, PairsOfSeveralRunsPoolTheirCounts) {
  const std::vector<EpisodeRecord> a1 = run_a(), b1 = run_b();
  std::vector<EpisodeRecord> a2, b2;
  for (int env = 0; env < 12; ++env) {
    a2.push_back(record("x", "beam", env, env < 10 ? T : F, 3, 20));
    b2.push_back(record("y", "beam", env, F, 1, 2));
  }
  const PairedComparisonResult r =
      compare_episodes({RunPair{&a1, "", &b1, ""}, RunPair{&a2, "", &b2, ""}});
  ASSERT_EQ(r.rows.size(), 4u);  // stairs, gap, beam, all
  EXPECT_EQ(r.rows[2].terrain, "beam");
  EXPECT_EQ(r.rows[2].pairs, 12u);
  const PairedComparison& all = r.rows[3];
  EXPECT_EQ(all.pairs, 18u);
  EXPECT_EQ(all.falls_added, 11u);   // 1 + 10
  EXPECT_EQ(all.falls_removed, 2u);  // 2 + 0
  EXPECT_NEAR(all.fall_p, 2.0 * (1 + 13 + 78) / 8192.0, 1e-12);  // exact, on 11 against 2
  EXPECT_EQ(all.successes_b, 2u);
  EXPECT_NEAR(all.distance_diff_m, (10.0 - 24.0) / 18.0, 1e-12);  // diffs: 10 in all, 12 x -2
  EXPECT_EQ(r.unpaired_a, 1u);
  EXPECT_EQ(r.unpaired_b, 2u);
  // pooling a pair with itself doubles the counts and keeps the means
  const PairedComparison twice =
      compare_episodes({RunPair{&a1, "", &b1, ""}, RunPair{&a1, "", &b1, ""}}).rows.back();
  const PairedComparison once = compare_episodes(a1, "", b1, "").rows.back();
  EXPECT_EQ(twice.pairs, 2 * once.pairs);
  EXPECT_EQ(twice.falls_removed, 2 * once.falls_removed);
  EXPECT_DOUBLE_EQ(twice.distance_diff_m, once.distance_diff_m);
  EXPECT_LT(twice.distance_diff_se_m, once.distance_diff_se_m);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(PairedComparison, MethodsAreChosenOrNamedAndUnpairedRunsRefused) {
  std::vector<EpisodeRecord> two = run_a();
  for (auto r : run_b()) two.push_back(r);
  EXPECT_THAT(error_of([&] { compare_episodes(two, "", run_b(), ""); }),
              HasSubstr("run a holds the methods x, y; name one with --method-a"));
  EXPECT_THAT(error_of([&] { compare_episodes(two, "z", run_b(), ""); }),
              HasSubstr("run a has no method 'z' (it holds: x, y)"));
  // one file, two methods: x against y
  EXPECT_EQ(compare_episodes(two, "x", two, "y").rows.back().pairs, 6u);
  std::vector<EpisodeRecord> elsewhere = run_b();
  for (auto& r : elsewhere) r.key.level = 9;
  EXPECT_THAT(error_of([&] { compare_episodes(run_a(), "", elsewhere, ""); }),
              HasSubstr("no episode of 'x' has a twin in 'y'"));
  // in a pooled comparison the error names the run pair and its runs
  const std::vector<EpisodeRecord> a = run_a(), b = run_b();
  EXPECT_THAT(error_of([&] { compare_episodes({RunPair{&a, "", &b, ""}, RunPair{&a, "", &elsewhere, ""}}); }),
              HasSubstr("run pair 2: no episode of 'x' has a twin in 'y'"));
  EXPECT_THAT(error_of([&] { compare_episodes({RunPair{&a, "", &b, ""}, RunPair{&two, "", &b, ""}}); }),
              HasSubstr("run a2 holds the methods x, y; name one with --method-a"));
  EXPECT_THAT(error_of([] { compare_episodes(std::vector<RunPair>{}); }), HasSubstr("no pair of runs"));
}

TEST(PairedComparison, RunsOfAnotherRunSeedAreRefused) {
  const auto root = std::filesystem::temp_directory_path() /
                    ("unipoint_paired_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "a");
  std::filesystem::create_directories(root / "b");
  std::filesystem::create_directories(root / "c");
  const auto manifest = [](int run_seed) {
    return "{\"protocol\": {\"run_seed\": " + std::to_string(run_seed) +
           ", \"command_vx_mps\": 1.0, \"training_seeds\": 1}}";
  };
  write_file_atomic(root / "a" / "manifest.json", manifest(0));
  write_file_atomic(root / "b" / "manifest.json", manifest(0));
  write_file_atomic(root / "c" / "manifest.json", manifest(3));
  EXPECT_NO_THROW(check_runs_are_paired(root / "a", root / "b" / "episodes.csv"));
  EXPECT_THAT(error_of([&] { check_runs_are_paired(root / "a", root / "c"); }),
              HasSubstr("protocol.run_seed is 0 in"));
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace unipoint
