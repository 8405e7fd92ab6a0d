#pragma once
// What the PPO trainer's rollout loop needs from a batch of environments, and nothing more: the
// humanoid VecEnv is one implementation (policies/humanoid_rollout_env.h), a test's small control
// task is another (tests/policies/point_mass_env.h), so the real PPO code can be checked on a task
// it must learn in seconds. Torch-free.
//
// The contract is VecEnv's: step() resets a finished environment before returning, so the next
// observation of a done environment is the first of its new episode; every random draw comes from
// streams keyed by (run seed, env, episode), so resume_state() (each running episode's index and the
// actions taken in it) is all an exact --resume needs: restore() replays those actions.

#include <stdexcept>
#include <vector>

#include "engine/observation.h"
#include "engine/observation_mirror.h"
#include "engine/vec_env.h"
#include "terrains/curriculum.h"

namespace unipoint {

class RolloutEnv {
 public:
  virtual ~RolloutEnv() = default;

  virtual int num_envs() const = 0;
  // Seconds of one step (episode lengths in the log are steps times this).
  virtual double control_dt_s() const = 0;
  // Starts episode 0 of every environment.
  virtual void reset_all() = 0;
  // actions: num_envs x kNumActions floats, row-major.
  virtual const VecStepResult& step(const std::vector<float>& actions) = 0;
  // Fills `obs` (allocated by the implementation for num_envs and the fields it was built for).
  virtual void write_observations(Observation* obs) = 0;
  // The running episodes, to be continued by restore() (VecEnv::ResumeState).
  virtual VecEnv::ResumeState resume_state() const = 0;
  // Restarts the running episodes of `state` and replays their actions; returns how many
  // environments did not reach their fingerprint (VecEnv::restore).
  virtual int restore(const VecEnv::ResumeState& state) = 0;

  // Whether environment i's current episode has a forward (+x) command: success is counted only
  // for those (the humanoid's tracks are laid out along +x). Read before step().
  virtual bool forward_command(int i) const = 0;
  // Episode sums of environment i's most recently finished episode (reward_total, steps and
  // crossed_goal are what the trainer reads).
  virtual const EpisodeStats& last_episode(int i) const = 0;
  // Terrain type and level per environment (a task without terrains keeps every level at 0).
  virtual const TerrainCurriculum& curriculum() const = 0;
  // The task's left-right mirror of observations (with `num_tokens` tokens) and actions, for the
  // symmetry loss (ppo.symmetry_loss_weight). A task without one, or whose robot is not
  // symmetric, throws std::runtime_error saying why.
  virtual ObservationMirror mirror(int num_tokens) const {
    (void)num_tokens;
    throw std::runtime_error("this task has no left-right mirror, so ppo.symmetry_loss_weight must be 0");
  }
};

}  // namespace unipoint
