#pragma once
// An evaluation protocol (benchmarks/protocols/<name>.yaml): which methods, terrains, levels,
// conditions and how many seeds x environments x rollouts, and the command the robot follows.
// Everything is checked when the file is read, before any episode runs.

#include <filesystem>
#include <string>
#include <vector>

#include "benchmarks/episode.h"
#include "benchmarks/exact_setting.h"
#include "core/config_yaml.h"
#include "sensors/degradation.h"

namespace unipoint {

// A test-time condition: a name and the degradation it applies (on top of the training setting).
struct EvalCondition {
  std::string name = "nominal";
  DegradationConfig degradation;
  bool degradation_set = false;  // false: the method's training degradation applies unchanged
};

// A method and where its policy comes from (a built-in name, a checkpoint, a TorchScript file,
// a plug-in library or a process command — resolved by the policy loader, not here).
struct MethodSpec {
  std::string name;
  std::string spec;
};

struct Protocol {
  std::string name;
  std::string description;
  std::filesystem::path source;  // the YAML file it came from
  std::uint64_t run_seed = 0;
  std::vector<MethodSpec> methods;
  std::vector<std::string> terrains;  // in the paper's order when "all"
  std::vector<int> levels;
  // instead of terrains x levels: tiles at exact parameter values (level -1 in episodes.csv)
  std::vector<ExactSetting> settings;
  std::vector<EvalCondition> conditions;
  int training_seeds = 5;   // checkpoints per method
  int envs = 100;           // environments per seed
  int rollouts = 10;        // rollouts per environment
  double command_vx_mps = 1.0;

  std::size_t episodes_per_method() const;
};

// Reads a protocol file; `name_or_path` is a file path or the name of a file in
// benchmarks/protocols/. Errors name the file, key and expectation.
Protocol load_protocol(const std::string& name_or_path);
Protocol read_protocol(const ConfigNode& root);

// The folder of the shipped protocols.
std::filesystem::path protocols_dir();
// How a manifest names a protocol file: a shipped one relative to the repository root
// ("benchmarks/protocols/quick.yaml", the same on every checkout), any other as given.
std::string protocol_file_for_manifest(const std::filesystem::path& source);

// Every episode of the protocol, in canonical order (method, condition, terrain, level, seed,
// env, rollout), with its seed; with settings, (method, condition, setting, seed, env, rollout)
// and a backward setting's command is -command_vx_mps. The episode seed ignores the method, so methods are compared on
// identical episodes.
std::vector<EpisodeSpec> plan_episodes(const Protocol& protocol);

// The episodes of shard `index` of `count` (index in [0, count)): every count-th of the plan.
std::vector<EpisodeSpec> shard_of(const std::vector<EpisodeSpec>& plan, int index, int count);

// The planned episode whose key is `key` (its seed and command as the plan gives them), so one
// episode of a benchmark run can be replayed alone (`unipoint render --protocol`). Throws
// std::invalid_argument naming the protocol and the part of the key it does not plan, with the
// values it does (e.g. its tiles).
EpisodeSpec planned_episode(const Protocol& protocol, const EpisodeKey& key);

// Parses "i/N" (0-based i); throws naming the text.
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace unipoint
