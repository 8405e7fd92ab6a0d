// The PPO trainer end to end on tiny runs: defaults equal the paper's table, resuming from a
// checkpoint gives the same network as not stopping, simulation threads do not change it,
// and bad input gets errors naming what was wrong. Networks are compared by what
// they compute (actions, log-std and values on a fixed batch of observations, bit for bit), so
// this file needs no torch headers.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <map>
#include <sstream>

#include "core/atomic_file.h"
#include "core/random_stream.h"
#include "engine/observation_mirror.h"
#include "policies/network_policy.h"
#include "policies/ppo_trainer.h"
#include "policies/training_log.h"
#include "robots/sagittal_mirror.h"
#include "terrains/curriculum.h"

namespace unipoint {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("unipoint_ppo_" + name);
  std::filesystem::remove_all(d);
  return d;
}

TrainConfig tiny(int iterations, int checkpoint_every) {
  TrainConfig c = default_train_config(NetworkKind::kBlind);
  c.num_envs = 8;
  c.threads = 1;
  c.iterations = iterations;
  c.checkpoint_every = checkpoint_every;
  c.ppo.steps_per_env = 8;
  c.ppo.epochs = 2;
  return c;
}

TrainSummary train(const TrainConfig& c, const std::filesystem::path& dir, bool resume,
                   const std::filesystem::path& init_from = {}) {
  TrainOptions o;
  o.out_dir = dir;
  o.resume = resume;
  o.init_from = init_from;
  o.progress = false;
  return run_training(c, o);
}

// What a checkpoint's network computes on a fixed batch of 4 observations (values of the size
// real observations have): mean actions, log-std and values, concatenated.
// A clocked network reads a clock of (sin, cos) at 4 phases.
// A height-sampling network also reads a height map (the same for every `height_seed`).
std::vector<float> outputs(const std::filesystem::path& ckpt, NetworkKind kind = NetworkKind::kBlind,
                           std::uint64_t height_seed = 8) {
  auto p = NetworkPolicy::load_checkpoint(ckpt, kind);
  Observation obs;
  const ObsFieldMask fields = field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kCommand) |
                              field_bit(ObsField::kPrivileged) | field_bit(ObsField::kGaitClock) |
                              field_bit(ObsField::kHeightMap);
  obs.allocate(4, fields);
  RandomEngine rng = make_stream(7, 0, 0, StreamPurpose::kGeneric);
  for (FloatTensor* t : {&obs.proprio_history, &obs.command, &obs.privileged})
    for (float& x : t->data) x = static_cast<float>(normal(rng, 0.0, 2.0));
  RandomEngine height_rng = make_stream(height_seed, 0, 0, StreamPurpose::kGeneric);
  for (float& x : obs.height_map.data) x = static_cast<float>(normal(height_rng, 0.0, 0.3));
  obs.gait_clock.data = {0, 1, 1, 0, 0, -1, -1, 0};
  ActionBatch a;
  EXPECT_TRUE(p->act_mean(obs, &a).ok());
  std::vector<float> out = a.actions.data;
  const FloatTensor ls = p->log_std(obs), v = p->value(obs);
  out.insert(out.end(), ls.data.begin(), ls.data.end());
  out.insert(out.end(), v.data.begin(), v.data.end());
  return out;
}

void expect_same_network(const std::filesystem::path& a, const std::filesystem::path& b) {
  const std::vector<float> oa = outputs(a), ob = outputs(b);
  ASSERT_EQ(oa.size(), ob.size());
  EXPECT_EQ(0, std::memcmp(oa.data(), ob.data(), oa.size() * sizeof(float)));
}

TEST(TrainConfig, DefaultsAreThePapersTable) {
  // benchmarks/reference/paper_ppo.csv is the paper's table copied verbatim
  std::istringstream csv(read_file(std::filesystem::path(UNIPOINT_SOURCE_DIR) /
                                   "benchmarks/reference/paper_ppo.csv"));
  std::map<std::string, std::string> paper;
  for (std::string line; std::getline(csv, line);) {
    const auto comma = line.find(',');
    if (comma != std::string::npos) paper[line.substr(0, comma)] = line.substr(comma + 1);
  }
  const TrainConfig c = default_train_config(NetworkKind::kBlind);
  EXPECT_DOUBLE_EQ(c.ppo.learning_rate, std::stod(paper.at("learning_rate")));
  EXPECT_DOUBLE_EQ(c.ppo.gamma, std::stod(paper.at("gamma")));
  EXPECT_DOUBLE_EQ(c.ppo.gae_lambda, std::stod(paper.at("gae_lambda")));
  EXPECT_DOUBLE_EQ(c.ppo.clip_range, std::stod(paper.at("clip_range")));
  EXPECT_DOUBLE_EQ(c.ppo.grad_norm_cap, std::stod(paper.at("grad_norm_cap")));
  EXPECT_DOUBLE_EQ(c.ppo.entropy_coef, std::stod(paper.at("entropy_coef")));
  EXPECT_DOUBLE_EQ(c.ppo.value_loss_coef, std::stod(paper.at("value_loss_coef")));
  EXPECT_EQ(c.ppo.steps_per_env, std::stoi(paper.at("steps_per_env")));
  EXPECT_EQ(c.ppo.minibatches, std::stoi(paper.at("minibatches")));
  EXPECT_EQ(c.ppo.epochs, std::stoi(paper.at("epochs")));
  EXPECT_EQ(c.ppo.symmetry_loss_weight, 0.0);  // the paper's recipe has no symmetry loss
  EXPECT_FLOAT_EQ(kLogStdMin, -6.0f);
  EXPECT_FLOAT_EQ(kLogStdMax, 2.0f);
  // the policy kind decides whether sensors run
  EXPECT_FALSE(default_train_config(NetworkKind::kBlind).env.simulate_sensors);
  EXPECT_TRUE(default_train_config(NetworkKind::kUniPoint).env.simulate_sensors);
  EXPECT_TRUE(default_train_config(NetworkKind::kDepthCnn).env.simulate_sensors);
}

TEST(TrainConfig, UnknownKeysAndBadValuesNameFileAndKey) {
  auto message = [](const std::string& yaml) {
    try {
      read_train_config(ConfigNode::parse(yaml, "train.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("ppo:\n  learnig_rate: 0.1\n").find("train.yaml:2"), 0u) << message("ppo:\n  learnig_rate: 0.1\n");
  EXPECT_NE(message("ppo:\n  learnig_rate: 0.1\n").find("learnig_rate"), std::string::npos);
  EXPECT_NE(message("policy: walker\n").find("policy"), std::string::npos);
  EXPECT_NE(message("ppo:\n  gamma: 1.5\n").find("ppo.gamma"), std::string::npos);
  EXPECT_NE(message("ppo:\n  schedule: cosine\n").find("fixed"), std::string::npos);
  EXPECT_NE(message("ppo:\n  symmetry_loss_weight: -1\n").find("ppo.symmetry_loss_weight"), std::string::npos);
  EXPECT_EQ(read_train_config(ConfigNode::parse("ppo:\n  symmetry_loss_weight: 2\n", "t")).ppo.symmetry_loss_weight, 2.0);
  for (const char* bad : {"0", "1.5", "-0.25"})
    EXPECT_NE(message(std::string("ppo:\n  symmetry_sample_fraction: ") + bad + "\n").find("ppo.symmetry_sample_fraction"),
              std::string::npos) << bad;
  EXPECT_EQ(read_train_config(ConfigNode::parse("ppo:\n  symmetry_sample_fraction: 0.25\n", "t")).ppo.symmetry_sample_fraction, 0.25);
  EXPECT_EQ(default_train_config(NetworkKind::kBlind).ppo.symmetry_sample_fraction, 1.0);
  EXPECT_NE(message("network:\n  mean_head_init_scale: 2\n").find("network.mean_head_init_scale"),
            std::string::npos);
  EXPECT_EQ(read_train_config(ConfigNode::parse("ppo:\n  schedule: adaptive\nnum_envs: 3\n", "t")).num_envs, 3);
  EXPECT_EQ(read_train_config(ConfigNode::parse("update_workers: 2\n", "t")).update_workers, 2);
  EXPECT_NE(message("update_workers: 0\n").find("update_workers"), std::string::npos);
  // the workers run OpenBLAS on one thread each: two BLAS settings at once is refused, by name
  const std::string both = message("learn_threads: 2\nupdate_workers: 2\n");
  EXPECT_NE(both.find("update_workers"), std::string::npos) << both;
  EXPECT_NE(both.find("learn_threads: 1"), std::string::npos) << both;
  // the training grid's own level 0: read by parameter name; an unknown name or a value at the
  // hard end fails naming the key
  const TrainConfig easier = read_train_config(
      ConfigNode::parse("curriculum:\n  level0_values:\n    step_height: 0.03\n    barrier_height: 0.05\n", "t"));
  EXPECT_EQ(easier.curriculum.level0_values, (LevelZeroValues{{"barrier_height", 0.05}, {"step_height", 0.03}}));
  EXPECT_TRUE(read_train_config(ConfigNode::parse("num_envs: 3\n", "t")).curriculum.level0_values.empty());
  const std::string unknown = message("curriculum:\n  level0_values:\n    stair_height: 0.03\n");
  EXPECT_EQ(unknown.find("train.yaml:3"), 0u) << unknown;
  EXPECT_NE(unknown.find("stair_height"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("step_height"), std::string::npos) << unknown;
  const std::string hard = message("curriculum:\n  level0_values:\n    step_height: 0.4\n");
  EXPECT_NE(hard.find("step_height"), std::string::npos) << hard;
  EXPECT_NE(hard.find("easy side"), std::string::npos) << hard;
  EXPECT_NE(message("curriculum:\n  level0_values: 0.03\n").find("level0_values"), std::string::npos);
  // terrain weights by type name; the types not named keep 1; bad names, negative weights and
  // all-zero weights fail naming what is wrong
  const TrainConfig stairs3 = read_train_config(
      ConfigNode::parse("curriculum:\n  terrain_weights:\n    stairs: 3\n    barrier: 0\n", "t"));
  EXPECT_EQ(stairs3.curriculum.type_weights, (std::array<int, kNumTerrainTypes>{3, 1, 1, 1, 1, 1, 1, 0}));
  EXPECT_EQ(read_train_config(ConfigNode::parse("num_envs: 3\n", "t")).curriculum.type_weights,
            (std::array<int, kNumTerrainTypes>{1, 1, 1, 1, 1, 1, 1, 1}));
  const std::string stair = message("curriculum:\n  terrain_weights:\n    stair: 3\n");
  EXPECT_EQ(stair.find("train.yaml:3"), 0u) << stair;
  EXPECT_NE(stair.find("stairs"), std::string::npos) << stair;  // the valid names are listed
  EXPECT_NE(message("curriculum:\n  terrain_weights:\n    gap: -1\n").find("0 to 1000"), std::string::npos);
  EXPECT_NE(message("curriculum:\n  terrain_weights:\n    gap: 5000\n").find("got 5000"), std::string::npos);
  const std::string none = message(
      "curriculum:\n  terrain_weights: {stairs: 0, platform: 0, gap: 0, slope: 0, discrete: 0, beam: 0, "
      "stones: 0, barrier: 0}\n");
  EXPECT_NE(none.find("weight 0"), std::string::npos) << none;
  EXPECT_NE(message("curriculum:\n  terrain_weights: 3\n").find("terrain_weights"), std::string::npos);
}

// The committed training recipes.
std::filesystem::path recipe_dir() { return std::filesystem::path(UNIPOINT_SOURCE_DIR) / "policies/configs"; }
TrainConfig read_recipe(const std::string& file) {
  return read_train_config(ConfigNode::load_file(recipe_dir() / file));
}

TEST(TrainConfig, TheUnifiedRecipeFileReadsAsDocumented) {
  const TrainConfig c = read_recipe("unified.yaml");
  EXPECT_EQ(c.num_envs, 128);
  EXPECT_EQ(c.learn_threads, 1);
  EXPECT_EQ(c.update_workers, 2);
  EXPECT_EQ(c.ppo.schedule, LearningRateSchedule::kAdaptive);
  EXPECT_TRUE(c.env.rewards.only_positive_total);  // legged_gym's clip (see the file)
  EXPECT_DOUBLE_EQ(c.env.rewards.total_scale, 0.02);
  EXPECT_FLOAT_EQ(c.network.init_log_std, -2.0f);
  EXPECT_FLOAT_EQ(c.mean_head_init_scale, 0.01f);
  EXPECT_TRUE(c.env.sensors.self_occlusion);
  EXPECT_EQ(c.curriculum.max_initial_level, 0);
  EXPECT_TRUE(c.env.domain_randomization);  // the paper's recipe keeps every randomization on
}

// Every committed recipe is a file some card or README names in a command; one with a key that
// no longer exists, or a value out of range, would fail only when someone reran that command.
TEST(TrainConfig, EveryCommittedRecipeFileReads) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(recipe_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    EXPECT_NO_THROW(read_train_config(ConfigNode::load_file(entry.path()))) << entry.path();
  }
  EXPECT_GE(files, 18);  // the 18 recipes of sessions 3-26
}

// The parts of two recipes that the low-start variants keep: reward weights, joint-deviation
// patterns and scales, environment count and the grid's level-0 values.
void expect_same_rewards_and_grid(const TrainConfig& variant, const TrainConfig& low) {
  EXPECT_EQ(variant.env.rewards.weight, low.env.rewards.weight);
  EXPECT_EQ(variant.env.rewards.joint_deviation_joints, low.env.rewards.joint_deviation_joints);
  EXPECT_EQ(variant.env.rewards.joint_deviation_scales, low.env.rewards.joint_deviation_scales);
  EXPECT_EQ(variant.num_envs, low.num_envs);
  EXPECT_EQ(variant.curriculum.level0_values, low.curriculum.level0_values);
}

// Deviation 21 is the low start with a narrower base-orientation Gaussian and nothing else that
// the rewards read.
TEST(TrainConfig, TheSigmaGRecipeIsTheLowStartWithANarrowerOrientationTerm) {
  const TrainConfig low = read_recipe("perceptive_upright_low_start.yaml");
  const TrainConfig narrow = read_recipe("perceptive_upright_low_start_sigma_g.yaml");
  EXPECT_DOUBLE_EQ(low.env.rewards.sigma_g, 1.0);  // the paper's
  EXPECT_DOUBLE_EQ(narrow.env.rewards.sigma_g, 0.25);
  expect_same_rewards_and_grid(narrow, low);
}

// Deviation 22 is the low start with every environment on stairs, and nothing else changed.
TEST(TrainConfig, TheStairsOnlyRecipeIsTheLowStartOnStairsAlone) {
  const TrainConfig low = read_recipe("perceptive_upright_low_start.yaml");
  const TrainConfig stairs = read_recipe("perceptive_upright_low_start_stairs_only.yaml");
  EXPECT_EQ(low.curriculum.type_weights, kEqualTerrainWeights);
  RandomEngine rng(1);
  const TerrainCurriculum curriculum(stairs.num_envs, stairs.curriculum, rng);
  for (int e = 0; e < stairs.num_envs; ++e) {
    ASSERT_EQ(curriculum.type(e), TerrainType::kStairs) << "environment " << e;
    EXPECT_EQ(curriculum.level(e), 0);
  }
  EXPECT_DOUBLE_EQ(stairs.env.rewards.sigma_g, low.env.rewards.sigma_g);
  expect_same_rewards_and_grid(stairs, low);
}

// The uninterrupted run checkpoints only at its end, so the resumed run's episodes must carry on
// through the checkpoint at iteration 2 as the straight run's did (they last longer than the 8
// steps of an iteration): a checkpoint that restarted them, as until session 11, fails this.
TEST(PpoTrainer, ResumingFromACheckpointEqualsNotStopping) {
  const auto straight = fresh_dir("straight"), resumed = fresh_dir("resumed");
  train(tiny(4, 4), straight, false);
  const TrainSummary first = train(tiny(2, 2), resumed, false);
  EXPECT_EQ(first.iterations_done, 2);
  // as if the run had been killed after logging iteration 2 but before its next checkpoint: the
  // resume runs iteration 2 again and must log it once (until session 24 that row stayed too)
  {
    const std::string log = read_file(resumed / "log.csv");
    const std::string last = log.substr(log.rfind('\n', log.size() - 2) + 1);
    ASSERT_EQ(last.rfind("1,", 0), 0u) << last;
    std::ofstream(resumed / "log.csv", std::ios::app) << "2," << last.substr(2);
  }
  TrainConfig more = tiny(4, 2);
  more.threads = 2;  // threads may change between sessions without changing results
  const TrainSummary second = train(more, resumed, true);
  EXPECT_EQ(second.iterations_done, 4);
  EXPECT_EQ(second.env_steps, 4 * 8 * 8);
  expect_same_network(straight / "policy.ckpt", resumed / "policy.ckpt");
  // the log holds each iteration once, with the same numbers apart from timings
  const LogTable a = read_training_log(straight / "log.csv"), b = read_training_log(resumed / "log.csv");
  ASSERT_EQ(a.rows.size(), 4u);
  ASSERT_EQ(b.rows.size(), 4u);
  for (const char* col : {"iteration", "env_steps", "mean_step_reward", "value_loss", "approx_kl", "mean_level"})
    for (std::size_t i = 0; i < 4; ++i)
      EXPECT_EQ(a.rows[i][a.column(col)], b.rows[i][b.column(col)]) << col << " row " << i;
  // and a run that checkpoints at every iteration trains as one that never does
  const auto every = fresh_dir("checkpoint_every_iteration");
  train(tiny(4, 1), every, false);
  expect_same_network(straight / "policy.ckpt", every / "policy.ckpt");
  // the card and the curve are written; the card names each session and what it trained
  const std::string card = read_file(resumed / "training_card.md");
  EXPECT_NE(card.find("| 0-1 | 128 | "), std::string::npos) << card;
  EXPECT_NE(card.find("| 2-3 | 128 | "), std::string::npos) << card;
  EXPECT_NE(card.find(" | resumed, episodes replayed exactly | "), std::string::npos) << card;
  // each session's own layout: the first ran 1 simulation thread, the resume 2
  EXPECT_NE(card.find("| 1 rank x 1 simulation thread, 1 update worker, 1 BLAS thread |"), std::string::npos) << card;
  EXPECT_NE(card.find("| 1 rank x 2 simulation threads, 1 update worker, 1 BLAS thread |"), std::string::npos) << card;
  const std::string straight_card = read_file(straight / "training_card.md");
  EXPECT_NE(straight_card.find("| 0-3 | 256 | "), std::string::npos) << straight_card;
  EXPECT_NE(straight_card.find(" | from the seed | "), std::string::npos) << straight_card;
  EXPECT_EQ(straight_card.find("resumed"), std::string::npos) << straight_card;
  EXPECT_NE(read_file(resumed / "learning_curve.svg").find("<polyline"), std::string::npos);
  // the checkpoint says how it was made
  const CheckpointMeta meta = read_checkpoint_meta(resumed / "policy.ckpt");
  EXPECT_EQ(meta.steps, 4 * 8 * 8);
  EXPECT_EQ(meta.network, "blind");
}

TEST(PpoTrainer, SimulationThreadsDoNotChangeTheWeights) {
  const auto one = fresh_dir("threads1"), two = fresh_dir("threads2");
  TrainConfig c = tiny(2, 2);
  train(c, one, false);
  c.threads = 2;
  train(c, two, false);
  expect_same_network(one / "policy.ckpt", two / "policy.ckpt");
}

// update_workers splits each minibatch over threads; the combined gradient is the whole
// minibatch's up to the order of sums. One iteration, so that both runs step the same rollout
// (a second rollout from weights that differ in their last bits is another trajectory: contact
// physics amplifies the difference, as in tests/policies/mpi_train_equal.sh). Measured: the
// networks' outputs differ by 2.4e-7; with the second part's gradient left out of the sum by
// 0.39. (Summing the parts' gradients without their weights would pass: Adam and the norm clip
// ignore a gradient's overall scale, so the weights cannot show it.)
TEST(PpoTrainer, UpdateWorkersComputeTheSameUpdateAndRepeatThemselves) {
  const auto serial = fresh_dir("workers1"), split = fresh_dir("workers2"), again = fresh_dir("workers2b");
  TrainConfig c = tiny(1, 1);
  c.ppo.symmetry_loss_weight = 0.5;  // the mirror loss goes through the split as well
  train(c, serial, false);
  c.update_workers = 2;
  train(c, split, false);
  train(c, again, false);
  expect_same_network(split / "policy.ckpt", again / "policy.ckpt");
  const std::vector<float> a = outputs(serial / "policy.ckpt"), b = outputs(split / "policy.ckpt");
  ASSERT_EQ(a.size(), b.size());
  double max_diff = 0, max_abs = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    max_diff = std::max(max_diff, static_cast<double>(std::abs(a[i] - b[i])));
    max_abs = std::max(max_abs, static_cast<double>(std::abs(a[i])));
  }
  EXPECT_LT(max_diff, 1e-5 * std::max(1.0, max_abs)) << "max |a - b| " << max_diff;
  // the logged losses are the minibatches' (weighted over the parts), not one part's
  const LogTable la = read_training_log(serial / "log.csv"), lb = read_training_log(split / "log.csv");
  for (const char* col : {"surrogate_loss", "value_loss", "entropy", "approx_kl", "symmetry_loss"}) {
    const double x = la.rows[0][la.column(col)], y = lb.rows[0][lb.column(col)];
    EXPECT_NEAR(x, y, 1e-4 * std::max(1.0, std::abs(x))) << col;
  }
}

// A failure inside libtorch during the split update (one stopped a UniPoint run in session 15) is
// met by computing the minibatch again, which gives the same weights as a run without it; a
// second failure in a row stops the run.
TEST(PpoTrainer, AFailureInsideTheUpdateIsComputedAgainToTheSameWeights) {
  TrainConfig c = tiny(1, 1);
  c.ppo.symmetry_loss_weight = 0.5;
  c.update_workers = 2;
  const auto clean = fresh_dir("fault_none"), recovered = fresh_dir("fault_once"),
             stopped = fresh_dir("fault_twice");
  train(c, clean, false);
  fail_next_update_gradients_for_testing(1);
  train(c, recovered, false);
  expect_same_network(clean / "policy.ckpt", recovered / "policy.ckpt");
  fail_next_update_gradients_for_testing(2);
  EXPECT_THROW(train(c, stopped, false), std::exception);
  fail_next_update_gradients_for_testing(0);
}

// Trains `c` cut into 2 workers with pieces of at most 5 samples and into 1 worker with pieces
// of at most 3, each twice: every cut run repeats itself bit for bit and stays within 1e-5 of the
// uncut run in `whole` (same config otherwise), in its outputs and its logged `columns`.
void expect_every_cut_computes_the_same_update(TrainConfig c, const std::filesystem::path& whole,
                                               const std::string& prefix,
                                               std::initializer_list<const char*> columns) {
  const std::vector<float> reference = outputs(whole / "policy.ckpt");
  const LogTable la = read_training_log(whole / "log.csv");
  for (const auto& [workers, chunk] : {std::pair{2, 5}, std::pair{1, 3}}) {
    c.update_workers = workers;
    c.update_chunk_samples = chunk;
    const std::string name = prefix + std::to_string(workers) + "x" + std::to_string(chunk);
    const auto dir = fresh_dir(name), again = fresh_dir(name + "b");
    train(c, dir, false);
    train(c, again, false);
    expect_same_network(dir / "policy.ckpt", again / "policy.ckpt");
    const std::vector<float> out = outputs(dir / "policy.ckpt");
    ASSERT_EQ(out.size(), reference.size());
    double max_diff = 0, max_abs = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      max_diff = std::max(max_diff, static_cast<double>(std::abs(out[i] - reference[i])));
      max_abs = std::max(max_abs, static_cast<double>(std::abs(reference[i])));
    }
    std::cerr << name << ": max |a - b| " << max_diff << "\n";
    EXPECT_LT(max_diff, 1e-5 * std::max(1.0, max_abs)) << name << ": max |a - b| " << max_diff;
    const LogTable lb = read_training_log(dir / "log.csv");
    for (const char* col : columns) {
      const double x = la.rows[0][la.column(col)], y = lb.rows[0][lb.column(col)];
      EXPECT_NEAR(x, y, 1e-4 * std::max(1.0, std::abs(x))) << name << " " << col;
    }
  }
}

// update_chunk_samples cuts each worker's part into pieces (here minibatches of 16 samples: with
// 2 workers and pieces of at most 5, 4 pieces of 4; with 1 worker and at most 3, 6 pieces of 2
// or 3) whose gradients are summed by share: the same update up to the order of sums, repeated
// exactly. Measured: outputs within 3.0e-7 (2 x 5) and 6.0e-7 (1 x 3) of the unchunked run; with
// the pieces' gradients summed unweighted, the 1 x 3 run is 0.41 apart (the 2 x 5 one is not:
// its pieces are equal, and Adam and the norm clip ignore a gradient's overall scale).
TEST(PpoTrainer, UpdateChunksComputeTheSameUpdateAndRepeatThemselves) {
  TrainConfig c = tiny(1, 1);
  c.ppo.symmetry_loss_weight = 0.5;
  const auto whole = fresh_dir("chunks_none");
  train(c, whole, false);
  expect_every_cut_computes_the_same_update(
      c, whole, "chunks_", {"surrogate_loss", "value_loss", "entropy", "approx_kl", "symmetry_loss"});
}

// ppo.symmetry_sample_fraction takes the mirror loss on ceil(f m) samples of each minibatch of m
// at fixed positions, so it must be the same update however workers and chunks cut the
// minibatch: here 16 samples, 0.3 of them: 5, at positions 3, 6, 9, 12, 15. With 2 workers and
// pieces of at most 5 (4 pieces of 4) the pieces hold 1, 1, 1 and 2 of them; with 1 worker and
// pieces of at most 3 (cut at 2, 5, 8, 10, 13) 0, 1, 1, 1, 1, 1. Each piece's mean is rescaled
// so that the sum is the mean over the 5. Measured: outputs within 5.4e-7 (2 x 5) and 4.8e-7
// (1 x 3) of the unchunked run; without the rescaling (factor 1 in every piece) 1.2e-3 and
// 1.9e-3 away. The subsample also has to change the update at all: 2.9e-3 from the run that
// mirrors all 16.
TEST(PpoTrainer, AMirrorLossOnAFractionOfEachMinibatchIsTheSameUpdateHoweverItIsCut) {
  TrainConfig c = tiny(1, 1);
  c.ppo.symmetry_loss_weight = 10.0;  // large, so that the mirror loss dominates the update
  const auto every = fresh_dir("fraction_every");
  train(c, every, false);
  c.ppo.symmetry_sample_fraction = 0.3;
  const auto whole = fresh_dir("fraction_whole");
  train(c, whole, false);
  const std::vector<float> all = outputs(every / "policy.ckpt"), part = outputs(whole / "policy.ckpt");
  ASSERT_EQ(all.size(), part.size());
  double changed = 0;
  for (std::size_t i = 0; i < all.size(); ++i) changed = std::max(changed, static_cast<double>(std::abs(all[i] - part[i])));
  EXPECT_GT(changed, 1e-3) << "mirroring 5 of 16 samples changed nothing";
  const LogTable log = read_training_log(whole / "log.csv");
  EXPECT_GT(log.rows[0][log.column("symmetry_loss")], 0.0);
  expect_every_cut_computes_the_same_update(c, whole, "fraction_", {"symmetry_loss", "surrogate_loss"});
}

TEST(PpoTrainer, ResumeErrorsSayWhatIsWrong) {
  const auto empty = fresh_dir("empty");
  std::filesystem::create_directories(empty);
  try {
    train(tiny(2, 1), empty, true);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("trainer_state.pt"), std::string::npos) << e.what();
  }
  const auto dir = fresh_dir("other_kind");
  train(tiny(1, 1), dir, false);
  TrainConfig other = tiny(2, 1);
  other.policy = NetworkKind::kHeightSampling;
  finalize_train_config(&other);
  try {
    train(other, dir, true);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'blind'"), std::string::npos) << e.what();
  }
  TrainConfig more_envs = tiny(2, 1);
  more_envs.num_envs = 16;
  EXPECT_THROW(train(more_envs, dir, true), std::runtime_error);
}

double max_abs_difference(const std::vector<float>& a, const std::vector<float>& b, std::size_t n) {
  double d = 0;
  for (std::size_t i = 0; i < n; ++i) d = std::max(d, std::abs(static_cast<double>(a[i]) - b[i]));
  return d;
}

TEST(PpoTrainer, AWarmStartTakesTheWeightsAndRestartsNoiseAndCounters) {
  const auto source = fresh_dir("warm_source"), warm = fresh_dir("warm"), cold = fresh_dir("cold");
  train(tiny(8, 8), source, false);
  TrainConfig c = tiny(1, 1);
  c.seed = 99;                     // a cold start from this seed would be another network
  c.network.init_log_std = -1.0f;  // the source's is 0
  c.ppo.learning_rate = 1e-9;      // the update hardly moves the weights: what is left is the load
  const TrainSummary s = train(c, warm, false, source);
  EXPECT_EQ(s.iterations_done, 1);  // counters start over
  EXPECT_EQ(s.env_steps, 8 * 8);
  train(c, cold, false);
  const std::vector<float> o_src = outputs(source / "policy.ckpt"), o_warm = outputs(warm / "policy.ckpt"),
                           o_cold = outputs(cold / "policy.ckpt");
  const std::size_t n_actions = 4 * kNumActions;  // outputs(): mean actions first
  ASSERT_GT(o_src.size(), 2 * n_actions);
  // The warm run's actions differ from the source's only through the observation normalizer,
  // which went on counting this run's 64 samples after the source's 512; another init differs
  // by far more.
  const double warm_d = max_abs_difference(o_warm, o_src, n_actions);
  const double cold_d = max_abs_difference(o_cold, o_src, n_actions);
  std::cout << "largest action difference from the source: warm start " << warm_d << ", cold start "
            << cold_d << "\n";
  EXPECT_LT(warm_d, 0.2 * cold_d);
  // the log-std restarts at the configuration's value, not the source's
  for (std::size_t i = n_actions; i < 2 * n_actions; ++i) EXPECT_NEAR(o_warm[i], -1.0, 1e-4) << i;
  EXPECT_NEAR(o_src[n_actions], 0.0, 0.05);
  // a warm-started run resumes like any other, and its card names the source
  c.iterations = 2;
  EXPECT_EQ(train(c, warm, true).iterations_done, 2);
  const std::string card = read_file(warm / "training_card.md");
  EXPECT_NE(card.find("| weights initialized from | `" + source.string() + "` (blind, 8 iterations, 512 steps"),
            std::string::npos) << card;
}

TEST(PpoTrainer, AWarmStartCanAddTheGaitClockButAResumeKeepsItsOwn) {
  const auto source = fresh_dir("clock_source"), clocked = fresh_dir("clocked");
  train(tiny(4, 4), source, false);
  TrainConfig c = tiny(1, 1);
  c.network.gait_clock = true;
  c.network.init_log_std = 0.0f;  // the source's: only the normalizer and the update differ
  c.ppo.learning_rate = 1e-9;
  train(c, clocked, false, source);
  EXPECT_TRUE(NetworkPolicy::load_checkpoint(clocked / "policy.ckpt", NetworkKind::kBlind)->meta().gait_clock);
  // it acts as the source did (the clock's columns start at zero) up to the normalizer's
  // 64 new samples; a cold clocked network differs by far more
  const auto cold = fresh_dir("clocked_cold");
  train(c, cold, false);
  const std::size_t n_actions = 4 * kNumActions;
  const std::vector<float> o_src = outputs(source / "policy.ckpt");
  const double warm_d = max_abs_difference(outputs(clocked / "policy.ckpt"), o_src, n_actions);
  const double cold_d = max_abs_difference(outputs(cold / "policy.ckpt"), o_src, n_actions);
  EXPECT_LT(warm_d, 0.2 * cold_d) << warm_d << " vs " << cold_d;
  // the clocked run resumes; resuming it without the clock, or warm-starting a plain network
  // from it, is refused naming the field
  c.iterations = 2;
  EXPECT_EQ(train(c, clocked, true).iterations_done, 2);
  for (bool resume : {true, false}) {
    try {
      train(tiny(3, 1), resume ? clocked : fresh_dir("unclocked"), resume, resume ? std::filesystem::path() : clocked);
      FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("gait_clock"), std::string::npos) << e.what();
    }
  }
}

TEST(PpoTrainer, APerceptiveRunCanBeWarmStartedFromABlindOneAndActsAsItDid) {
  const auto source = fresh_dir("perceptive_source"), warm = fresh_dir("perceptive_warm");
  const auto cold = fresh_dir("perceptive_cold");
  train(tiny(4, 4), source, false);
  TrainConfig c = tiny(1, 1);
  c.policy = NetworkKind::kHeightSampling;
  finalize_train_config(&c);
  c.network.init_log_std = 0.0f;  // the source's
  c.ppo.learning_rate = 1e-9;
  train(c, warm, false, source);
  train(c, cold, false);
  // it acts as the blind source did, whatever the height map reads (the trunk's height columns
  // start at zero), up to the normalizer's new samples; a cold start differs by far more
  const std::size_t n_actions = 4 * kNumActions;
  const std::vector<float> o_src = outputs(source / "policy.ckpt");
  const std::vector<float> o_warm = outputs(warm / "policy.ckpt", NetworkKind::kHeightSampling);
  const double warm_d = max_abs_difference(o_warm, o_src, n_actions);
  const double cold_d = max_abs_difference(outputs(cold / "policy.ckpt", NetworkKind::kHeightSampling), o_src, n_actions);
  EXPECT_LT(warm_d, 0.2 * cold_d) << warm_d << " vs " << cold_d;
  // one update at a learning rate of 1e-9 has not yet made it read the height map
  EXPECT_LT(max_abs_difference(outputs(warm / "policy.ckpt", NetworkKind::kHeightSampling, 9), o_warm, n_actions),
            1e-4);
  // the gait clock can be added on the way (the unclocked blind run into a clocked height one):
  // its columns start at zero too, so it still acts as the source did
  TrainConfig clocked = c;
  clocked.network.gait_clock = true;
  const auto warm_clocked = fresh_dir("perceptive_warm_clocked");
  train(clocked, warm_clocked, false, source);
  const double clocked_d =
      max_abs_difference(outputs(warm_clocked / "policy.ckpt", NetworkKind::kHeightSampling), o_src, n_actions);
  EXPECT_LT(clocked_d, 0.2 * cold_d) << clocked_d << " vs " << cold_d;
  // its card names the source and its kind, and it resumes like any other run
  EXPECT_NE(read_file(warm / "training_card.md").find("`" + source.string() + "` (blind, 4 iterations"),
            std::string::npos);
  c.iterations = 2;
  EXPECT_EQ(train(c, warm, true).iterations_done, 2);
  // any other change of kind is refused with the option and the kinds named
  try {
    train(tiny(1, 1), fresh_dir("perceptive_into_blind"), false, warm);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--init-from"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'height_sampling'"), std::string::npos) << e.what();
  }
}

// How far a height-sampling, clocked checkpoint's mean action is from mirror-symmetric on 16
// random observations: the rms of mean(o) - M_a(mean(M_o(o))) over actions (the maps of
// engine/observation_mirror.h, which the trainer applies as tensors).
double humanoid_asymmetry(const std::filesystem::path& ckpt) {
  auto p = NetworkPolicy::load_checkpoint(ckpt, NetworkKind::kHeightSampling);
  const ObsFieldMask fields = field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kCommand) |
                              field_bit(ObsField::kGaitClock) | field_bit(ObsField::kHeightMap);
  Observation obs, mirrored;
  obs.allocate(16, fields);
  RandomEngine rng = make_stream(5, 0, 0, StreamPurpose::kGeneric);
  for (FloatTensor* t : {&obs.proprio_history, &obs.command, &obs.height_map, &obs.gait_clock})
    for (float& x : t->data) x = static_cast<float>(normal(rng, 0.0, 0.5));
  const ObservationMirror m(sagittal_mirror(load_robot(default_robot_yaml())));
  m.mirror(obs, fields, &mirrored);
  ActionBatch a, b;
  EXPECT_TRUE(p->act_mean(obs, &a).ok());
  EXPECT_TRUE(p->act_mean(mirrored, &b).ok());
  double sq = 0;
  for (int i = 0; i < 16; ++i) {
    std::vector<float> back(kNumActions);
    m.action().apply(b.actions.data.data() + static_cast<std::size_t>(i) * kNumActions, back.data());
    for (int k = 0; k < kNumActions; ++k) {
      const double d = a.actions.data[static_cast<std::size_t>(i) * kNumActions + static_cast<std::size_t>(k)] - back[static_cast<std::size_t>(k)];
      sq += d * d;
    }
  }
  return std::sqrt(sq / (16.0 * kNumActions));
}

// The symmetry loss on the humanoid (the robot's mirror, the height map and the gait clock): from
// the same randomly initialized network (torch's plain init, not mirror-symmetric), a few updates
// with the loss leave it far more symmetric than the same updates without it. Measured (release):
// rms asymmetry 0.76 without the loss, 0.19 with weight 10 (3 iterations of 8 environments).
TEST(PpoTrainer, TheSymmetryLossMakesTheHumanoidPolicyMirrorSymmetric) {
  TrainConfig c = tiny(3, 3);
  c.policy = NetworkKind::kHeightSampling;
  finalize_train_config(&c);
  c.network.gait_clock = true;
  c.mean_head_init_scale = 1.0f;
  c.ppo.learning_rate = 1e-3;
  const auto off = fresh_dir("symmetry_off"), on = fresh_dir("symmetry_on");
  train(c, off, false);
  c.ppo.symmetry_loss_weight = 10.0;
  train(c, on, false);
  const double asym_off = humanoid_asymmetry(off / "policy.ckpt"), asym_on = humanoid_asymmetry(on / "policy.ckpt");
  std::cerr << "humanoid symmetry: rms asymmetry " << asym_off << " without the loss, " << asym_on << " with it\n";
  EXPECT_LT(asym_on, 0.5 * asym_off);
  const LogTable log = read_training_log(on / "log.csv");
  EXPECT_GT(log.rows.back()[log.column("symmetry_loss")], 0.0);
}

TEST(PpoTrainer, ADivergingRunStopsAndKeepsTheLastGoodCheckpoint) {
  const auto dir = fresh_dir("diverge");
  TrainConfig c = tiny(1, 1);
  train(c, dir, false);
  const std::string good = read_file(dir / "policy.ckpt");
  c.iterations = 6;
  c.ppo.learning_rate = 1e12;  // Adam steps of 1e12 blow the weights up within an update or two
  EXPECT_THROW(train(c, dir, true), TrainingDiverged);
  // the checkpoint on disk is one that was written before the divergence, and loads
  const CheckpointMeta meta = read_checkpoint_meta(dir / "policy.ckpt");
  EXPECT_GE(meta.steps, 8 * 8);
  for (float x : outputs(dir / "policy.ckpt")) EXPECT_TRUE(std::isfinite(x));
  (void)good;
}

}  // namespace
}  // namespace unipoint
