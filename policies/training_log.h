#pragma once
// log.csv of a training run: one row per PPO iteration, columns in a fixed order (the first row
// written names them). Appended and flushed row by row, so a crash loses at most the row being
// written; a resumed run first drops the rows after its checkpoint's iteration (atomically), so
// the log never holds an iteration twice.
//
// Columns: iteration, env_steps, wall_time_s, then per iteration
//   sim_s, learn_s                      wall time of the rollout and of the PPO update
//   sim_steps_per_s, train_steps_per_s  env control steps per second of simulation alone and of
//                                       the whole iteration
//   mean_step_reward                    the total reward the learner saw per control step (after
//                                       rewards.only_positive_total when on)
//   reward_<term>                       each weighted term per control step (never clipped)
//   episodes, mean_episode_return, mean_episode_length_s, success_rate, fall_rate
//                                       over the episodes that ended in this iteration
//                                       (success: crossed the goal line, among the episodes
//                                       with a forward command)
//   level_<terrain> (8), mean_level     curriculum level averaged over that type's environments
//   surrogate_loss, value_loss, entropy, approx_kl, clip_fraction, learning_rate, action_std

#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace unipoint {

using LogRow = std::vector<std::pair<std::string, double>>;

class TrainingLog {
 public:
  // Opens `path` for appending, first dropping the rows whose iteration is `first_new_iteration`
  // or later (and a torn last line): this session logs those again. A resume passes its
  // checkpoint's iteration count, a new run 0. A log written before some reward_* columns
  // existed (this build's columns less those, in order) is rewritten with them, 0 in the old
  // rows: the terms did not exist, so their weighted value was 0. Any other header that differs
  // from `columns` is an error naming the file.
  TrainingLog(std::filesystem::path path, std::vector<std::string> columns,
              long first_new_iteration);
  ~TrainingLog();
  TrainingLog(const TrainingLog&) = delete;
  TrainingLog& operator=(const TrainingLog&) = delete;

  // Appends one row; its names must equal the columns, in order.
  void append(const LogRow& row);

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::FILE* file_ = nullptr;
};

// Reads a log back (for the learning curve and tests): the header and the rows as numbers.
struct LogTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // Index of a column; throws naming the file when absent.
  std::size_t column(const std::string& name) const;
  std::string source;
};
LogTable read_training_log(const std::filesystem::path& path);

// "%.9g": enough digits to reproduce a float, shortest for integers; locale-free.
std::string format_log_number(double v);

}  // namespace unipoint
