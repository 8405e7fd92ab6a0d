#include "benchmarks/env_runner.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace unipoint {

std::string policy_spec_for_seed(const std::string& spec, int seed) {
  std::string out = spec;
  const std::string token = "{seed}";
  for (auto pos = out.find(token); pos != std::string::npos; pos = out.find(token, pos)) {
    out.replace(pos, token.size(), std::to_string(seed));
  }
  return out;
}

// Every random stream of an episode derives from its episode seed alone (which already folds in
// the run seed and the episode's coordinates): the worker that happens to run it must not matter.
EnvEpisodeRunner::EnvEpisodeRunner(std::shared_ptr<const EnvRunnerShared> shared, int /*worker*/)
    : shared_(std::move(shared)), env_(shared_->robot, shared_->env, 0, 0) {}

Policy& EnvEpisodeRunner::policy_for(const std::string& method, int seed) {
  auto& slot = policies_[{method, seed}];
  if (!slot) {
    const auto it = shared_->method_specs.find(method);
    if (it == shared_->method_specs.end()) {
      throw std::runtime_error("method '" + method + "' has no policy spec");
    }
    // built-in names open fresh networks whose initial weights follow the training seed; their
    // initialization draws from libtorch's one global generator, so workers open one at a time
    static std::mutex open_mutex;
    std::lock_guard<std::mutex> lock(open_mutex);
    slot = open_policy(policy_spec_for_seed(it->second, seed), static_cast<std::uint64_t>(seed) + 1);
  }
  return *slot;
}

EpisodeRecord EnvEpisodeRunner::run_observed(const EpisodeSpec& spec,
                                            const EpisodeObserver& observer) {
  const EpisodeKey& k = spec.key;
  Policy& policy = policy_for(k.method, k.seed);
  const TerrainTile& tile = shared_->tile_for(k);
  const auto cond = shared_->conditions.find(k.condition);
  env_.set_degradation(cond != shared_->conditions.end() && cond->second.degradation_set
                           ? cond->second.degradation
                           : shared_->env.sensors.degradation);
  const PolicyInputs inputs = policy.inputs();
  // a policy that reads no tokens (blind, height sampling, the depth CNN) does not pay for the
  // LiDAR's sweep and the cloud, nor one that reads no images for them; its episode is the same
  // either way (engine/sensor_rig.h)
  env_.set_sensor_outputs(shared_->points_for_every_policy ||
                              (inputs.fields & field_bit(ObsField::kTokens)) != 0,
                          (inputs.fields & field_bit(ObsField::kDepth)) != 0);
  env_.reset(tile, spec.episode_seed, Eigen::Vector3d(spec.command_vx_mps, 0.0, 0.0));
  const int env_id = 0;
  policy.reset(std::span<const int>(&env_id, 1));

  obs_.allocate(1, inputs.fields, inputs.num_tokens);
  EpisodeRecord rec;
  rec.key = k;
  Termination end = Termination::kNone;
  Eigen::VectorXd action(kNumActions);
  const double direction = spec.command_vx_mps < 0 ? -1.0 : 1.0;
  double max_progress_m = 0.0;  // the spawn is progress 0
  while (end == Termination::kNone) {
    env_.write_observation(inputs.fields, 0, &obs_);
    const PolicyResult pr = policy.act_mean(obs_, &actions_);
    if (!pr.ok()) {
      rec.outcome = EpisodeEnd::kPolicyFault;
      rec.note = pr.message;
      break;
    }
    if (observer) observer({env_, obs_, policy, false});
    for (int i = 0; i < kNumActions; ++i) action(i) = actions_.actions.data[static_cast<std::size_t>(i)];
    end = env_.step(action).termination;
    max_progress_m = std::max(max_progress_m, env_.progress_m() * direction);
  }
  if (observer) observer({env_, obs_, policy, true});
  switch (end) {
    case Termination::kGoal: rec.outcome = EpisodeEnd::kSuccess; break;
    case Termination::kFall:
    case Termination::kIllegalContact: rec.outcome = EpisodeEnd::kFall; break;
    case Termination::kTimeout: rec.outcome = EpisodeEnd::kTimeout; break;
    case Termination::kSimFault:
      rec.outcome = EpisodeEnd::kSimFault;
      rec.note = "non-finite state or energy blow-up";
      break;
    case Termination::kNone: break;  // policy fault, set above
  }
  const EpisodeStats& s = env_.stats();
  rec.distance_m = env_.progress_m() * direction;
  rec.max_progress_m = max_progress_m;
  rec.duration_s = env_.state().time_s;
  rec.mean_velocity_error_mps = s.steps ? s.velocity_error_sum / s.steps : 0.0;
  rec.illegal_contact_ratio = s.steps ? static_cast<double>(s.illegal_contact_steps) / s.steps : 0.0;
  return rec;
}

const TerrainTile& EnvRunnerShared::tile_for(const EpisodeKey& key) const {
  if (key.level == -1) {
    const auto it = settings.find(key.terrain);
    if (it == settings.end()) {
      throw std::runtime_error("episode on '" + key.terrain +
                               "' at level -1: not an exact setting of this protocol");
    }
    return it->second;
  }
  return grid->tile(parse_terrain_type(key.terrain), key.level);
}

TerrainTile make_setting_terrain_tile(const ExactSetting& setting, std::uint64_t seed) {
  return make_terrain_tile(make_setting_tile(setting, seed), setting.name);
}

std::shared_ptr<const EnvRunnerShared> make_env_runner_shared(const Protocol& protocol,
                                                              const EnvConfig& env,
                                                              bool points_for_every_policy) {
  auto shared = std::make_shared<EnvRunnerShared>();
  shared->env = env;
  shared->points_for_every_policy = points_for_every_policy;
  shared->env.end_at_goal = true;
  shared->run_seed = protocol.run_seed;
  for (const EvalCondition& c : protocol.conditions) shared->conditions[c.name] = c;
  const ObsFieldMask sensor_fields = field_bit(ObsField::kTokens) | field_bit(ObsField::kDepth);
  for (const MethodSpec& m : protocol.methods) {
    shared->method_specs[m.name] = m.spec;
    // open once per seed now: a missing file or an unknown name fails before any episode
    for (int seed = 0; seed < protocol.training_seeds; ++seed) {
      try {
        const auto policy =
            open_policy(policy_spec_for_seed(m.spec, seed), static_cast<std::uint64_t>(seed) + 1);
        // the sensors run only when some method reads what they make
        if (policy->inputs().fields & sensor_fields) shared->env.simulate_sensors = true;
      } catch (const std::exception& e) {
        throw std::runtime_error("method '" + m.name + "' (seed " + std::to_string(seed) +
                                 "): " + e.what());
      }
    }
  }
  const std::filesystem::path robot_yaml =
      env.robot_yaml.empty() ? default_robot_yaml() : env.robot_yaml;
  shared->robot = std::make_shared<const RobotAsset>(load_robot(robot_yaml));
  TerrainGridOptions go;
  go.seed = protocol.run_seed;
  shared->grid = std::make_shared<const TerrainGrid>(go);
  for (const ExactSetting& s : protocol.settings) {
    shared->settings.emplace(s.name, make_setting_terrain_tile(s, protocol.run_seed));
  }
  return shared;
}

}  // namespace unipoint
