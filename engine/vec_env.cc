#include "engine/vec_env.h"

#include <algorithm>
#include <stdexcept>

namespace unipoint {
namespace {

TerrainCurriculum make_curriculum(const VecEnvConfig& c) {
  auto rng = make_stream(c.run_seed, 0, 0, StreamPurpose::kTerrain);
  return TerrainCurriculum(c.num_envs, c.curriculum, rng, c.first_env);
}

}  // namespace

VecEnv::VecEnv(std::shared_ptr<const RobotAsset> robot, std::shared_ptr<const TerrainGrid> grid,
               const VecEnvConfig& config)
    : config_(config),
      robot_(std::move(robot)),
      grid_(std::move(grid)),
      pool_(config.threads),
      curriculum_(make_curriculum(config)) {
  if (config.num_envs < 1) throw std::invalid_argument("VecEnv: num_envs must be >= 1");
  if (config.first_env < 0) throw std::invalid_argument("VecEnv: first_env must be >= 0");
  for (int i = 0; i < config.num_envs; ++i) {
    envs_.push_back(std::make_unique<Env>(robot_, config.env, config.run_seed, config.first_env + i));
  }
  episode_.assign(envs_.size(), 0);
  actions_since_start_.assign(envs_.size(), {});
  last_stats_.assign(envs_.size(), EpisodeStats{});
  const std::size_t n = envs_.size();
  result_.reward.assign(n, 0.0f);
  result_.done.assign(n, 0);
  result_.timeout.assign(n, 0);
  result_.termination.assign(n, Termination::kNone);
  result_.reward_terms.assign(n, {});
}

void VecEnv::start_episode(std::size_t i) {
  const int env = static_cast<int>(i);
  const TerrainTile& tile = grid_->tile(curriculum_.type(env), curriculum_.level(env));
  envs_[i]->reset(tile, episode_[i]);
  ++episode_[i];
  actions_since_start_[i].clear();
}

void VecEnv::reset_all() {
  pool_.parallel_for(envs_.size(), [&](std::size_t i) { start_episode(i); });
}

std::array<double, 4> VecEnv::fingerprint(std::size_t i) const {
  const RobotState& s = envs_[i]->state();
  const Eigen::Vector3d p = s.X_WB.translation();
  return {s.time_s, p.x(), p.y(), p.z()};
}

VecEnv::ResumeState VecEnv::resume_state() const {
  ResumeState s;
  for (std::size_t i = 0; i < envs_.size(); ++i) {
    if (episode_[i] == 0) throw std::logic_error("VecEnv::resume_state: reset_all() was never called");
    s.running_episode.push_back(episode_[i] - 1);
    s.level.push_back(curriculum_.level(static_cast<int>(i)));
    s.actions.push_back(actions_since_start_[i]);
    s.fingerprint.push_back(fingerprint(i));
  }
  return s;
}

int VecEnv::restore(const ResumeState& state) {
  const std::size_t n = envs_.size();
  if (state.running_episode.size() != n || state.level.size() != n || state.actions.size() != n ||
      state.fingerprint.size() != n) {
    throw std::invalid_argument("VecEnv::restore: state holds " + std::to_string(state.running_episode.size()) +
                                " environments, this VecEnv " + std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (state.actions[i].size() % kNumActions != 0)
      throw std::invalid_argument("VecEnv::restore: environment " + std::to_string(i) + " holds " +
                                  std::to_string(state.actions[i].size()) + " action values, not a multiple of " +
                                  std::to_string(kNumActions));
    curriculum_.set_level(static_cast<int>(i), state.level[i]);
  }
  std::vector<std::uint8_t> diverged(n, 0);
  pool_.parallel_for(n, [&](std::size_t i) {
    episode_[i] = state.running_episode[i];
    start_episode(i);
    const std::vector<float>& a = state.actions[i];
    for (std::size_t k = 0; k < a.size(); k += kNumActions) {
      if (step_env(i, a.data() + k)) {  // the checkpointed episode was still running
        diverged[i] = 1;
        return;
      }
    }
    if (!a.empty() && fingerprint(i) != state.fingerprint[i]) diverged[i] = 1;
  });
  return static_cast<int>(std::count(diverged.begin(), diverged.end(), std::uint8_t{1}));
}

bool VecEnv::step_env(std::size_t i, const float* action) {
  actions_since_start_[i].insert(actions_since_start_[i].end(), action, action + kNumActions);
  Eigen::VectorXd a(kNumActions);
  for (int k = 0; k < kNumActions; ++k) a(k) = action[k];
  const StepResult r = envs_[i]->step(a);
  result_.reward[i] = static_cast<float>(r.reward.total);
  result_.reward_terms[i] = r.reward.weighted;
  result_.termination[i] = r.termination;
  result_.done[i] = r.done();
  result_.timeout[i] = r.termination == Termination::kTimeout;
  if (!r.done()) return false;
  // the curriculum, from this environment's own stream: independent of the other envs' timing
  const Env& e = *envs_[i];
  last_stats_[i] = e.stats();
  EpisodeOutcome out;
  out.final_x_m = e.state().X_WB.translation().x();
  out.midpoint_x_m = e.terrain().meta.midpoint_x();
  out.distance_m = (e.state().X_WB.translation().head<2>() -
                    Eigen::Vector2d(e.terrain().meta.start.x, e.terrain().meta.start.y)).norm();
  out.commanded_distance_m = e.command().head<2>().norm() * e.state().time_s;
  auto rng = make_stream(config_.run_seed, static_cast<std::uint64_t>(config_.first_env) + i,
                         episode_[i], StreamPurpose::kTerrain);
  curriculum_.update(static_cast<int>(i), out, rng);
  start_episode(i);
  return true;
}

const VecStepResult& VecEnv::step(const std::vector<float>& actions) {
  const std::size_t n = envs_.size();
  if (actions.size() != n * kNumActions) {
    throw std::invalid_argument("VecEnv::step: expected " + std::to_string(n * kNumActions) +
                                " actions, got " + std::to_string(actions.size()));
  }
  pool_.parallel_for(n, [&](std::size_t i) { step_env(i, actions.data() + i * kNumActions); });
  return result_;
}

void VecEnv::write_observations(Observation* obs) {
  obs->allocate(num_envs(), config_.fields);
  pool_.parallel_for(envs_.size(), [&](std::size_t i) {
    envs_[i]->write_observation(config_.fields, static_cast<int>(i), obs);
  });
}

}  // namespace unipoint
