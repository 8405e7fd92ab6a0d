#include "engine/vec_env.h"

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
}

void VecEnv::reset_all() { restart_all(); }

void VecEnv::restart_all() {
  pool_.parallel_for(envs_.size(), [&](std::size_t i) { start_episode(i); });
}

VecEnv::ResumeState VecEnv::resume_state() const {
  ResumeState s;
  s.next_episode = episode_;
  for (int i = 0; i < num_envs(); ++i) s.level.push_back(curriculum_.level(i));
  return s;
}

void VecEnv::restore_and_restart(const ResumeState& state) {
  if (state.next_episode.size() != envs_.size() || state.level.size() != envs_.size()) {
    throw std::invalid_argument("VecEnv::restore_and_restart: state holds " +
                                std::to_string(state.next_episode.size()) + " environments, this VecEnv " +
                                std::to_string(envs_.size()));
  }
  episode_ = state.next_episode;
  for (int i = 0; i < num_envs(); ++i) curriculum_.set_level(i, state.level[static_cast<std::size_t>(i)]);
  restart_all();
}

const VecStepResult& VecEnv::step(const std::vector<float>& actions) {
  const std::size_t n = envs_.size();
  if (actions.size() != n * kNumActions) {
    throw std::invalid_argument("VecEnv::step: expected " + std::to_string(n * kNumActions) +
                                " actions, got " + std::to_string(actions.size()));
  }
  pool_.parallel_for(n, [&](std::size_t i) {
    Eigen::VectorXd a(kNumActions);
    for (int k = 0; k < kNumActions; ++k) a(k) = actions[i * kNumActions + static_cast<std::size_t>(k)];
    const StepResult r = envs_[i]->step(a);
    result_.reward[i] = static_cast<float>(r.reward.total);
    result_.reward_terms[i] = r.reward.weighted;
    result_.termination[i] = r.termination;
    result_.done[i] = r.done();
    result_.timeout[i] = r.termination == Termination::kTimeout;
    if (!r.done()) return;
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
  });
  return result_;
}

void VecEnv::write_observations(Observation* obs) {
  obs->allocate(num_envs(), config_.fields);
  pool_.parallel_for(envs_.size(), [&](std::size_t i) {
    envs_[i]->write_observation(config_.fields, static_cast<int>(i), obs);
  });
}

}  // namespace unipoint
