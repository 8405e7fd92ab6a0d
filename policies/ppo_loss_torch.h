#pragma once
// Tensor form of policies/ppo_loss.h, for the policies/*.cc files that already use torch (the
// trainer, ppo_loss.cc). Not for tests or other folders: it includes torch.

#include <torch/torch.h>

#include <cmath>

#include "policies/train_config.h"

namespace unipoint {

inline const double kHalfLog2Pi = 0.5 * std::log(2.0 * M_PI);

// Log-density [B] of a diagonal Gaussian at the point whose standardized offset is z = (a - mean)
// / std [B, D]: the rollout knows z (its noise), the loss recomputes it from the stored action.
inline torch::Tensor gaussian_log_prob(const torch::Tensor& z, const torch::Tensor& log_std) {
  return (-0.5 * z * z - log_std - kHalfLog2Pi).sum(1);
}

// One minibatch: [B, D] and [B] tensors; mean, log_std and value carry the gradient.
struct PpoMinibatch {
  torch::Tensor actions, mean, log_std, old_mean, old_log_std;  // [B, D]
  torch::Tensor old_log_prob, value, old_value, returns, advantages;  // [B]
};

struct PpoLossTerms {
  torch::Tensor surrogate, value, entropy, total;  // scalars, differentiable
  torch::Tensor ratio;                             // [B], for the clip fraction
  double approx_kl = 0;                            // computed without gradient
};

PpoLossTerms ppo_loss_terms(const PpoMinibatch& mb, const PpoConfig& ppo);

// Share of samples whose ratio left [1 - clip_range, 1 + clip_range].
double clip_fraction(const torch::Tensor& ratio, const PpoConfig& ppo);

}  // namespace unipoint
