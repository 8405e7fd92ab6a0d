#include "benchmarks/harness.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "benchmarks/episodes_csv.h"
#include "core/atomic_file.h"
#include "core/random_stream.h"

namespace unipoint {
namespace {

namespace fs = std::filesystem;

// A deterministic stand-in for the simulator: the outcome is a function of the episode seed and
// the method alone, as the real runner's must be.
class ScriptedRunner : public EpisodeRunner {
 public:
  explicit ScriptedRunner(std::size_t kill_at = SIZE_MAX) : kill_at_(kill_at) {}
  EpisodeRecord run(const EpisodeSpec& spec) override {
    if (spec.plan_index == kill_at_) ::raise(SIGKILL);  // a crash, no cleanup
    auto rng = make_stream(spec.episode_seed, spec.key.method.size(), 0, StreamPurpose::kGeneric);
    EpisodeRecord r;
    const double u = uniform01(rng);
    r.outcome = u < 0.6 ? EpisodeEnd::kSuccess : u < 0.9 ? EpisodeEnd::kFall
                                                           : EpisodeEnd::kTimeout;
    if (spec.key.method == "nan_plugin") {
      r.outcome = EpisodeEnd::kPolicyFault;
      r.note = "action 3 is NaN";
    }
    if (spec.key.method == "throws" && spec.key.env == 1) throw std::runtime_error("boom");
    r.distance_m = 8.0 * uniform01(rng);
    r.duration_s = 20.0 * uniform01(rng);
    r.mean_velocity_error_mps = uniform01(rng);
    r.illegal_contact_ratio = uniform01(rng) * 0.1;
    return r;
  }

 private:
  std::size_t kill_at_;
};

Protocol test_protocol(const std::string& methods = "[blind, unipoint]") {
  return read_protocol(ConfigNode::parse(
      "name: test\nmethods: " + methods +
          "\nterrains: [stairs, beam]\nlevels: [0, 9]\ntraining_seeds: 1\nenvs: 4\nrollouts: 3\n",
      "test.yaml"));
}

class HarnessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("unipoint_harness_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  HarnessResult run(const Protocol& p, const fs::path& out, int threads = 1, int shard = 0,
                    int shards = 1, bool resume = false, std::size_t kill_at = SIZE_MAX) {
    HarnessOptions o;
    o.out_dir = out;
    o.threads = threads;
    o.shard_index = shard;
    o.shard_count = shards;
    o.resume = resume;
    o.checkpoint_every = 5;
    o.progress = ProgressMode::kSilent;
    return run_benchmark(p, [kill_at](int) { return std::make_unique<ScriptedRunner>(kill_at); }, o);
  }
  fs::path root_;
};

TEST_F(HarnessTest, OneAndTwoThreadsGiveIdenticalFiles) {
  const Protocol p = test_protocol();
  const auto r1 = run(p, root_ / "t1", 1);
  run(p, root_ / "t2", 2);
  EXPECT_EQ(r1.planned, 2u * 2 * 2 * 4 * 3);
  EXPECT_FALSE(r1.interrupted);
  for (const char* f : {"episodes.csv", "sim_success.csv", "success_by_level.csv",
                        "degradation.csv", "ablation_metrics.csv", "report.md"}) {
    EXPECT_EQ(read_file(root_ / "t1" / f), read_file(root_ / "t2" / f)) << f;
  }
  EXPECT_TRUE(fs::exists(root_ / "t1" / "manifest.json"));
}

TEST_F(HarnessTest, ShardedAndMergedEqualsUnsharded) {
  const Protocol p = test_protocol();
  run(p, root_ / "whole", 2);
  run(p, root_ / "s0", 1, 0, 2);
  run(p, root_ / "s1", 2, 1, 2);
  EXPECT_FALSE(fs::exists(root_ / "s0" / "sim_success.csv")) << "a shard alone has no tables";
  const std::size_t n = merge_runs({root_ / "s0", root_ / "s1"}, root_ / "merged");
  EXPECT_EQ(n, 96u);
  for (const char* f : {"episodes.csv", "sim_success.csv", "success_by_level.csv"}) {
    EXPECT_EQ(read_file(root_ / "whole" / f), read_file(root_ / "merged" / f)) << f;
  }
}

TEST_F(HarnessTest, ResumeAfterAKillGivesTheSameEpisodes) {
  const Protocol p = test_protocol();
  run(p, root_ / "clean", 1);

  // a child process crashes (SIGKILL, no cleanup) in the middle of the run
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      run(p, root_ / "killed", 1, 0, 1, false, 37);
    } catch (...) {
    }
    ::_exit(0);  // not reached: killed at episode 37
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  const auto partial = read_episodes_csv(root_ / "killed" / "episodes.csv");
  EXPECT_GE(partial.size(), 30u);  // checkpoints every 5 episodes
  EXPECT_LE(partial.size(), 37u);
  EXPECT_FALSE(fs::exists(root_ / "killed" / "sim_success.csv"));

  // without --resume the existing results are protected
  EXPECT_THROW(run(p, root_ / "killed", 1), std::runtime_error);
  const auto resumed = run(p, root_ / "killed", 2, 0, 1, true);
  EXPECT_EQ(resumed.already_done, partial.size());
  EXPECT_EQ(resumed.ran, 96u - partial.size()) << "finished episodes were run again";
  EXPECT_EQ(read_file(root_ / "clean" / "episodes.csv"), read_file(root_ / "killed" / "episodes.csv"));
  EXPECT_EQ(read_file(root_ / "clean" / "sim_success.csv"),
            read_file(root_ / "killed" / "sim_success.csv"));
}

TEST_F(HarnessTest, ResumeIntoAnotherProtocolIsRefused) {
  run(test_protocol(), root_ / "a", 1);
  try {
    run(test_protocol("[blind]"), root_ / "a", 1, 0, 1, true);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("different episode plan"));
  }
}

// The environment a run was made in (bench --env-config) is part of the run: the manifest names
// it, and a resume in another environment, or after its file changed, is refused.
TEST_F(HarnessTest, ResumeInAnotherEnvironmentIsRefusedAndTheManifestNamesIt) {
  fs::create_directories(root_);
  const fs::path smooth = root_ / "smooth.yaml", other = root_ / "other.yaml";
  write_file_atomic(smooth, "smooth_internal_edges: true\n");
  write_file_atomic(other, "smooth_internal_edges: false\n");
  HarnessOptions o;
  o.out_dir = root_ / "a";
  o.progress = ProgressMode::kSilent;
  o.env_config = smooth;
  const auto runner = [](int) { return std::make_unique<ScriptedRunner>(); };
  run_benchmark(test_protocol(), runner, o);
  const std::string manifest = read_file(o.out_dir / "manifest.json");
  EXPECT_THAT(manifest, ::testing::HasSubstr("\"file\": \"" + smooth.string() + "\""));
  EXPECT_THAT(manifest, ::testing::HasSubstr(env_config_fingerprint(smooth)));
  EXPECT_NE(env_config_fingerprint(smooth), env_config_fingerprint(other));
  o.resume = true;
  const auto refused = [&](const HarnessOptions& with) {
    try {
      run_benchmark(test_protocol(), runner, with);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  HarnessOptions in_other = o, in_default = o;
  in_other.env_config = other;
  in_default.env_config.clear();
  EXPECT_THAT(refused(in_other), ::testing::HasSubstr("was run in env config " + smooth.string()));
  EXPECT_THAT(refused(in_default), ::testing::HasSubstr("not in the default environment"));
  write_file_atomic(smooth, "smooth_internal_edges: true  # edited\n");
  EXPECT_THAT(refused(o), ::testing::HasSubstr("has changed"));
  // a run in the default environment says so
  run(test_protocol(), root_ / "b", 1);
  EXPECT_THAT(read_file(root_ / "b" / "manifest.json"), ::testing::HasSubstr("\"env_config\": null"));
}

TEST_F(HarnessTest, ResumeWithAnotherPolicyForAMethodIsRefused) {
  run(test_protocol(), root_ / "a", 1);
  Protocol other = test_protocol();
  other.methods[0].spec = "ckpt:another.ckpt";  // same method name, another policy
  EXPECT_THROW(run(other, root_ / "a", 1, 0, 1, true), std::runtime_error);
}

// Conditions share their episodes' seeds (paired), so the plan's seeds alone no longer tell two
// condition lists apart: a renamed condition, or one whose dropout changed, must be refused too.
TEST_F(HarnessTest, ResumeWithAnotherConditionIsRefused) {
  Protocol p = test_protocol("[blind]");
  EvalCondition loss;
  loss.name = "point_loss";
  loss.degradation.dropout = 0.10f;
  loss.degradation_set = true;
  p.conditions.push_back(loss);
  run(p, root_ / "a", 1);
  EXPECT_EQ(run(p, root_ / "a", 1, 0, 1, true).ran, 0u) << "the same protocol must resume";

  Protocol more_loss = p;
  more_loss.conditions[1].degradation.dropout = 0.20f;
  EXPECT_THROW(run(more_loss, root_ / "a", 1, 0, 1, true), std::runtime_error);
  Protocol renamed = p;
  renamed.conditions[1].name = "point_loss_10";
  EXPECT_THROW(run(renamed, root_ / "a", 1, 0, 1, true), std::runtime_error);
  Protocol camera_off = p;
  camera_off.conditions[1].degradation.camera_rear_off = true;
  EXPECT_THROW(run(camera_off, root_ / "a", 1, 0, 1, true), std::runtime_error);
}

TEST_F(HarnessTest, PolicyFaultsAndRunnerErrorsAreRecordedAndTheRunCompletes) {
  const Protocol p = test_protocol("[nan_plugin, throws, blind]");
  const auto r = run(p, root_ / "faults", 2);
  EXPECT_FALSE(r.interrupted);
  const auto records = read_episodes_csv(root_ / "faults" / "episodes.csv");
  ASSERT_EQ(records.size(), 3u * 48u);
  std::size_t policy_faults = 0, sim_faults = 0, blind = 0;
  for (const auto& rec : records) {
    if (rec.key.method == "nan_plugin") {
      EXPECT_EQ(rec.outcome, EpisodeEnd::kPolicyFault);
      ++policy_faults;
    }
    if (rec.key.method == "throws" && rec.key.env == 1) {
      EXPECT_EQ(rec.outcome, EpisodeEnd::kSimFault);
      EXPECT_EQ(rec.note, "runner error: boom");
      ++sim_faults;
    }
    blind += rec.key.method == "blind";
  }
  EXPECT_EQ(policy_faults, 48u);
  EXPECT_EQ(sim_faults, 12u);
  EXPECT_EQ(blind, 48u) << "the other methods must still run";
}

TEST_F(HarnessTest, StopFlagEndsTheRunResumably) {
  const Protocol p = test_protocol();
  std::atomic<bool> stop{true};  // e.g. SIGINT before the first episode is taken
  HarnessOptions o;
  o.out_dir = root_ / "stopped";
  o.progress = ProgressMode::kSilent;
  o.stop = &stop;
  const auto r = run_benchmark(p, [](int) { return std::make_unique<ScriptedRunner>(); }, o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.ran, 0u);
  const auto again = run(p, root_ / "stopped", 1, 0, 1, true);
  EXPECT_EQ(again.ran, 96u);
}

}  // namespace
}  // namespace unipoint
