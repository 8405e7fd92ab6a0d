#pragma once
// What a training run tells its readers: learning_curve.svg (episode return, success rate and
// mean terrain level over environment steps, read from log.csv), learning_curve.png (the same
// panels rasterized with libpng: frames and curves, no text; the SVG carries the titles and
// y ranges) and training_card.md (how the checkpoint was made: steps, wall time, machine, seed,
// curriculum levels, the last iterations' figures). All written atomically at every checkpoint.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "terrains/curriculum.h"
#include "terrains/difficulty_table.h"

namespace unipoint {

// One process's stretch of a run: the fresh start, and each --resume after it. A run trained over
// several sessions, machines or builds says which of them made which iterations.
struct TrainingSession {
  int first_iteration = 0, end_iteration = 0;  // iterations [first, end) of the run
  std::int64_t env_steps = 0;                  // over all ranks, in this session
  double wall_time_s = 0;                      // this session's (the run's own total is the card's)
  std::string started_utc;                     // ISO 8601; empty: not recorded
  std::string began;  // "from the seed", "warm start from `DIR`", "resumed, episodes replayed exactly", ...
  std::string git_commit, build_type, machine;
  std::string layout;  // "1 rank x 2 simulation threads, 2 update workers, 1 BLAS thread"
};

struct TrainingCard {
  std::string policy;
  int iterations = 0;
  std::int64_t env_steps = 0;
  double wall_time_s = 0;
  std::string machine;
  std::uint64_t seed = 0;
  int num_envs = 0;  // over all ranks
  int threads = 0;
  std::string git_commit;
  // a warm start's source (TrainOptions::init_from): "DIR (N iterations, S steps, H h)", one per
  // generation, nearest first; empty for a run initialized from its seed
  std::vector<std::string> initialized_from;
  std::vector<std::vector<int>> level_histograms;  // per terrain type (paper order): envs per level
  // the training grid's own level 0 (curriculum.level0_values); empty: the paper's levels
  LevelZeroValues level0_values;
  // environments per terrain type per round-robin cycle (curriculum.terrain_weights); all 1: the
  // paper's equal grid
  std::array<int, kNumTerrainTypes> terrain_weights = kEqualTerrainWeights;
  std::vector<TrainingSession> sessions;  // oldest first; none: the section is left out
};

// Reads `log_csv` and writes an SVG with three panels sharing the x axis (environment steps),
// and the same figure as a PNG next to it (`svg` with the extension .png; 640 x 550 pixels).
void write_learning_curve(const std::filesystem::path& log_csv, const std::filesystem::path& svg);

// training_card.md in `dir`, with the last 20 log rows' figures: episode return, length,
// success and fall rate per episode (each row weighted by its `episodes`, rows without any
// skipped), mean level and throughput as means over the rows; and a table of its sessions.
void write_training_card(const std::filesystem::path& dir, const TrainingCard& card);

}  // namespace unipoint
