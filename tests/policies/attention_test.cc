#include <gtest/gtest.h>

#include <random>

#include "policies/network_policy.h"

namespace unipoint {
namespace {

// Tokens scattered in front of the robot, the last `padded` of them masked out.
Observation token_observation(int padded) {
  Observation obs;
  const ObsFieldMask m = field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kCommand) |
                         field_bit(ObsField::kTokens) | field_bit(ObsField::kTokenMask);
  obs.allocate(1, m);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (float& x : obs.proprio_history.data) x = 0.1f * u(rng);
  obs.command.data = {1.0f, 0.0f, 0.0f};
  for (int t = 0; t < kNumTokens; ++t) {
    for (int k = 0; k < 3; ++k) obs.tokens.data[4 * t + k] = u(rng);
    obs.tokens.data[4 * t + 3] = static_cast<float>(t / kTokensPerFrame) / (kTokenFrames - 1);
    obs.token_mask.data[t] = t < kNumTokens - padded ? 1.0f : 0.0f;
  }
  return obs;
}

TEST(LastAttention, SoftmaxOverValidTokensOnBothForwardPaths) {
  const Observation obs = token_observation(37);
  std::vector<std::vector<float>> per_path;
  for (bool fast : {true, false}) {
    auto policy = open_policy("unipoint", 4);
    auto* net = dynamic_cast<NetworkPolicy*>(policy.get());
    ASSERT_NE(net, nullptr);
    net->set_fast_path(fast);
    ActionBatch out;
    ASSERT_TRUE(policy->act_mean(obs, &out).ok());
    per_path.push_back(policy->last_attention());
  }
  for (const auto& a : per_path) {
    ASSERT_EQ(a.size(), static_cast<std::size_t>(kNumTokens));
    double sum = 0;
    for (int t = 0; t < kNumTokens; ++t) {
      EXPECT_GE(a[t], 0.0f);
      if (t >= kNumTokens - 37) {
        EXPECT_EQ(a[t], 0.0f) << "padded token " << t;
      }
      sum += a[t];
    }
    EXPECT_NEAR(sum, 1.0, 1e-4);
  }
  // the Eigen and the torch forward agree on the weights as they do on the actions
  for (int t = 0; t < kNumTokens; ++t) EXPECT_NEAR(per_path[0][t], per_path[1][t], 1e-5) << t;
}

// last_attention() is the last act()'s, whatever else runs the network after it: the weights
// travel out of the forward with its output, not through the module (which an earlier version
// kept them in, so that log_std() replaced them; and two threads' forwards raced on them).
TEST(LastAttention, IsTheLastActsWhateverElseRunsTheNetwork) {
  auto policy = open_policy("unipoint", 4);
  auto* net = dynamic_cast<NetworkPolicy*>(policy.get());
  ASSERT_NE(net, nullptr);
  net->set_fast_path(false);
  ActionBatch out;
  ASSERT_TRUE(policy->act_mean(token_observation(37), &out).ok());
  const std::vector<float> after_act = policy->last_attention();
  ASSERT_EQ(after_act.size(), static_cast<std::size_t>(kNumTokens));
  // a forward over another observation, with tokens 200.. masked out
  net->log_std(token_observation(kNumTokens - 200));
  const std::vector<float> later = policy->last_attention();
  ASSERT_EQ(later.size(), after_act.size());
  for (int t = 0; t < kNumTokens; ++t) EXPECT_EQ(later[t], after_act[t]) << t;
  EXPECT_GT(later[250], 0.0f);  // valid in the act()'s observation, padding in log_std()'s
}

TEST(LastAttention, EmptyForPoliciesWithoutCrossAttention) {
  auto policy = open_policy("blind", 1);
  Observation obs;
  obs.allocate(1, policy->inputs().fields);
  ActionBatch out;
  ASSERT_TRUE(policy->act_mean(obs, &out).ok());
  EXPECT_TRUE(policy->last_attention().empty());
}

}  // namespace
}  // namespace unipoint
