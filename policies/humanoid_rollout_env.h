#pragma once
// The humanoid's VecEnv as the trainer's RolloutEnv (policies/rollout_env.h): owns the robot
// asset and the terrain grid the environments share, and forwards every call unchanged.

#include <cstdint>
#include <memory>

#include "engine/vec_env.h"
#include "policies/rollout_env.h"
#include "robots/sagittal_mirror.h"

namespace unipoint {

class HumanoidRolloutEnv final : public RolloutEnv {
 public:
  // Loads config.env.robot_yaml (the DR02 model when empty) and builds the terrain grid from
  // `grid_seed` (the run seed: every MPI rank walks the same grid with its own slice of the run's
  // environments, config.first_env on).
  HumanoidRolloutEnv(const VecEnvConfig& config, std::uint64_t grid_seed);

  int num_envs() const override { return venv_->num_envs(); }
  double control_dt_s() const override { return control_dt_s_; }
  void reset_all() override { venv_->reset_all(); }
  const VecStepResult& step(const std::vector<float>& actions) override { return venv_->step(actions); }
  void write_observations(Observation* obs) override { venv_->write_observations(obs); }
  VecEnv::ResumeState resume_state() const override { return venv_->resume_state(); }
  int restore(const VecEnv::ResumeState& state) override { return venv_->restore(state); }
  bool forward_command(int i) const override { return venv_->env(i).command().x() > 0; }
  const EpisodeStats& last_episode(int i) const override { return venv_->last_episode(i); }
  const TerrainCurriculum& curriculum() const override { return venv_->curriculum(); }
  // The robot's sagittal mirror (robots/sagittal_mirror.h, engine/observation_mirror.h).
  ObservationMirror mirror(int num_tokens) const override {
    return ObservationMirror(sagittal_mirror(*robot_), num_tokens);
  }

 private:
  std::shared_ptr<const RobotAsset> robot_;
  std::shared_ptr<const TerrainGrid> grid_;
  std::unique_ptr<VecEnv> venv_;
  double control_dt_s_ = 0;
};

}  // namespace unipoint
