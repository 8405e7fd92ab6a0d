#include "engine/vec_env.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace unipoint {
namespace {

struct Rollout {
  std::vector<float> rewards;
  std::vector<std::uint8_t> dones;
  std::vector<float> last_obs;
  std::vector<int> levels;
};

Rollout roll(int threads, int steps) {
  static const auto robot = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  static const auto grid = std::make_shared<const TerrainGrid>(TerrainGridOptions{});
  VecEnvConfig cfg;
  cfg.num_envs = 4;
  cfg.threads = threads;
  cfg.run_seed = 42;
  cfg.fields = field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kCommand) |
               field_bit(ObsField::kPrivileged) | field_bit(ObsField::kHeightMap);
  cfg.curriculum.max_initial_level = 3;
  VecEnv venv(robot, grid, cfg);
  venv.reset_all();
  auto rng = make_stream(9, 0, 0, StreamPurpose::kGeneric);
  Rollout out;
  std::vector<float> actions(4 * kNumActions);
  Observation obs;
  for (int s = 0; s < steps; ++s) {
    for (float& a : actions) a = static_cast<float>(normal(rng, 0.0, 1.0));
    const VecStepResult& r = venv.step(actions);
    out.rewards.insert(out.rewards.end(), r.reward.begin(), r.reward.end());
    out.dones.insert(out.dones.end(), r.done.begin(), r.done.end());
  }
  venv.write_observations(&obs);
  out.last_obs = obs.proprio_history.data;
  out.last_obs.insert(out.last_obs.end(), obs.privileged.data.begin(), obs.privileged.data.end());
  for (int i = 0; i < 4; ++i) out.levels.push_back(venv.curriculum().level(i));
  return out;
}

TEST(VecEnv, OneAndTwoThreadsGiveIdenticalRollouts) {
  // random actions make the robots fall: episodes end and auto-reset inside the window
  const Rollout a = roll(1, 120), b = roll(2, 120);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.dones, b.dones);
  EXPECT_EQ(a.last_obs, b.last_obs);
  EXPECT_EQ(a.levels, b.levels);
  int dones = 0;
  for (auto d : a.dones) dones += d;
  EXPECT_GT(dones, 0) << "the test must cover automatic resets";
}

// The DR02 model and the default terrain grid, loaded once for the tests that share them.
std::shared_ptr<const RobotAsset> shared_robot() {
  static const auto robot = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  return robot;
}
std::shared_ptr<const TerrainGrid> shared_grid() {
  static const auto grid = std::make_shared<const TerrainGrid>(TerrainGridOptions{});
  return grid;
}

// 4 environments of run seed 42 writing proprioception, command and the privileged vector.
VecEnvConfig four_envs_proprio() {
  VecEnvConfig cfg;
  cfg.num_envs = 4;
  cfg.run_seed = 42;
  cfg.fields = field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kCommand) |
               field_bit(ObsField::kPrivileged);
  return cfg;
}

// A VecEnv over environments [2, 4) of a run (first_env = 2: one MPI rank's share) steps
// exactly what environments 2 and 3 of the whole run's VecEnv step, given the same actions.
TEST(VecEnv, ASliceStepsThoseEnvironmentsOfTheWholeRun) {
  const auto robot = shared_robot();
  const auto grid = shared_grid();
  VecEnvConfig cfg = four_envs_proprio();
  cfg.curriculum.max_initial_level = 3;
  VecEnv whole(robot, grid, cfg);
  cfg.num_envs = 2;
  cfg.first_env = 2;
  VecEnv slice(robot, grid, cfg);
  whole.reset_all();
  slice.reset_all();
  auto rng = make_stream(9, 0, 0, StreamPurpose::kGeneric);
  std::vector<float> actions(4 * kNumActions);
  int dones = 0;
  for (int s = 0; s < 120; ++s) {
    for (float& a : actions) a = static_cast<float>(normal(rng, 0.0, 1.0));
    const std::vector<float> mine(actions.begin() + 2 * kNumActions, actions.end());
    const VecStepResult& w = whole.step(actions);
    const VecStepResult& r = slice.step(mine);
    for (std::size_t i = 0; i < 2; ++i) {
      ASSERT_EQ(r.reward[i], w.reward[i + 2]) << "step " << s << ", env " << i + 2;
      ASSERT_EQ(r.done[i], w.done[i + 2]) << "step " << s << ", env " << i + 2;
      dones += r.done[i];
    }
  }
  Observation ow, os;
  whole.write_observations(&ow);
  slice.write_observations(&os);
  const std::size_t row = ow.privileged.data.size() / 4;
  EXPECT_TRUE(std::equal(os.privileged.data.begin(), os.privileged.data.end(),
                         ow.privileged.data.begin() + 2 * static_cast<std::ptrdiff_t>(row)));
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(slice.curriculum().type(i), whole.curriculum().type(i + 2));
    EXPECT_EQ(slice.curriculum().level(i), whole.curriculum().level(i + 2));
    EXPECT_EQ(slice.episodes_started(i), whole.episodes_started(i + 2));
  }
  EXPECT_GT(dones, 0) << "the test must cover automatic resets (and curriculum updates)";
}

TEST(VecEnv, EnvironmentsWalkTheirTerrainColumnAndResetOnDone) {
  static const auto robot = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  static const auto grid = std::make_shared<const TerrainGrid>(TerrainGridOptions{});
  VecEnvConfig cfg;
  cfg.num_envs = 9;
  VecEnv venv(robot, grid, cfg);
  venv.reset_all();
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(venv.env(i).terrain().meta.terrain_flag, i % 8);
    EXPECT_EQ(venv.episodes_started(i), 1u);
  }
  // a deep squat: every environment falls, is reset, and starts episode 2
  std::vector<float> squat(9 * kNumActions, 0.0f);
  for (int i = 0; i < 9; ++i) {
    squat[static_cast<std::size_t>(i * kNumActions + 3)] = 10.0f;
    squat[static_cast<std::size_t>(i * kNumActions + 9)] = 10.0f;
  }
  std::vector<int> done_count(9, 0);
  for (int s = 0; s < 100; ++s) {
    const VecStepResult& r = venv.step(squat);
    for (int i = 0; i < 9; ++i) done_count[static_cast<std::size_t>(i)] += r.done[static_cast<std::size_t>(i)];
  }
  for (int i = 0; i < 9; ++i) {
    EXPECT_GE(done_count[static_cast<std::size_t>(i)], 1) << "env " << i;
    EXPECT_EQ(venv.episodes_started(i), 1u + static_cast<std::uint64_t>(done_count[static_cast<std::size_t>(i)]));
    EXPECT_GT(venv.last_episode(i).steps, 0);
  }
}

// A checkpoint's ResumeState, restored into a fresh VecEnv, continues every running episode
// exactly: the replayed environments step the same rewards, dones and observations as the ones
// that never stopped (with the sensors on, whose lag and sweep buffers are part of the state),
// and a state whose actions were altered is reported as not replaying to its fingerprint.
void expect_restore_continues_exactly(bool sensors) {
  const auto robot = shared_robot();
  const auto grid = shared_grid();
  VecEnvConfig cfg = four_envs_proprio();
  if (sensors) {
    cfg.env.simulate_sensors = true;
    cfg.fields |= field_bit(ObsField::kTokens) | field_bit(ObsField::kTokenMask);
  }
  cfg.curriculum.max_initial_level = 3;
  VecEnv original(robot, grid, cfg);
  original.reset_all();
  auto rng = make_stream(9, 0, 0, StreamPurpose::kGeneric);
  std::vector<float> actions(4 * kNumActions);
  auto draw = [&] {
    for (float& a : actions) a = static_cast<float>(normal(rng, 0.0, 0.5));
  };
  int dones_before = 0;
  for (int s = 0; s < 70; ++s) {
    draw();
    const VecStepResult& r = original.step(actions);
    for (auto d : r.done) dones_before += d;
  }
  const VecEnv::ResumeState state = original.resume_state();
  std::size_t replayed_steps = 0;
  for (const auto& a : state.actions) replayed_steps += a.size() / kNumActions;
  // some environments fell and started a second episode: their running episode is not episode 0
  EXPECT_GT(dones_before, 0);
  EXPECT_GT(replayed_steps, 0u);

  VecEnv resumed(robot, grid, cfg);
  EXPECT_EQ(resumed.restore(state), 0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(resumed.episodes_started(i), original.episodes_started(i)) << "env " << i;
    EXPECT_EQ(resumed.curriculum().level(i), original.curriculum().level(i)) << "env " << i;
  }
  Observation oa, ob;
  for (int s = 0; s < 60; ++s) {
    original.write_observations(&oa);
    resumed.write_observations(&ob);
    ASSERT_EQ(oa.proprio_history.data, ob.proprio_history.data) << "step " << s;
    ASSERT_EQ(oa.privileged.data, ob.privileged.data) << "step " << s;
    if (sensors) {
      ASSERT_EQ(oa.tokens.data, ob.tokens.data) << "step " << s;
    }
    draw();
    const VecStepResult ra = original.step(actions);
    const VecStepResult& rb = resumed.step(actions);
    ASSERT_EQ(ra.reward, rb.reward) << "step " << s;
    ASSERT_EQ(ra.done, rb.done) << "step " << s;
  }
  for (int i = 0; i < 4; ++i) EXPECT_EQ(resumed.curriculum().level(i), original.curriculum().level(i));

  // one altered action value: that environment's replay ends elsewhere
  VecEnv::ResumeState altered = state;
  std::size_t longest = 0;
  for (std::size_t i = 1; i < 4; ++i)
    if (altered.actions[i].size() > altered.actions[longest].size()) longest = i;
  altered.actions[longest][0] += 0.5f;
  VecEnv tampered(robot, grid, cfg);
  EXPECT_EQ(tampered.restore(altered), 1);
  altered.actions.pop_back();
  EXPECT_THROW(tampered.restore(altered), std::invalid_argument);
}

TEST(VecEnv, ARestoredStateContinuesTheRunningEpisodesExactly) { expect_restore_continues_exactly(false); }
TEST(VecEnv, ARestoredStateContinuesTheRunningEpisodesExactlyWithSensors) {
  expect_restore_continues_exactly(true);
}

}  // namespace
}  // namespace unipoint
