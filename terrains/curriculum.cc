#include "terrains/curriculum.h"

#include <stdexcept>
#include <string>

namespace unipoint {

std::vector<TerrainType> terrain_type_cycle(const std::array<int, kNumTerrainTypes>& type_weights) {
  int total = 0;
  for (int t = 0; t < kNumTerrainTypes; ++t) {
    const int w = type_weights[static_cast<std::size_t>(t)];
    if (w < 0 || w > kMaxTerrainWeight) {
      throw std::invalid_argument("curriculum: the weight of " +
                                  std::string(terrain_type_name(kAllTerrainTypes[static_cast<std::size_t>(t)])) +
                                  " is " + std::to_string(w) + "; expected 0 to " +
                                  std::to_string(kMaxTerrainWeight));
    }
    total += w;
  }
  if (total == 0) throw std::invalid_argument("curriculum: every terrain type has weight 0");
  std::vector<TerrainType> cycle;
  std::array<long, kNumTerrainTypes> credit{};
  for (int slot = 0; slot < total; ++slot) {
    std::size_t pick = 0;
    for (std::size_t t = 0; t < credit.size(); ++t) {
      credit[t] += type_weights[t];
      if (credit[t] > credit[pick]) pick = t;
    }
    credit[pick] -= total;
    cycle.push_back(kAllTerrainTypes[pick]);
  }
  return cycle;
}

TerrainCurriculum::TerrainCurriculum(int num_envs, const CurriculumConfig& config,
                                     RandomEngine& rng, int first_env)
    : config_(config) {
  if (first_env < 0) throw std::invalid_argument("curriculum: first_env must be >= 0");
  if (num_envs < 1) throw std::invalid_argument("curriculum: need at least one environment");
  if (config.num_levels < 1) throw std::invalid_argument("curriculum: num_levels must be >= 1");
  if (config.max_initial_level < 0 || config.max_initial_level >= config.num_levels) {
    throw std::invalid_argument("curriculum: max_initial_level must lie in [0, num_levels)");
  }
  if (!(config.demote_fraction > 0.0 && config.demote_fraction <= 1.0)) {
    throw std::invalid_argument("curriculum: demote_fraction must lie in (0, 1]");
  }
  const std::vector<TerrainType> cycle = terrain_type_cycle(config.type_weights);
  const std::size_t period = cycle.size();
  types_.resize(num_envs);
  levels_.resize(num_envs);
  for (int e = 0; e < first_env; ++e) (void)uniform_index(rng, config.max_initial_level + 1);
  for (int e = 0; e < num_envs; ++e) {
    types_[e] = cycle[static_cast<std::size_t>(first_env + e) % period];
    levels_[e] = static_cast<int>(uniform_index(rng, config.max_initial_level + 1));
  }
}

CurriculumMove TerrainCurriculum::decide(int env, const EpisodeOutcome& o) const {
  const int lvl = levels_.at(env);
  if (o.final_x_m >= o.midpoint_x_m) {
    return lvl + 1 >= config_.num_levels ? CurriculumMove::kRandom : CurriculumMove::kUp;
  }
  // a standing-still command is never a reason to demote, whatever the episode's end
  if (o.commanded_distance_m < config_.min_command_distance_m) return CurriculumMove::kStay;
  if (o.distance_m < config_.demote_fraction * o.commanded_distance_m) {
    return lvl > 0 ? CurriculumMove::kDown : CurriculumMove::kStay;
  }
  return CurriculumMove::kStay;
}

CurriculumMove TerrainCurriculum::update(int env, const EpisodeOutcome& outcome,
                                         RandomEngine& rng) {
  const CurriculumMove move = decide(env, outcome);
  int& lvl = levels_.at(env);
  switch (move) {
    case CurriculumMove::kUp: ++lvl; break;
    case CurriculumMove::kDown: --lvl; break;
    case CurriculumMove::kRandom:
      lvl = static_cast<int>(uniform_index(rng, static_cast<std::uint64_t>(config_.num_levels)));
      break;
    case CurriculumMove::kStay: break;
  }
  return move;
}

void TerrainCurriculum::set_level(int env, int level) {
  if (level < 0 || level >= config_.num_levels) {
    throw std::runtime_error("curriculum: level " + std::to_string(level) +
                             " out of range (expected 0.." +
                             std::to_string(config_.num_levels - 1) + ")");
  }
  levels_.at(env) = level;
}

std::vector<int> TerrainCurriculum::level_histogram(TerrainType type) const {
  std::vector<int> h(config_.num_levels, 0);
  for (std::size_t e = 0; e < levels_.size(); ++e) {
    if (types_[e] == type) ++h[levels_[e]];
  }
  return h;
}

double TerrainCurriculum::mean_level() const {
  double sum = 0.0;
  for (int l : levels_) sum += l;
  return sum / static_cast<double>(levels_.size());
}

}  // namespace unipoint
