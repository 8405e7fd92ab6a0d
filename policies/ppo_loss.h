#pragma once
// The arithmetic of one PPO minibatch (clipped surrogate, clipped value loss, entropy of the
// diagonal Gaussian, the KL estimate) and rsl_rl's adaptive learning-rate rule. Torch-free: the
// trainer calls the tensor form in policies/ppo_loss_torch.h; ppo_loss_values() runs that same
// code on plain vectors, so tests check the trainer's formulas without including torch.

#include <vector>

#include "policies/train_config.h"

namespace unipoint {

// B samples of D action dimensions, row-major.
struct PpoLossBatch {
  int batch = 0, action_dim = 0;
  std::vector<float> actions;                 // B x D, drawn during the rollout
  std::vector<float> mean, log_std;           // B x D, the current policy's Gaussian
  std::vector<float> old_mean, old_log_std;   // B x D, the rollout policy's
  std::vector<float> old_log_prob;            // B, log-density of `actions` under the rollout policy
  std::vector<float> value, old_value;        // B, the current critic; the rollout's
  std::vector<float> returns, advantages;     // B, the value target; (normalized) advantages
};

struct PpoLossValues {
  double surrogate = 0;      // -mean(min(r A, clip(r, 1 -+ c) A)), r the probability ratio
  double value = 0;          // mean squared error to the return, clipped as PPO2 when configured
  double entropy = 0;        // mean over samples of the Gaussian's entropy (nats)
  double total = 0;          // surrogate + value_loss_coef value - entropy_coef entropy
  double approx_kl = 0;      // mean KL(old || current), the closed form for diagonal Gaussians
  double clip_fraction = 0;  // share of samples with |r - 1| > clip_range
};

// The losses the trainer would compute on `batch` (throws std::invalid_argument on sizes that do
// not match batch x action_dim).
PpoLossValues ppo_loss_values(const PpoLossBatch& batch, const PpoConfig& ppo);

// rsl_rl's rule, applied after every minibatch: divide the rate by 1.5 when the KL exceeds twice
// the desired KL, multiply by 1.5 when it is below half of it (and positive), within
// [min_learning_rate, max_learning_rate]. Returns the new rate.
double adapt_learning_rate(double learning_rate, double kl, const PpoConfig& ppo);

}  // namespace unipoint
