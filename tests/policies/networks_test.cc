// The networks: shapes, masking, log-std clipping, attention kernels against naive references,
// counting against hand-derivable sizes, checkpoints. The one test file that includes torch.

#include "policies/networks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "policies/network_policy.h"

namespace unipoint {
namespace {

// A batch with every field filled from `seed` and the first `valid` tokens per env valid.
Observation random_observation(int batch, int num_tokens, int valid, std::uint64_t seed) {
  Observation obs;
  obs.allocate(batch, kAllObsFields, num_tokens);
  RandomEngine rng = make_stream(seed, 0, 0, StreamPurpose::kGeneric);
  for (int i = 0; i < kNumObsFields; ++i)
    for (float& v : obs.field(static_cast<ObsField>(i)).data)
      v = static_cast<float>(uniform(rng, -1.0, 1.0));
  for (float& v : obs.depth.data) v = static_cast<float>(uniform(rng, 0.2, 3.0));
  for (int b = 0; b < batch; ++b)
    for (int n = 0; n < num_tokens; ++n) obs.token_mask.data[b * num_tokens + n] = n < valid ? 1.0f : 0.0f;
  return obs;
}

std::vector<float> mean_actions(NetworkPolicy& p, const Observation& obs) {
  ActionBatch out;
  const PolicyResult r = p.act_mean(obs, &out);
  EXPECT_TRUE(r.ok()) << r.message;
  return out.actions.data;
}

TEST(Networks, EveryKindMapsABatchToMeansLogStdsAndValues) {
  for (const auto& kind : network_kinds()) {
    NetworkConfig config;
    config.kind = kind.kind;
    NetworkPolicy policy(config, 3);
    const int n = policy.inputs().num_tokens;
    const Observation obs = random_observation(3, n, n / 2, 5);
    ActionBatch out;
    const PolicyResult r = policy.act_mean(obs, &out);
    ASSERT_TRUE(r.ok()) << kind.name << ": " << r.message;
    EXPECT_EQ(out.actions.shape, (std::vector<std::int64_t>{3, kNumActions})) << kind.name;
    EXPECT_EQ(policy.log_std(obs).shape, (std::vector<std::int64_t>{3, kNumActions}));
    EXPECT_EQ(policy.value(obs).shape, (std::vector<std::int64_t>{3}));
    // different environments get different actions
    EXPECT_NE(std::vector<float>(out.actions.data.begin(), out.actions.data.begin() + 23),
              std::vector<float>(out.actions.data.begin() + 23, out.actions.data.begin() + 46))
        << kind.name;
  }
}

TEST(Networks, BatchOneEigenForwardMatchesTheTorchModule) {
  for (NetworkKind kind : {NetworkKind::kUniPoint, NetworkKind::kUniPointVoxel005}) {
    NetworkConfig config;
    config.kind = kind;
    NetworkPolicy policy(config, 13);
    const int n = policy.inputs().num_tokens;
    for (const int valid : {n, n / 3, 0}) {
      const Observation obs = random_observation(1, n, valid, 100 + valid);
      policy.set_fast_path(false);
      const std::vector<float> torch_out = mean_actions(policy, obs);
      policy.set_fast_path(true);
      const std::vector<float> fast_out = mean_actions(policy, obs);
      ASSERT_EQ(fast_out.size(), torch_out.size());
      for (std::size_t i = 0; i < fast_out.size(); ++i)
        EXPECT_NEAR(fast_out[i], torch_out[i], 2e-5) << network_kind_info(kind).name << " " << i;
    }
    // weights changed in place (an optimizer step) are picked up
    const Observation obs = random_observation(1, n, n / 2, 1);
    const std::vector<float> before = mean_actions(policy, obs);
    {
      torch::NoGradGuard no_grad;
      for (auto& p : policy.module().named_parameters())
        if (p.key() == "mean_head.bias") p.value().add_(0.25);
    }
    const std::vector<float> after = mean_actions(policy, obs);
    for (std::size_t i = 0; i < after.size(); ++i) EXPECT_NEAR(after[i], before[i] + 0.25f, 1e-5);
  }
}

TEST(Networks, WrongObservationShapeIsAnErrorResultNamingTheField) {
  NetworkPolicy policy({}, 1);
  Observation obs = random_observation(2, 300, 100, 1);
  ActionBatch out;
  const PolicyResult r = policy.act_mean(obs, &out);
  EXPECT_EQ(r.status, PolicyStatus::kError);
  EXPECT_NE(r.message.find("'tokens': expected [2, 400, 4], got [2, 300, 4]"), std::string::npos)
      << r.message;
}

// The rollout acts for all its environments in one batch and the bench for one at a time: an
// environment's action must not depend on the others in its batch (no layer mixes samples).
// Every kind's actions for a batch of 4 equal those of its two halves run apart.
TEST(Networks, EveryKindActsOnEachSampleOfABatchAlone) {
  for (const auto& kind : network_kinds()) {
    NetworkConfig config;
    config.kind = kind.kind;
    NetworkPolicy policy(config, 3);
    const int n = policy.inputs().num_tokens;
    const Observation first = random_observation(2, n, n / 2, 21);
    const Observation second = random_observation(2, n, n / 3, 22);
    Observation both;
    both.allocate(4, kAllObsFields, n);
    for (int i = 0; i < kNumObsFields; ++i) {
      const auto f = static_cast<ObsField>(i);
      std::vector<float>& d = both.field(f).data;
      const std::vector<float>& a = first.field(f).data;
      const std::vector<float>& b = second.field(f).data;
      ASSERT_EQ(d.size(), a.size() + b.size());
      std::copy(a.begin(), a.end(), d.begin());
      std::copy(b.begin(), b.end(), d.begin() + static_cast<std::ptrdiff_t>(a.size()));
    }
    std::vector<float> apart = mean_actions(policy, first);
    const std::vector<float> rest = mean_actions(policy, second);
    apart.insert(apart.end(), rest.begin(), rest.end());
    const std::vector<float> together = mean_actions(policy, both);
    ASSERT_EQ(together.size(), apart.size()) << kind.name;
    float worst = 0.0f;
    for (std::size_t k = 0; k < apart.size(); ++k) worst = std::max(worst, std::abs(together[k] - apart[k]));
    EXPECT_LT(worst, 1e-5f) << kind.name;
    EXPECT_NE(std::vector<float>(together.begin(), together.begin() + 23),
              std::vector<float>(together.begin() + 46, together.begin() + 69))
        << kind.name << ": the halves must differ for the test to mean anything";
  }
}

TEST(Networks, MaskedTokensDoNotChangeTheOutput) {
  for (NetworkKind kind : {NetworkKind::kUniPoint, NetworkKind::kUniPointSoftmax, NetworkKind::kConcat}) {
    NetworkConfig config;
    config.kind = kind;
    NetworkPolicy policy(config, 7);
    for (const int batch : {2, 1}) {
    Observation obs = random_observation(batch, kNumTokens, 150, 11);
    const std::vector<float> before = mean_actions(policy, obs);
    // scramble every padded token, NaN included
    for (int b = 0; b < batch; ++b)
      for (int n = 150; n < kNumTokens; ++n)
        for (int c = 0; c < kTokenDim; ++c)
          obs.tokens.data[(b * kNumTokens + n) * kTokenDim + c] =
              (n % 7 == 0) ? std::nanf("") : static_cast<float>(n * 0.37 - c);
    EXPECT_EQ(mean_actions(policy, obs), before) << network_kind_info(kind).name;
    // whereas moving one valid token does change it (the test can fail)
    obs.tokens.data[0] += 0.5f;
    EXPECT_NE(mean_actions(policy, obs), before) << network_kind_info(kind).name;
    }
  }
}

TEST(Networks, AllTokensMaskedGivesFiniteActions) {
  NetworkPolicy policy({}, 2);
  Observation obs = random_observation(1, kNumTokens, 0, 3);
  ActionBatch out;
  EXPECT_TRUE(policy.act_mean(obs, &out).ok());
}

TEST(Networks, LogStdIsClippedToMinus6And2) {
  for (LogStdMode mode : {LogStdMode::kStateIndependent, LogStdMode::kStateDependent}) {
    NetworkConfig config;
    config.kind = NetworkKind::kBlind;
    config.log_std = mode;
    NetworkPolicy policy(config, 1);
    const Observation obs = random_observation(2, kNumTokens, 10, 2);
    for (const float raw : {9.0f, -15.0f, 0.5f}) {
      torch::NoGradGuard no_grad;
      for (auto& p : policy.module().named_parameters()) {
        if (p.key() == "log_std") p.value().fill_(raw);
        if (p.key() == "log_std_head.weight") p.value().zero_();
        if (p.key() == "log_std_head.bias") p.value().fill_(raw);
      }
      const float want = std::clamp(raw, kLogStdMin, kLogStdMax);
      for (const float v : policy.log_std(obs).data) ASSERT_EQ(v, want);
    }
  }
}

// phi(x) = elu(x) + 1
double phi(double x) { return x > 0 ? x + 1.0 : std::exp(x); }

TEST(Networks, LinearAttentionEqualsTheNaiveQuadraticKernel) {
  torch::manual_seed(4);
  const int b = 2, h = 3, n = 9, d = 5;
  const torch::Tensor q = torch::randn({b, h, n, d}), k = torch::randn({b, h, n, d}),
                      v = torch::randn({b, h, n, d});
  torch::Tensor mask = torch::ones({b, n});
  mask[0][2] = 0;
  mask[1][0] = 0;
  mask[1][8] = 0;
  const torch::Tensor got = nets::linear_attention(q, k, v, mask);
  auto Q = q.accessor<float, 4>(), K = k.accessor<float, 4>(), V = v.accessor<float, 4>();
  auto M = mask.accessor<float, 2>();
  auto G = got.accessor<float, 4>();
  for (int bi = 0; bi < b; ++bi)
    for (int hi = 0; hi < h; ++hi)
      for (int i = 0; i < n; ++i) {
        // O(N^2): sim(q_i, k_j) = phi(q_i) . phi(k_j) over valid j
        std::vector<double> num(d, 0.0);
        double den = 0;
        for (int j = 0; j < n; ++j) {
          if (M[bi][j] < 0.5f) continue;
          double sim = 0;
          for (int c = 0; c < d; ++c) sim += phi(Q[bi][hi][i][c]) * phi(K[bi][hi][j][c]);
          den += sim;
          for (int c = 0; c < d; ++c) num[c] += sim * V[bi][hi][j][c];
        }
        for (int c = 0; c < d; ++c) ASSERT_NEAR(G[bi][hi][i][c], num[c] / den, 1e-5);
      }
}

TEST(Networks, SoftmaxAttentionEqualsTheNaiveReference) {
  torch::manual_seed(5);
  const int b = 1, h = 2, n = 7, d = 4;
  const torch::Tensor q = torch::randn({b, h, n, d}), k = torch::randn({b, h, n, d}),
                      v = torch::randn({b, h, n, d});
  torch::Tensor mask = torch::ones({b, n});
  mask[0][3] = 0;
  const torch::Tensor got = nets::softmax_attention(q, k, v, mask);
  auto Q = q.accessor<float, 4>(), K = k.accessor<float, 4>(), V = v.accessor<float, 4>();
  auto G = got.accessor<float, 4>();
  for (int hi = 0; hi < h; ++hi)
    for (int i = 0; i < n; ++i) {
      std::vector<double> w(n, 0.0);
      double z = 0;
      for (int j = 0; j < n; ++j) {
        if (j == 3) continue;
        double s = 0;
        for (int c = 0; c < d; ++c) s += Q[0][hi][i][c] * K[0][hi][j][c];
        w[j] = std::exp(s / std::sqrt(d));
        z += w[j];
      }
      for (int c = 0; c < d; ++c) {
        double o = 0;
        for (int j = 0; j < n; ++j) o += w[j] / z * V[0][hi][j][c];
        ASSERT_NEAR(G[0][hi][i][c], o, 1e-5);
      }
    }
}

TEST(Networks, CountingMatchesHandDerivedSizes) {
  // a two-layer MLP: parameters and multiply-accumulates by hand
  nets::Mlp mlp(10, std::vector<std::int64_t>{20, 5}, false);
  std::int64_t params = 0;
  for (const auto& p : mlp->parameters()) params += p.numel();
  EXPECT_EQ(params, 10 * 20 + 20 + 20 * 5 + 5);
  nets::MacCounter counter;
  nets::active_mac_counter() = &counter;
  mlp->forward(torch::zeros({3, 10}));
  nets::active_mac_counter() = nullptr;
  EXPECT_EQ(counter.total, 3.0 * (10 * 20 + 20 * 5));

  // UniPoint's blocks: the proprio path is 378 -> 512 -> 512
  const NetworkStats s = network_stats({});
  bool found = false;
  for (const auto& block : s.blocks) {
    if (block.name != "proprio") continue;
    found = true;
    EXPECT_EQ(block.params, 378 * 512 + 512 + 512 * 512 + 512);
    EXPECT_EQ(block.macs, 378.0 * 512 + 512.0 * 512);
  }
  EXPECT_TRUE(found);
  // linear attention is linear in N: the 0.05 m variant (8x tokens) costs 8x in the point path
  NetworkConfig fine;
  fine.kind = NetworkKind::kUniPointVoxel005;
  const NetworkStats f = network_stats(fine);
  EXPECT_EQ(f.actor_params, s.actor_params);
  auto block_macs = [](const NetworkStats& st, const std::string& name) {
    for (const auto& bl : st.blocks)
      if (bl.name == name) return bl.macs;
    return -1.0;
  };
  EXPECT_DOUBLE_EQ(block_macs(f, "points"), 8 * block_macs(s, "points"));
}

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("unipoint_ckpt_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(CheckpointTest, SaveLoadGivesIdenticalOutputsAndKeepsMetadata) {
  for (NetworkKind kind : {NetworkKind::kUniPoint, NetworkKind::kDepthCnn}) {
    NetworkConfig config;
    config.kind = kind;
    config.log_std = LogStdMode::kStateDependent;
    NetworkPolicy policy(config, 21);
    const Observation obs = random_observation(2, kNumTokens, 200, 8);
    CheckpointMeta meta;
    meta.steps = 123456;
    meta.wall_time_s = 3600.5;
    meta.machine = "testhost";
    meta.seed = 99;
    meta.git_commit = "abc123";
    const auto path = dir_ / "p.ckpt";
    policy.save_checkpoint(path, meta);
    auto loaded = NetworkPolicy::load_checkpoint(path, kind);
    EXPECT_EQ(mean_actions(*loaded, obs), mean_actions(policy, obs));
    EXPECT_EQ(loaded->log_std(obs).data, policy.log_std(obs).data);
    EXPECT_EQ(loaded->value(obs).data, policy.value(obs).data);
    EXPECT_EQ(loaded->meta().steps, 123456);
    EXPECT_EQ(loaded->meta().machine, "testhost");
    EXPECT_EQ(loaded->meta().git_commit, "abc123");
    EXPECT_EQ(loaded->meta().seed, 99u);
    EXPECT_EQ(loaded->meta().network, network_kind_info(kind).name);
    EXPECT_EQ(loaded->config().log_std, LogStdMode::kStateDependent);
    // a fresh network of the same kind differs (so the equality above is not vacuous)
    NetworkPolicy other(config, 22);
    EXPECT_NE(mean_actions(other, obs), mean_actions(policy, obs));
  }
}

TEST_F(CheckpointTest, AnotherKindOrSpecVersionIsAClearError) {
  NetworkConfig blind;
  blind.kind = NetworkKind::kBlind;
  const auto path = dir_ / "blind.ckpt";
  NetworkPolicy(blind, 1).save_checkpoint(path, {});
  try {
    NetworkPolicy::load_checkpoint(path, NetworkKind::kUniPoint);
    FAIL() << "loaded a blind checkpoint as unipoint";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("holds network 'blind', expected 'unipoint'"),
              std::string::npos)
        << e.what();
  }
  // rewrite the metadata with another spec version
  torch::serialize::InputArchive in;
  in.load_from(path.string());
  c10::IValue meta;
  in.read("unipoint_meta", meta);
  std::string text = meta.toStringRef();
  const std::string key = "\"obs_spec_version\":" + std::to_string(kObservationSpecVersion);
  ASSERT_NE(text.find(key), std::string::npos) << text;
  text.replace(text.find(key), key.size(), "\"obs_spec_version\":999");
  torch::serialize::OutputArchive out;
  out.write("unipoint_meta", c10::IValue(text));
  NetworkPolicy(blind, 1).module().save(out);
  const auto old_spec = dir_ / "old_spec.ckpt";
  out.save_to(old_spec.string());
  try {
    NetworkPolicy::load_checkpoint(old_spec);
    FAIL() << "loaded a checkpoint of another observation spec";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("observation spec version 999"), std::string::npos)
        << e.what();
  }
  // and a file that is no checkpoint at all
  const auto junk = dir_ / "junk.ckpt";
  std::ofstream(junk) << "not a checkpoint";
  EXPECT_THROW(NetworkPolicy::load_checkpoint(junk), std::runtime_error);
}

TEST_F(CheckpointTest, TheGaitClockIsReadOnlyByAClockedNetworkAndSurvivesACheckpoint) {
  NetworkConfig plain, clocked;
  plain.kind = clocked.kind = NetworkKind::kBlind;
  clocked.gait_clock = true;
  NetworkPolicy without(plain, 4), with(clocked, 4);
  EXPECT_FALSE(without.inputs().fields & field_bit(ObsField::kGaitClock));
  EXPECT_TRUE(with.inputs().fields & field_bit(ObsField::kGaitClock));
  EXPECT_EQ(with.module().proprio_input_dim(), without.module().proprio_input_dim() + kGaitClockDim);
  Observation obs = random_observation(2, kNumTokens, 0, 6);
  const std::vector<float> a = mean_actions(with, obs);
  const std::vector<float> a_plain = mean_actions(without, obs);
  const FloatTensor v = with.value(obs);
  obs.gait_clock.data = {0.0f, 1.0f, 1.0f, 0.0f};  // other phases: the clocked network answers
  EXPECT_NE(mean_actions(with, obs), a);
  EXPECT_NE(with.value(obs).data, v.data);
  EXPECT_EQ(mean_actions(without, obs), a_plain);   // the plain one does not read it
  // a checkpoint records the clock and loads back the same network
  const auto path = dir_ / "clocked.ckpt";
  with.save_checkpoint(path, {});
  auto loaded = NetworkPolicy::load_checkpoint(path, NetworkKind::kBlind);
  EXPECT_TRUE(loaded->meta().gait_clock);
  EXPECT_TRUE(loaded->config().gait_clock);
  EXPECT_EQ(mean_actions(*loaded, obs), mean_actions(with, obs));
}

TEST(Networks, AddingTheGaitClockToATrainedNetworkKeepsWhatItComputes) {
  NetworkConfig plain, clocked;
  plain.kind = clocked.kind = NetworkKind::kBlind;
  clocked.gait_clock = true;
  NetworkPolicy source(plain, 8), widened(clocked, 9);
  // a normalization that is not the identity, as a trained network has
  auto& s = source.module();
  s.set_normalization(torch::full({s.proprio_input_dim()}, 0.1), torch::full({s.proprio_input_dim()}, 2.0),
                      torch::full({kPrivilegedDim}, -0.2), torch::full({kPrivilegedDim}, 0.5), 5.0f);
  nets::copy_adding_gait_clock(source.module(), &widened.module());
  Observation obs = random_observation(3, kNumTokens, 0, 10);
  const std::vector<float> a_src = mean_actions(source, obs);
  const FloatTensor v_src = source.value(obs);
  for (const std::vector<float>& clock : {std::vector<float>{0, 1, 1, 0, -1, 0}, std::vector<float>{0.3f, -0.9f, 0, 0, 1, 0}}) {
    obs.gait_clock.data = clock;
    const std::vector<float> a = mean_actions(widened, obs);
    const FloatTensor v = widened.value(obs);
    ASSERT_EQ(a.size(), a_src.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], a_src[i], 1e-5) << i;
    for (std::size_t i = 0; i < v.data.size(); ++i) EXPECT_NEAR(v.data[i], v_src.data[i], 1e-4) << i;
  }
  // the clock's normalization is mean 0, std sqrt(1/2); the rest is the source's
  const torch::Tensor inv_std = widened.module().proprio_norm_inv_std();
  EXPECT_NEAR(inv_std[inv_std.size(0) - 1].item<float>(), std::sqrt(2.0f), 1e-6);
  EXPECT_NEAR(inv_std[0].item<float>(), 0.5f, 1e-6);
  // the other way round, or between kinds, is refused
  EXPECT_THROW(nets::copy_adding_gait_clock(widened.module(), &source.module()), std::runtime_error);
}

TEST(Networks, ABlindNetworkCopiedIntoAPerceptiveOneActsAsItDidUntilTrainingReachesThePerception) {
  NetworkConfig blind_config;
  blind_config.kind = NetworkKind::kBlind;
  blind_config.gait_clock = true;
  NetworkPolicy blind(blind_config, 8);
  auto& b = blind.module();
  b.set_normalization(torch::full({b.proprio_input_dim()}, 0.1), torch::full({b.proprio_input_dim()}, 2.0),
                      torch::full({kPrivilegedDim}, -0.2), torch::full({kPrivilegedDim}, 0.5), 5.0f);
  for (NetworkKind kind : {NetworkKind::kHeightSampling, NetworkKind::kDepthCnn, NetworkKind::kUniPoint,
                           NetworkKind::kConcat}) {
    const std::string name(network_kind_info(kind).name);
    NetworkConfig config = blind_config;
    config.kind = kind;
    NetworkPolicy perceptive(config, 9);
    nets::copy_blind_into_perceptive(b, &perceptive.module());
    const int n = perceptive.inputs().num_tokens;
    // two batches with the same proprioception and different perception
    const Observation seen = random_observation(3, n, n / 2, 10);
    Observation other = random_observation(3, n, n, 11);
    for (ObsField f : {ObsField::kProprioHistory, ObsField::kCommand, ObsField::kPrivileged, ObsField::kGaitClock})
      other.field(f) = seen.field(f);
    const std::vector<float> a_blind = mean_actions(blind, seen);
    const FloatTensor v_blind = blind.value(seen);
    for (const Observation* obs : {&seen, static_cast<const Observation*>(&other)}) {
      const std::vector<float> a = mean_actions(perceptive, *obs);
      ASSERT_EQ(a.size(), a_blind.size()) << name;
      for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], a_blind[i], 1e-5) << name << " " << i;
      const FloatTensor v = perceptive.value(*obs);
      for (std::size_t i = 0; i < v.data.size(); ++i) EXPECT_NEAR(v.data[i], v_blind.data[i], 1e-4) << name;
    }
    // the first gradient reaches the trunk's perception columns, not yet the encoder
    auto& m = perceptive.module();
    const nets::TorchObs input = nets::to_torch(other, perceptive.inputs().fields, n);
    const auto backward = [&] {
      m.zero_grad();
      m.actor(input).mean.square().sum().backward();
    };
    const auto encoder_gradient = [&] {  // |gradient| summed over the perception encoder
      double sum = 0;
      for (auto& p : m.named_parameters()) {
        const std::string block = p.key().substr(0, p.key().find('.'));
        const bool blind_block = block == "proprio" || block == "trunk" || block == "mean_head" ||
                                 block == "log_std" || block == "critic";
        if (!blind_block && p.value().grad().defined()) sum += p.value().grad().abs().sum().item<double>();
      }
      return sum;
    };
    backward();
    torch::Tensor trunk = m.named_parameters()["trunk.l0.weight"];
    const std::int64_t proprio_features = b.named_parameters()["trunk.l0.weight"].size(1);
    const torch::Tensor perception_grad = trunk.grad().slice(1, proprio_features).clone();
    EXPECT_GT(perception_grad.abs().sum().item<double>(), 0.0) << name;
    EXPECT_GT(trunk.grad().slice(1, 0, proprio_features).abs().sum().item<double>(), 0.0) << name;
    EXPECT_EQ(encoder_gradient(), 0.0) << name;
    // one step on those columns, and the encoder gets gradients of its own
    {
      torch::NoGradGuard no_grad;
      trunk.slice(1, proprio_features).sub_(perception_grad.sign() * 1e-2);
    }
    backward();
    EXPECT_GT(encoder_gradient(), 0.0) << name;
  }
  // a perceptive source, a blind destination, or a different clock setting is refused
  NetworkConfig height = blind_config, unclocked_height = blind_config;
  height.kind = unclocked_height.kind = NetworkKind::kHeightSampling;
  unclocked_height.gait_clock = false;
  NetworkPolicy h(height, 3), h_plain(unclocked_height, 3), blind2(blind_config, 4);
  EXPECT_THROW(nets::copy_blind_into_perceptive(h.module(), &blind2.module()), std::runtime_error);
  EXPECT_THROW(nets::copy_blind_into_perceptive(b, &blind2.module()), std::runtime_error);
  EXPECT_THROW(nets::copy_blind_into_perceptive(b, &h_plain.module()), std::runtime_error);
}

TEST(Networks, SamplingIsSeededAndItsLogProbabilityMatchesTheGaussian) {
  NetworkConfig config;
  config.kind = NetworkKind::kBlind;
  config.init_log_std = -1.0f;
  NetworkPolicy policy(config, 1);
  const Observation obs = random_observation(2, kNumTokens, 0, 4);
  ActionBatch mean, a, b;
  ASSERT_TRUE(policy.act_mean(obs, &mean).ok());
  RandomEngine r1 = make_stream(1, 0, 0, StreamPurpose::kPolicySampling);
  RandomEngine r2 = make_stream(1, 0, 0, StreamPurpose::kPolicySampling);
  ASSERT_TRUE(policy.act(obs, ActMode::kSample, &r1, &a).ok());
  ASSERT_TRUE(policy.act(obs, ActMode::kSample, &r2, &b).ok());
  EXPECT_EQ(a.actions.data, b.actions.data);
  EXPECT_NE(a.actions.data, mean.actions.data);
  for (int env = 0; env < 2; ++env) {
    double lp = 0;
    for (int j = 0; j < kNumActions; ++j) {
      const double z = (a.actions.data[env * 23 + j] - mean.actions.data[env * 23 + j]) / std::exp(-1.0);
      lp += -0.5 * z * z - (-1.0) - 0.5 * std::log(2 * M_PI);
    }
    EXPECT_NEAR(a.log_prob.data[env], lp, 1e-3);
  }
}

}  // namespace
}  // namespace unipoint
