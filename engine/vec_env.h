#pragma once
// N environments stepped together over a thread pool: batched actions in, batched observations,
// rewards and dones out, automatic reset of finished environments, and the paper's terrain
// curriculum across them. Environment i walks terrain type i mod 8 (the curriculum's columns) and
// its k-th episode draws every random number from streams keyed (run seed, i, k), so results are
// identical for any thread count. i is the global index first_env + local index: a VecEnv can be
// one MPI rank's slice of a run's environments, and then its environments are exactly the ones
// a single VecEnv over all of them would step (same seeds, types, initial levels).

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/thread_pool.h"
#include "engine/env.h"
#include "terrains/curriculum.h"
#include "terrains/terrain_grid.h"

namespace unipoint {

struct VecEnvConfig {
  int num_envs = 16;
  int threads = 1;
  std::uint64_t run_seed = 0;
  // Global index of environment 0 (one rank's slice of a larger set: rank r of R ranks with n
  // environments each holds first_env = r * n); 0 for a whole set.
  int first_env = 0;
  EnvConfig env;
  CurriculumConfig curriculum;
  ObsFieldMask fields = 0;  // what write_observations fills (the policy's and critic's inputs)
};

// What happened to each environment in one step.
struct VecStepResult {
  std::vector<float> reward;                   // (N) total reward of the step
  std::vector<std::uint8_t> done;              // (N) episode ended (and the env was reset)
  std::vector<std::uint8_t> timeout;           // (N) ended by the time limit (for bootstrapping)
  std::vector<Termination> termination;        // (N)
  std::vector<std::array<double, kNumRewardTerms>> reward_terms;  // (N) weighted, per term
};

class VecEnv {
 public:
  VecEnv(std::shared_ptr<const RobotAsset> robot, std::shared_ptr<const TerrainGrid> grid,
         const VecEnvConfig& config);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  // Starts episode 0 of every environment.
  void reset_all();
  // actions: N x 23 floats, row-major. Finished environments are reset before returning, so the
  // next observation of a done environment is the first of its new episode.
  const VecStepResult& step(const std::vector<float>& actions);
  // Fills `obs` (allocated here for N environments and config.fields).
  void write_observations(Observation* obs);

  // What a checkpoint needs to continue exactly where the run is, mid-episode: each environment's
  // running episode (its index, its level, and the actions it has taken since it started) and a
  // fingerprint of where that left it. An episode is a deterministic function of its index, its
  // tile and its actions (every draw comes from the (run seed, env, episode) streams, the Bullet
  // world is rebuilt at each reset, observations are read without side effects), so replaying
  // the actions rebuilds the state exactly, and no Bullet state needs saving. Checkpoints then
  // end no episode (until session 11 they restarted all, cutting every training episode short).
  struct ResumeState {
    std::vector<std::uint64_t> running_episode;
    std::vector<int> level;
    std::vector<std::vector<float>> actions;  // per environment: steps x kNumActions, row-major
    // per environment: sim time (s) and base position x, y, z (m, world) after those actions
    std::vector<std::array<double, 4>> fingerprint;
  };
  ResumeState resume_state() const;
  // Restarts each environment's running episode of `state` and replays its actions (sizes must
  // match num_envs; an environment with no actions starts its episode afresh, with no
  // fingerprint to compare). Returns how many environments the replay did not bring to their
  // fingerprint (0 when the build and machine compute as the checkpoint's did); those go on from
  // where the replay left them.
  int restore(const ResumeState& state);

  const Env& env(int i) const { return *envs_.at(static_cast<std::size_t>(i)); }
  const TerrainCurriculum& curriculum() const { return curriculum_; }
  std::uint64_t episodes_started(int i) const { return episode_.at(static_cast<std::size_t>(i)); }
  // Episode sums of the most recently finished episode of environment i (empty until one ends).
  const EpisodeStats& last_episode(int i) const { return last_stats_.at(static_cast<std::size_t>(i)); }

 private:
  void start_episode(std::size_t i);
  // Steps environment i (actions: kNumActions floats); a finished episode updates the curriculum
  // and the next one starts. Returns whether the episode ended.
  bool step_env(std::size_t i, const float* action);
  std::array<double, 4> fingerprint(std::size_t i) const;

  VecEnvConfig config_;
  std::shared_ptr<const RobotAsset> robot_;
  std::shared_ptr<const TerrainGrid> grid_;
  ThreadPool pool_;
  std::vector<std::unique_ptr<Env>> envs_;
  std::vector<std::uint64_t> episode_;  // per environment: the index of its next episode
  std::vector<std::vector<float>> actions_since_start_;  // of the running episode, for resume_state
  std::vector<EpisodeStats> last_stats_;
  TerrainCurriculum curriculum_;
  VecStepResult result_;
};

}  // namespace unipoint
