#pragma once
// The episode runner of `unipoint bench`: one Env and the method's policy per worker, one
// evaluation episode per call, on the protocol's tile at the protocol's command, ending at the
// goal line, a fall, or the tile's time limit.

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "benchmarks/harness.h"
#include "engine/env.h"
#include "policies/policy.h"
#include "terrains/terrain_grid.h"

namespace unipoint {

struct EnvRunnerShared {
  std::shared_ptr<const RobotAsset> robot;
  std::shared_ptr<const TerrainGrid> grid;   // every (type, level) tile, built once for all workers
  std::map<std::string, TerrainTile> settings;  // the protocol's exact-value tiles, by name
  EnvConfig env;                             // evaluation: end_at_goal on
  std::uint64_t run_seed = 0;
  std::map<std::string, std::string> method_specs;  // method name -> policy spec
  std::map<std::string, EvalCondition> conditions;  // condition name -> its degradation
  // The sensors make points (SensorRigConfig::points) in every episode, not only in those of a
  // policy that reads tokens: for the render's point overlays.
  bool points_for_every_policy = false;

  // The tile of an episode: an exact setting's (level -1) or the grid's (type, level).
  const TerrainTile& tile_for(const EpisodeKey& key) const;
};

// The Bullet shape and Embree scene of one exact-value setting tile (benchmarks/exact_setting.h).
TerrainTile make_setting_terrain_tile(const ExactSetting& setting, std::uint64_t seed);

// The policy spec of a method for one training seed: "{seed}" in the spec is replaced by the
// seed index, so "policies/checkpoints/blind_s{seed}.ckpt" names one checkpoint per seed.
std::string policy_spec_for_seed(const std::string& spec, int seed);

// What an episode observer sees at each control step: the environment before the step, the
// observation the policy acted on, and the policy (for its attention). `final` marks the one call
// after the last step.
struct EpisodeStepView {
  const Env& env;
  const Observation& obs;
  const Policy& policy;
  bool final = false;
};
using EpisodeObserver = std::function<void(const EpisodeStepView&)>;

class EnvEpisodeRunner : public EpisodeRunner {
 public:
  EnvEpisodeRunner(std::shared_ptr<const EnvRunnerShared> shared, int worker);
  EpisodeRecord run(const EpisodeSpec& spec) override { return run_observed(spec, nullptr); }
  // The same episode (bit for bit: the observer only reads) with `observer`, when set, called
  // after each act() and once at the end; the renderer replays episodes through it.
  EpisodeRecord run_observed(const EpisodeSpec& spec, const EpisodeObserver& observer);

 private:
  Policy& policy_for(const std::string& method, int seed);

  std::shared_ptr<const EnvRunnerShared> shared_;
  Env env_;
  std::map<std::pair<std::string, int>, std::unique_ptr<Policy>> policies_;
  Observation obs_;
  ActionBatch actions_;
};

// Builds the shared part for a protocol: loads the robot, generates the grid (tiles seeded by
// the protocol's run seed), and checks that every method's policy opens — so that a missing
// checkpoint or an unknown method fails before any episode runs. `points_for_every_policy`: see
// EnvRunnerShared.
std::shared_ptr<const EnvRunnerShared> make_env_runner_shared(const Protocol& protocol,
                                                              const EnvConfig& env,
                                                              bool points_for_every_policy = false);

}  // namespace unipoint
