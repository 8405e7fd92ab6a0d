#pragma once
// The terrain curriculum of the paper (after Rudin et al., "Learning to walk in minutes"), as a
// unit with explicit state: one (type, level) per environment, updated at each episode end.
//
//   passed the track midpoint                        -> up one level
//   else covered less than half the commanded distance -> down one level (never below 0)
//   at the top level and passed the midpoint         -> a uniformly random level 0..9
//
// An episode whose commanded distance is (near) zero -- a standing-still command -- is never
// demoted: standing still is what it was asked to do. The type of an environment never changes,
// as in the paper's grid of columns: environment i walks type i mod 8, or with type weights the
// i-th type of their weighted round robin (terrain_type_cycle below).

#include <array>
#include <cstdint>
#include <vector>

#include "core/random_stream.h"
#include "terrains/difficulty_table.h"
#include "terrains/terrain_types.h"

namespace unipoint {

// The paper's grid: one environment of each type per cycle of the round robin.
inline constexpr std::array<int, kNumTerrainTypes> kEqualTerrainWeights = {1, 1, 1, 1, 1, 1, 1, 1};

struct CurriculumConfig {
  int num_levels = kNumLevels;
  int max_initial_level = 0;          // initial levels are uniform in [0, max_initial_level]
  double demote_fraction = 0.5;       // "less than half the commanded distance"
  double min_command_distance_m = 0.05;  // below this the command counts as "stand still"
  // The training grid's own level 0 of some difficulty parameters (LevelZeroValues); the levels
  // the rule moves between are then that grid's. Empty: the paper's.
  LevelZeroValues level0_values;
  // How many environments of each type (kAllTerrainTypes order) per cycle of the round robin:
  // all 1 is the paper's equal grid; {stairs: 3} gives stairs three columns for every other
  // type's one (legged_gym's terrain proportions); 0 leaves a type out. Not all 0.
  std::array<int, kNumTerrainTypes> type_weights = kEqualTerrainWeights;
};

// The largest terrain weight: the cycle below holds the sum of the weights.
inline constexpr int kMaxTerrainWeight = 1000;

// One cycle of the weighted round robin: type t appears type_weights[t] times, spread as evenly
// as a smooth weighted round robin spreads them (each slot goes to the type furthest behind its
// share, the first in kAllTerrainTypes order on a tie), so that any run of consecutive
// environments -- one MPI rank's, one thread's -- holds every type near its share. Equal weights
// give kAllTerrainTypes in order. Throws std::invalid_argument on a weight outside
// [0, kMaxTerrainWeight] or all 0.
std::vector<TerrainType> terrain_type_cycle(const std::array<int, kNumTerrainTypes>& type_weights);

// What the curriculum needs from a finished episode (any ending: goal, fall, timeout).
struct EpisodeOutcome {
  double final_x_m = 0.0;             // base x at the episode's end, tile frame
  double midpoint_x_m = 0.0;          // TerrainMetadata::midpoint_x() of the tile it walked
  double distance_m = 0.0;            // planar distance from the start to the final base position
  double commanded_distance_m = 0.0;  // commanded planar speed integrated over the episode
                                      // (legged_gym uses |v_cmd| x the episode time limit)
};

enum class CurriculumMove : std::uint8_t { kStay, kUp, kDown, kRandom };

class TerrainCurriculum {
 public:
  // Types are assigned round robin; initial levels are drawn from `rng` in environment order.
  // `first_env` is the global index of environment 0 when these environments are a slice
  // [first_env, first_env + num_envs) of a larger set (one MPI rank's share of a run): types and
  // initial levels are then exactly those the whole set's curriculum gives that slice (the
  // first_env draws before it are made and discarded). 0 for a whole set.
  TerrainCurriculum(int num_envs, const CurriculumConfig& config, RandomEngine& rng,
                    int first_env = 0);

  int num_envs() const { return static_cast<int>(levels_.size()); }
  int level(int env) const { return levels_.at(env); }
  TerrainType type(int env) const { return types_.at(env); }
  const CurriculumConfig& config() const { return config_; }

  // Applies the rule to one environment's finished episode; draws from `rng` only for kRandom
  // (pass the environment's own terrain stream for thread-count independence).
  CurriculumMove update(int env, const EpisodeOutcome& outcome, RandomEngine& rng);
  // The move `update` would make, without changing state or drawing.
  CurriculumMove decide(int env, const EpisodeOutcome& outcome) const;

  // Sets a level directly (resuming from a checkpoint); throws when out of range.
  void set_level(int env, int level);
  // Environments per level of one type (size num_levels), for logging.
  std::vector<int> level_histogram(TerrainType type) const;
  // Mean level over all environments.
  double mean_level() const;

 private:
  CurriculumConfig config_;
  std::vector<TerrainType> types_;
  std::vector<int> levels_;
};

}  // namespace unipoint
