#include "benchmarks/episode_video.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/atomic_file.h"

namespace unipoint {
namespace {

namespace fs = std::filesystem;

Protocol one_episode(const std::string& policy, std::uint64_t seed) {
  Protocol p;
  p.name = "video_test";
  p.run_seed = seed;
  p.methods = {MethodSpec{policy, policy}};
  p.terrains = {"stairs"};
  p.levels = {2};
  p.conditions = {EvalCondition{}};
  p.training_seeds = p.envs = p.rollouts = 1;
  return p;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("unipoint_episode_video_test_" + name);
  fs::remove_all(d);
  return d;
}

EpisodeVideoOptions small() {
  EpisodeVideoOptions o;
  o.width = 160;
  o.height = 120;
  return o;
}

TEST(EpisodeVideo, Mp4HoldsOneFramePerTwoStepsAndTheReplayIsTheBenchmarksEpisode) {
  const Protocol p = one_episode("blind", 3);
  const auto shared = make_env_runner_shared(p, EnvConfig{});
  EnvEpisodeRunner runner(shared, 0);
  const EpisodeSpec spec = plan_episodes(p).front();
  const EpisodeRecord plain = runner.run(spec);
  const fs::path file = temp_dir("mp4") / "episode.mp4";
  const EpisodeVideoOptions o = small();
  const EpisodeVideoResult r = record_episode_video(runner, spec, file, o);
  // rendering only reads: the same episode, to the last digit
  EXPECT_EQ(r.record.outcome, plain.outcome);
  EXPECT_EQ(r.record.duration_s, plain.duration_s);
  EXPECT_EQ(r.record.distance_m, plain.distance_m);
  // 25 fps of a 50 Hz episode: every other control step, then the last frame held 0.6 s
  const int steps = static_cast<int>(std::lround(plain.duration_s / 0.02));
  const int expected = (steps + 1) / 2 + 1 + static_cast<int>(std::lround(0.6 * 25));
  EXPECT_EQ(r.frames, expected);
  const VideoInfo info = read_video(file);
  EXPECT_EQ(info.frames, expected);
  EXPECT_EQ(info.width, 160);
  EXPECT_EQ(info.height, 120);
  EXPECT_NEAR(info.fps, 25.0, 1e-9);
}

TEST(EpisodeVideo, SameSeedSameFramesOtherSeedOtherFrames) {
  const fs::path dir = temp_dir("png");
  EpisodeVideoOptions o = small();
  o.still_time_s = 0.5;
  std::vector<std::string> stills;
  for (std::uint64_t seed : {5u, 5u, 6u}) {
    const Protocol p = one_episode("unipoint", seed);
    EnvConfig env;
    env.simulate_sensors = true;
    EnvEpisodeRunner runner(make_env_runner_shared(p, env), 0);
    const fs::path file = dir / ("still_" + std::to_string(stills.size()) + ".png");
    record_episode_video(runner, plan_episodes(p).front(), file, o);
    stills.push_back(read_file(file));
  }
  EXPECT_EQ(stills[0], stills[1]);
  EXPECT_NE(stills[0], stills[2]);
}

TEST(EpisodeVideo, TokensOfUniPointAreColouredByAttention) {
  const Protocol p = one_episode("unipoint", 1);
  EnvConfig env;
  env.simulate_sensors = true;
  EnvEpisodeRunner runner(make_env_runner_shared(p, env), 0);
  std::vector<float> attention;
  int valid = 0;
  runner.run_observed(plan_episodes(p).front(), [&](const EpisodeStepView& v) {
    if (v.env.state().time_s < 0.5 || !attention.empty()) return;
    attention = v.policy.last_attention();
    for (int t = 0; t < v.obs.num_tokens(); ++t) valid += v.obs.token_mask.data[t] > 0.5f;
  });
  ASSERT_EQ(attention.size(), static_cast<std::size_t>(kNumTokens));
  ASSERT_GT(valid, 0);
  // a softmax over the valid tokens, averaged over heads: sums to one
  double sum = 0;
  for (float w : attention) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-4);
}

TEST(EpisodeVideo, BadFileNameIsRefusedBeforeRunning) {
  const Protocol p = one_episode("blind", 0);
  EnvEpisodeRunner runner(make_env_runner_shared(p, EnvConfig{}), 0);
  EXPECT_THROW(record_episode_video(runner, plan_episodes(p).front(), "x.avi", small()),
               std::runtime_error);
}

TEST(EpisodeVideo, NamesSayWhichEpisode) {
  EXPECT_EQ(episode_video_name(EpisodeKey{"blind", "nominal", "gap", 7, 1, 2, 0}),
            "blind_nominal_gap_L7_s1_e2_r0");
}

}  // namespace
}  // namespace unipoint
