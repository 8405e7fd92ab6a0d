#pragma once
// One evaluation episode: what to run (EpisodeKey, EpisodeSpec) and what happened (EpisodeRecord).
// episodes.csv holds one EpisodeRecord per row; every table is derived from it alone.

#include <cstdint>
#include <optional>
#include <string>

namespace unipoint {

enum class EpisodeEnd : std::uint8_t {
  kSuccess,      // crossed the goal line within the time limit without falling
  kFall,         // the training termination rule fired
  kTimeout,      // still going at the time limit
  kPolicyFault,  // the policy returned NaN / a wrong shape / crashed: counted as a failure
  kSimFault,     // the simulation went non-finite: excluded from success rates, reported apart
};

const char* to_string(EpisodeEnd outcome);
// Throws std::invalid_argument naming the text when it is not an outcome name.
EpisodeEnd outcome_from_string(const std::string& text);

// Where an episode sits in a protocol. Equal keys are the same episode in every run.
struct EpisodeKey {
  std::string method;     // e.g. "unipoint", "blind", or a user's plug-in name
  std::string condition;  // "nominal", "point_loss_10", "lidar_off", ...
  std::string terrain;    // terrain type name
  int level = 0;          // difficulty level 0..9, or -1 for a setting with exact parameters
  int seed = 0;           // training seed index of the method's checkpoint
  int env = 0;            // environment index within the seed
  int rollout = 0;        // rollout index within the environment

  auto operator<=>(const EpisodeKey&) const = default;
};

// The key with the method, or the condition, left out: equal for an episode's twins across
// methods (across conditions), which the plan gives the same seed (benchmarks/protocol.cc).
inline EpisodeKey without_method(EpisodeKey k) {
  k.method.clear();
  return k;
}
inline EpisodeKey without_condition(EpisodeKey k) {
  k.condition.clear();
  return k;
}

// Everything a runner needs besides the key.
struct EpisodeSpec {
  EpisodeKey key;
  std::size_t plan_index = 0;     // position in the protocol's canonical episode order
  std::uint64_t episode_seed = 0;  // seeds terrain layout, randomization and noise; independent
                                   // of the method, so every method meets the same episodes
  double command_vx_mps = 1.0;    // forward command (negative: walk backward)
};

struct EpisodeRecord {
  EpisodeKey key;
  EpisodeEnd outcome = EpisodeEnd::kTimeout;
  double distance_m = 0.0;                  // progress along the track's direction at the end
  // The greatest progress along the track's direction at any control step: a policy that climbs
  // three treads and walks back down ends near its start but got this far. NaN when the episode
  // was read from an episodes.csv written before the column existed (session 23).
  double max_progress_m = 0.0;
  double duration_s = 0.0;                  // simulated time until the episode ended
  double mean_velocity_error_mps = 0.0;     // |v_xy - v_cmd| averaged over the episode
  double illegal_contact_ratio = 0.0;       // fraction of control steps with illegal contact
  std::string note;                         // fault message, if any (no commas or newlines)
};

}  // namespace unipoint
