#pragma once
// A 1-D point mass that has to reach a target, as a RolloutEnv (policies/rollout_env.h): a control
// task small enough that the real PPO trainer must learn it in seconds, so a broken update shows
// as a task not learned. Test-only, torch-free.
//
// State: position x and velocity v (m, m/s) of a 1 kg mass, target g (m); x and g start uniform
// in [-1, 1] m, v at 0. The first action component, clipped to [-1, 1], is the force in units of
// max_force_n; a linear drag (drag_per_s) keeps speeds bounded. The reward of a step is
// -|x - g| dt (m s), so an episode's return is minus the integral of the distance to the target;
// an episode ends by time-out only. The observation is (x, v, g) in the first three entries of
// each environment's proprio history, every other entry 0. Its mirror is x -> -x.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/random_stream.h"
#include "policies/rollout_env.h"

namespace unipoint {

struct PointMassConfig {
  int num_envs = 32;
  std::uint64_t seed = 1;
  ObsFieldMask fields = 0;        // what write_observations allocates (the trainer's fields)
  // 0.1 s steps: with 0.05 s (40 steps, 16 environments) 30 PPO iterations left the mean action
  // 0.25 m from the target on average, against 0.02 m with these settings and 32 environments
  double dt_s = 0.1;
  int episode_steps = 20;         // 2 s
  double max_force_n = 4.0;       // on 1 kg
  double drag_per_s = 2.0;        // dv/dt = F - drag v
  double start_range_m = 1.0;     // x and g uniform in [-range, range]
  // x and g uniform in [0, range] and swapped so that g >= x: every target lies to the right, and
  // the task's mirror (a target to the left) is never seen
  bool positive_half = false;
  double reached_m = 0.1;         // an episode ending this close counts as crossed_goal
};

class PointMassEnv final : public RolloutEnv {
 public:
  explicit PointMassEnv(const PointMassConfig& c)
      : c_(c), curriculum_(make_curriculum(c)) {
    if (c.num_envs < 1) throw std::invalid_argument("PointMassEnv: num_envs must be >= 1");
    const auto n = static_cast<std::size_t>(c.num_envs);
    x_.assign(n, 0.0);
    v_.assign(n, 0.0);
    goal_.assign(n, 0.0);
    steps_.assign(n, 0);
    return_.assign(n, 0.0);
    episode_.assign(n, 0);
    actions_.assign(n, {});
    last_.assign(n, EpisodeStats{});
    last_distance_m_.assign(n, 0.0);
    result_.reward.assign(n, 0.0f);
    result_.done.assign(n, 0);
    result_.timeout.assign(n, 0);
    result_.termination.assign(n, Termination::kNone);
    result_.reward_terms.assign(n, {});
  }

  int num_envs() const override { return c_.num_envs; }
  double control_dt_s() const override { return c_.dt_s; }
  void reset_all() override {
    for (std::size_t i = 0; i < x_.size(); ++i) start_episode(i);
  }

  const VecStepResult& step(const std::vector<float>& actions) override {
    const auto n = static_cast<std::size_t>(c_.num_envs);
    if (actions.size() != n * kNumActions)
      throw std::invalid_argument("PointMassEnv::step: expected " + std::to_string(n * kNumActions) +
                                  " actions, got " + std::to_string(actions.size()));
    for (std::size_t i = 0; i < n; ++i) step_env(i, actions.data() + i * kNumActions);
    return result_;
  }

  void write_observations(Observation* obs) override {
    obs->allocate(c_.num_envs, c_.fields);
    const std::size_t row = static_cast<std::size_t>(kProprioHistory) * kProprioDim;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      float* p = obs->proprio_history.data.data() + i * row;
      p[0] = static_cast<float>(x_[i]);
      p[1] = static_cast<float>(v_[i]);
      p[2] = static_cast<float>(goal_[i]);
    }
  }

  // As VecEnv's: each running episode's index and actions, replayed by restore().
  VecEnv::ResumeState resume_state() const override {
    VecEnv::ResumeState s;
    for (std::size_t i = 0; i < episode_.size(); ++i) {
      s.running_episode.push_back(episode_[i] - 1);
      s.level.push_back(0);
      s.actions.push_back(actions_[i]);
      s.fingerprint.push_back(fingerprint(i));
    }
    return s;
  }
  int restore(const VecEnv::ResumeState& state) override {
    if (state.running_episode.size() != episode_.size() || state.actions.size() != episode_.size() ||
        state.fingerprint.size() != episode_.size())
      throw std::invalid_argument("PointMassEnv::restore: wrong environment count");
    int diverged = 0;
    for (std::size_t i = 0; i < episode_.size(); ++i) {
      episode_[i] = state.running_episode[i];
      start_episode(i);
      bool ended = false;
      for (std::size_t k = 0; k < state.actions[i].size() && !ended; k += kNumActions)
        ended = step_env(i, state.actions[i].data() + k);
      diverged += ended || (!state.actions[i].empty() && fingerprint(i) != state.fingerprint[i]);
    }
    return diverged;
  }

  bool forward_command(int) const override { return true; }  // every episode has a goal
  const EpisodeStats& last_episode(int i) const override {
    return last_.at(static_cast<std::size_t>(i));
  }
  const TerrainCurriculum& curriculum() const override { return curriculum_; }
  // The task is symmetric under x -> -x: position, velocity, target and force flip sign.
  ObservationMirror mirror(int num_tokens) const override {
    std::vector<SignedPermutation> fields(kNumObsFields);
    auto identity = [](std::int64_t n) {
      SignedPermutation p;
      for (std::int64_t k = 0; k < n; ++k) {
        p.source.push_back(k);
        p.sign.push_back(1.0f);
      }
      return p;
    };
    fields[static_cast<std::size_t>(ObsField::kProprioHistory)] = identity(kProprioHistory * kProprioDim);
    for (int k = 0; k < 3; ++k) fields[static_cast<std::size_t>(ObsField::kProprioHistory)].sign[static_cast<std::size_t>(k)] = -1.0f;
    fields[static_cast<std::size_t>(ObsField::kCommand)] = identity(3);
    fields[static_cast<std::size_t>(ObsField::kPrivileged)] = identity(kPrivilegedDim);
    SignedPermutation action = identity(kNumActions);
    action.sign[0] = -1.0f;
    return ObservationMirror(std::move(fields), std::move(action), num_tokens);
  }
  // |x - g| at the end of environment i's most recently finished episode.
  double last_final_distance_m(int i) const { return last_distance_m_.at(static_cast<std::size_t>(i)); }

 private:
  static TerrainCurriculum make_curriculum(const PointMassConfig& c) {
    RandomEngine rng = make_stream(c.seed, 0, 0, StreamPurpose::kTerrain);
    return TerrainCurriculum(c.num_envs, CurriculumConfig{}, rng);  // all at level 0, never moved
  }

  // One step of environment i (kNumActions floats); returns whether its episode ended (and the
  // next one started).
  bool step_env(std::size_t i, const float* action) {
    actions_[i].insert(actions_[i].end(), action, action + kNumActions);
    const double force_n = std::clamp(static_cast<double>(action[0]), -1.0, 1.0) * c_.max_force_n;
    // semi-implicit Euler
    v_[i] += (force_n - c_.drag_per_s * v_[i]) * c_.dt_s;
    x_[i] += v_[i] * c_.dt_s;
    const double reward = -std::abs(x_[i] - goal_[i]) * c_.dt_s;
    return_[i] += reward;
    ++steps_[i];
    result_.reward[i] = static_cast<float>(reward);
    const bool timeout = steps_[i] >= c_.episode_steps;
    result_.done[i] = timeout;
    result_.timeout[i] = timeout;
    result_.termination[i] = timeout ? Termination::kTimeout : Termination::kNone;
    if (!timeout) return false;
    last_[i] = EpisodeStats{};
    last_[i].steps = steps_[i];
    last_[i].reward_total = return_[i];
    last_distance_m_[i] = std::abs(x_[i] - goal_[i]);
    last_[i].crossed_goal = last_distance_m_[i] < c_.reached_m;
    start_episode(i);
    return true;
  }
  std::array<double, 4> fingerprint(std::size_t i) const {
    return {static_cast<double>(steps_[i]), x_[i], v_[i], goal_[i]};
  }

  // Episode k of environment i draws from the stream (seed, i, k), as VecEnv's do.
  void start_episode(std::size_t i) {
    RandomEngine rng = make_stream(c_.seed, i, episode_[i], StreamPurpose::kReset);
    const double lo = c_.positive_half ? 0.0 : -c_.start_range_m;
    x_[i] = uniform(rng, lo, c_.start_range_m);
    goal_[i] = uniform(rng, lo, c_.start_range_m);
    if (c_.positive_half && goal_[i] < x_[i]) std::swap(x_[i], goal_[i]);
    v_[i] = 0.0;
    steps_[i] = 0;
    return_[i] = 0.0;
    ++episode_[i];
    actions_[i].clear();
  }

  PointMassConfig c_;
  std::vector<double> x_, v_, goal_, return_;
  std::vector<int> steps_;
  std::vector<std::uint64_t> episode_;  // the index of each environment's next episode
  std::vector<std::vector<float>> actions_;  // of each running episode, for resume_state()
  std::vector<EpisodeStats> last_;
  std::vector<double> last_distance_m_;
  TerrainCurriculum curriculum_;
  VecStepResult result_;
};

}  // namespace unipoint
