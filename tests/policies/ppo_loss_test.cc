// PPO's minibatch losses (policies/ppo_loss.h) on fixed values, against numbers worked out by hand
// here. ppo_loss_values() runs the tensor code the trainer runs, so this file needs no torch.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "policies/ppo_loss.h"

namespace unipoint {
namespace {

const double kHalfLog2Pi = 0.5 * std::log(2.0 * M_PI);

// One-dimensional samples whose current policy is N(0, 1) at action 0 (log-density
// -0.5 log 2 pi), with the rollout's log-density set so that the probability ratio is `ratio`.
// Values are all 0 (no value loss) unless a test sets them.
PpoLossBatch ratio_batch(const std::vector<double>& ratios, const std::vector<float>& advantages) {
  PpoLossBatch b;
  b.batch = static_cast<int>(ratios.size());
  b.action_dim = 1;
  for (double r : ratios) {
    b.actions.push_back(0.0f);
    b.mean.push_back(0.0f);
    b.log_std.push_back(0.0f);
    b.old_mean.push_back(0.0f);
    b.old_log_std.push_back(0.0f);
    b.old_log_prob.push_back(static_cast<float>(-kHalfLog2Pi - std::log(r)));
    b.value.push_back(0.0f);
    b.old_value.push_back(0.0f);
    b.returns.push_back(0.0f);
  }
  b.advantages = advantages;
  return b;
}

PpoConfig paper() { return PpoConfig{}; }  // clip_range 0.2, value clipping on

TEST(PpoLoss, TheSurrogateClipsTheRatioOnlyWhereThatIsPessimistic) {
  const PpoConfig ppo = paper();
  // ratio 1.3, advantage +1: min(1.3, clip 1.2) = 1.2 -> loss -1.2
  EXPECT_NEAR(ppo_loss_values(ratio_batch({1.3}, {1.0f}), ppo).surrogate, -1.2, 1e-6);
  // ratio 0.7, advantage -1: min(-0.7, -clip 0.8) = -0.8 -> loss 0.8
  EXPECT_NEAR(ppo_loss_values(ratio_batch({0.7}, {-1.0f}), ppo).surrogate, 0.8, 1e-6);
  // the other two signs keep the unclipped ratio: 1.3 with A = -1 -> min(-1.3, -1.2) = -1.3;
  // 0.7 with A = +1 -> min(0.7, 0.8) = 0.7
  EXPECT_NEAR(ppo_loss_values(ratio_batch({1.3}, {-1.0f}), ppo).surrogate, 1.3, 1e-6);
  EXPECT_NEAR(ppo_loss_values(ratio_batch({0.7}, {1.0f}), ppo).surrogate, -0.7, 1e-6);
  // inside the clip range nothing is clipped: ratio 1.1, A = 2 -> -2.2
  EXPECT_NEAR(ppo_loss_values(ratio_batch({1.1}, {2.0f}), ppo).surrogate, -2.2, 1e-6);
  // a batch averages: (1.2 - 0.8 - 1.3 + 0.7 + 2.2) / 5 = 0.4 -> loss -0.4; 4 of 5 ratios are
  // outside [0.8, 1.2]
  const PpoLossValues v =
      ppo_loss_values(ratio_batch({1.3, 0.7, 1.3, 0.7, 1.1}, {1.0f, -1.0f, -1.0f, 1.0f, 2.0f}), ppo);
  EXPECT_NEAR(v.surrogate, -0.4, 1e-6);
  EXPECT_NEAR(v.clip_fraction, 0.8, 1e-6);
  // a wider clip range leaves 1.3 and 0.7 alone
  PpoConfig wide = ppo;
  wide.clip_range = 0.5;
  EXPECT_NEAR(ppo_loss_values(ratio_batch({1.3}, {1.0f}), wide).surrogate, -1.3, 1e-6);
  EXPECT_NEAR(ppo_loss_values(ratio_batch({1.3}, {1.0f}), wide).clip_fraction, 0.0, 0.0);
}

TEST(PpoLoss, TheClippedValueLossTakesTheLargerOfTheTwoErrors) {
  PpoConfig ppo = paper();
  // (value, rollout value, return) per sample
  auto value_loss = [&](float value, float old_value, float ret) {
    PpoLossBatch b = ratio_batch({1.0}, {0.0f});
    b.value = {value};
    b.old_value = {old_value};
    b.returns = {ret};
    return ppo_loss_values(b, ppo).value;
  };
  // moved 0.5 towards the return 2: unclipped (1.5 - 2)^2 = 0.25, clipped to 1.2: 0.64 -> 0.64
  EXPECT_NEAR(value_loss(1.5f, 1.0f, 2.0f), 0.64, 1e-6);
  // overshot past the return 1: unclipped (2.5 - 1)^2 = 2.25, clipped to 1.2: 0.04 -> 2.25
  EXPECT_NEAR(value_loss(2.5f, 1.0f, 1.0f), 2.25, 1e-6);
  // inside the clip range both are (1.1 - 2)^2 = 0.81
  EXPECT_NEAR(value_loss(1.1f, 1.0f, 2.0f), 0.81, 1e-6);
  // without clipping: the plain squared error
  ppo.clip_value_loss = false;
  EXPECT_NEAR(value_loss(1.5f, 1.0f, 2.0f), 0.25, 1e-6);
}

TEST(PpoLoss, EntropyAndKlAreTheDiagonalGaussiansClosedForms) {
  const PpoConfig ppo = paper();
  // 2 action dims, log-std (0, -1): entropy sum of 0.5 log(2 pi e sigma^2) = 2 (0.5 + 0.5 log 2 pi) - 1
  PpoLossBatch b;
  b.batch = 1;
  b.action_dim = 2;
  b.actions = {0.0f, 0.0f};
  b.mean = {0.5f, 0.0f};
  b.log_std = {static_cast<float>(std::log(2.0)), -1.0f};
  b.old_mean = {0.0f, 0.0f};
  b.old_log_std = {0.0f, -1.0f};
  b.old_log_prob = {0.0f};
  b.value = b.old_value = b.returns = b.advantages = {0.0f};
  const PpoLossValues v = ppo_loss_values(b, ppo);
  const double entropy = (std::log(2.0) + 0.5 + kHalfLog2Pi) + (-1.0 + 0.5 + kHalfLog2Pi);
  EXPECT_NEAR(v.entropy, entropy, 1e-6);
  // KL(N(0, 1) || N(0.5, 2^2)) = log 2 + (1 + 0.25) / 8 - 0.5 = 0.349397; the second dimension is
  // the same Gaussian in both (0)
  EXPECT_NEAR(v.approx_kl, std::log(2.0) + 1.25 / 8.0 - 0.5, 1e-6);
  // total = surrogate + value_loss_coef value - entropy_coef entropy (value 0 here)
  EXPECT_NEAR(v.total, v.surrogate + ppo.value_loss_coef * v.value - ppo.entropy_coef * v.entropy, 1e-6);
  // an unchanged policy has KL 0 and ratio 1
  const PpoLossValues same = ppo_loss_values(ratio_batch({1.0, 1.0}, {1.0f, -1.0f}), ppo);
  EXPECT_NEAR(same.approx_kl, 0.0, 1e-7);
  EXPECT_NEAR(same.surrogate, 0.0, 1e-6);
  EXPECT_EQ(same.clip_fraction, 0.0);
}

TEST(PpoLoss, SizesThatDoNotMatchAreErrors) {
  PpoLossBatch b = ratio_batch({1.0, 1.0}, {1.0f});  // 2 samples, 1 advantage
  try {
    ppo_loss_values(b, paper());
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("advantages"), std::string::npos) << e.what();
  }
}

TEST(PpoLoss, AdaptiveLearningRateFollowsRslRl) {
  PpoConfig ppo = paper();
  ppo.desired_kl = 0.01;
  ppo.min_learning_rate = 1e-5;
  ppo.max_learning_rate = 1e-2;
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1e-3, 0.03, ppo), 1e-3 / 1.5);   // KL > 2 x desired
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1e-3, 0.004, ppo), 1e-3 * 1.5);  // KL < desired / 2
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1e-3, 0.01, ppo), 1e-3);         // in between: kept
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1e-3, 0.02, ppo), 1e-3);         // the bounds are strict
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1e-3, 0.005, ppo), 1e-3);
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1e-3, 0.0, ppo), 1e-3);          // KL 0: no information
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1.2e-5, 1.0, ppo), 1e-5);        // floor
  EXPECT_DOUBLE_EQ(adapt_learning_rate(8e-3, 1e-4, ppo), 1e-2);         // ceiling
}

}  // namespace
}  // namespace unipoint
