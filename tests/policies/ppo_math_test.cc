// GAE, running statistics and the training log: the arithmetic under PPO, checked against
// values computed by hand here.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "policies/gae.h"
#include "policies/running_stats.h"
#include "policies/training_log.h"

namespace unipoint {
namespace {

TEST(Gae, MatchesHandComputedRecursionWithEpisodeEnd) {
  // 3 steps, 1 env; the episode ends after step 1 (index 1), so step 0..1 do not see step 2
  const std::vector<float> r{1.0f, 2.0f, 3.0f}, v{0.5f, 1.0f, 1.5f};
  const std::vector<std::uint8_t> done{0, 1, 0};
  const std::vector<float> last{2.0f};
  const double g = 0.9, l = 0.8;
  const AdvantageBatch b = compute_gae(r, v, done, last, 3, 1, g, l);
  const double d2 = 3.0 + g * 2.0 - 1.5;  // bootstraps from last value
  const double a2 = d2;
  const double d1 = 2.0 - 1.0;            // terminal: no bootstrap
  const double a1 = d1;
  const double d0 = 1.0 + g * 1.0 - 0.5;
  const double a0 = d0 + g * l * a1;
  EXPECT_NEAR(b.advantages[2], a2, 1e-6);
  EXPECT_NEAR(b.advantages[1], a1, 1e-6);
  EXPECT_NEAR(b.advantages[0], a0, 1e-6);
  EXPECT_NEAR(b.returns[0], a0 + 0.5, 1e-6);
}

TEST(Gae, EnvironmentsAreIndependentColumns) {
  // 2 steps x 2 envs, row t*N + n; env 1 has rewards 0, so its advantages only see its values
  const std::vector<float> r{1, 0, 1, 0}, v{0, 1, 0, 1};
  const std::vector<std::uint8_t> done{0, 0, 0, 0};
  const std::vector<float> last{0, 1};
  const AdvantageBatch b = compute_gae(r, v, done, last, 2, 2, 1.0, 1.0);
  EXPECT_NEAR(b.advantages[0], 2.0, 1e-6);  // env 0: 1 + 1
  EXPECT_NEAR(b.advantages[1], 0.0, 1e-6);  // env 1: values telescope to 0
  EXPECT_THROW(compute_gae(r, v, done, last, 3, 2, 1.0, 1.0), std::invalid_argument);
}

TEST(RunningStats, BatchesMergeToTheTwoPassMeanAndVariance) {
  std::vector<float> all;
  RunningStats s(2);
  for (int batch = 0; batch < 3; ++batch) {
    std::vector<float> rows;
    for (int i = 0; i < 5 + batch; ++i) {
      rows.push_back(static_cast<float>(batch * 10 + i));
      rows.push_back(static_cast<float>(-3.0 * i + 0.25 * batch));
    }
    s.add_batch(rows, rows.size() / 2);
    all.insert(all.end(), rows.begin(), rows.end());
  }
  const std::size_t n = all.size() / 2;
  for (std::size_t j = 0; j < 2; ++j) {
    double mean = 0, var = 0;
    for (std::size_t i = 0; i < n; ++i) mean += all[i * 2 + j];
    mean /= n;
    for (std::size_t i = 0; i < n; ++i) var += (all[i * 2 + j] - mean) * (all[i * 2 + j] - mean);
    var /= n;
    EXPECT_NEAR(s.mean()[j], mean, 1e-9);
    EXPECT_NEAR(s.variance()[j], var, 1e-9);
  }
  EXPECT_EQ(s.count(), static_cast<double>(n));
  // a constant component normalizes by epsilon, not by zero
  RunningStats c(1);
  const std::vector<float> same{4, 4, 4};
  c.add_batch(same, 3);
  EXPECT_FLOAT_EQ(c.std_for_normalization(1e-2)[0], 1e-2f);
}

TEST(TrainingLog, ResumeDropsLaterRowsAndATornLine) {
  const auto dir = std::filesystem::temp_directory_path() / "unipoint_training_log_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "log.csv";
  const std::vector<std::string> cols{"iteration", "x"};
  {
    TrainingLog log(path, cols, 0);
    for (int i = 0; i < 5; ++i) log.append({{"iteration", i}, {"x", 0.5 * i}});
  }
  {
    std::ofstream torn(path, std::ios::app);
    torn << "5";  // a crash in the middle of a row
  }
  {
    TrainingLog log(path, cols, 3);  // resumed from the checkpoint after iteration 2
    log.append({{"iteration", 3}, {"x", 7.0}});
  }
  const LogTable t = read_training_log(path);
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[2][0], 2.0);
  EXPECT_EQ(t.rows[3][0], 3.0);
  EXPECT_EQ(t.rows[3][1], 7.0);
  // a log written with other columns is refused, naming the file
  try {
    TrainingLog other(path, {"iteration", "y"}, 3);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
  }
  EXPECT_THROW(TrainingLog(path, cols, 3).append({{"iteration", 4}}), std::logic_error);
  // a new run in a folder whose earlier run died before its first checkpoint starts the log anew
  {
    TrainingLog log(path, cols, 0);
    log.append({{"iteration", 0}, {"x", 9.0}});
  }
  const LogTable fresh = read_training_log(path);
  ASSERT_EQ(fresh.rows.size(), 1u);
  EXPECT_EQ(fresh.rows[0][1], 9.0);
}

TEST(TrainingLog, ALogFromBeforeAddedRewardTermsOrTheSymmetryLossIsMigratedOnResume) {
  const auto dir = std::filesystem::temp_directory_path() / "unipoint_training_log_migration";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "log.csv";
  write_file_atomic(path, "iteration,reward_a,episodes\n0,0.5,3\n1,0.25,4\n2,0.125,5\n");
  // this build logs two more reward terms, one between and one after the old ones
  const std::vector<std::string> cols{"iteration", "reward_new", "reward_a", "reward_later", "episodes"};
  {
    TrainingLog log(path, cols, 2);  // resumed after iteration 1
    log.append({{"iteration", 2}, {"reward_new", 9}, {"reward_a", 8}, {"reward_later", 7}, {"episodes", 6}});
  }
  EXPECT_EQ(read_file(path),
            "iteration,reward_new,reward_a,reward_later,episodes\n0,0,0.5,0,3\n1,0,0.25,0,4\n2,9,8,7,6\n");
  // a missing column that is not a reward term, or columns in another order, are still refused
  write_file_atomic(path, "iteration,reward_a\n0,1\n");
  EXPECT_THROW(TrainingLog(path, cols, 0), std::runtime_error);
  write_file_atomic(path, "iteration,episodes,reward_a\n0,1,2\n");
  EXPECT_THROW(TrainingLog(path, {"iteration", "reward_a", "episodes"}, 0), std::runtime_error);
  EXPECT_EQ(read_file(path), "iteration,episodes,reward_a\n0,1,2\n");  // and left as it was
  // the symmetry loss column came later too: the runs before it applied none
  write_file_atomic(path, "iteration,action_std\n0,0.3\n");
  {
    TrainingLog log(path, {"iteration", "action_std", "symmetry_loss"}, 1);
    log.append({{"iteration", 1}, {"action_std", 0.25}, {"symmetry_loss", 0.5}});
  }
  EXPECT_EQ(read_file(path), "iteration,action_std,symmetry_loss\n0,0.3,0\n1,0.25,0.5\n");
}

TEST(TrainingLog, NumbersRoundTripAFloat) {
  EXPECT_EQ(format_log_number(3.0), "3");
  const float f = 0.1f;
  EXPECT_EQ(static_cast<float>(std::strtod(format_log_number(f).c_str(), nullptr)), f);
}

}  // namespace
}  // namespace unipoint
