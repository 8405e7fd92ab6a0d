// PPO's minibatch losses (policies/ppo_loss.h, policies/ppo_loss_torch.h).

#include "policies/ppo_loss.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "policies/ppo_loss_torch.h"

namespace unipoint {

PpoLossTerms ppo_loss_terms(const PpoMinibatch& mb, const PpoConfig& ppo) {
  // The order in which these tensors are made is the order of the autograd nodes, which sets the
  // order the gradients into log_std are summed in: keep it, or the weights change in their low
  // bits from one version to the next.
  PpoLossTerms t;
  const torch::Tensor z = (mb.actions - mb.mean) * (-mb.log_std).exp();
  const torch::Tensor log_prob = gaussian_log_prob(z, mb.log_std);
  t.entropy = (mb.log_std + 0.5 + kHalfLog2Pi).sum(1).mean();
  {
    // KL(old || new) of diagonal Gaussians: log(s/s_old) + (s_old^2 + (m_old - m)^2) / (2 s^2) - 1/2
    torch::NoGradGuard no_grad;
    const torch::Tensor var = (2 * mb.log_std).exp();
    t.approx_kl = (mb.log_std - mb.old_log_std +
                   ((2 * mb.old_log_std).exp() + (mb.old_mean - mb.mean).pow(2)) / (2 * var) - 0.5)
                      .sum(1).mean().item<double>();
  }
  t.ratio = (log_prob - mb.old_log_prob).exp();
  const torch::Tensor& A = mb.advantages;
  t.surrogate =
      -torch::min(t.ratio * A, t.ratio.clamp(1 - ppo.clip_range, 1 + ppo.clip_range) * A).mean();
  if (ppo.clip_value_loss) {
    // PPO2: the value may move at most clip_range from the rollout's; the larger loss counts
    const torch::Tensor clipped =
        mb.old_value + (mb.value - mb.old_value).clamp(-ppo.clip_range, ppo.clip_range);
    t.value = torch::max((mb.value - mb.returns).pow(2), (clipped - mb.returns).pow(2)).mean();
  } else {
    t.value = (mb.value - mb.returns).pow(2).mean();
  }
  t.total = t.surrogate + ppo.value_loss_coef * t.value - ppo.entropy_coef * t.entropy;
  return t;
}

double clip_fraction(const torch::Tensor& ratio, const PpoConfig& ppo) {
  torch::NoGradGuard no_grad;
  return ((ratio - 1.0).abs() > ppo.clip_range).to(torch::kFloat32).mean().item<double>();
}

double adapt_learning_rate(double learning_rate, double kl, const PpoConfig& ppo) {
  if (kl > 2.0 * ppo.desired_kl) return std::max(ppo.min_learning_rate, learning_rate / 1.5);
  if (kl < 0.5 * ppo.desired_kl && kl > 0) return std::min(ppo.max_learning_rate, learning_rate * 1.5);
  return learning_rate;
}

namespace {

torch::Tensor tensor_of(const std::vector<float>& v, std::size_t expected, const char* name,
                        std::vector<std::int64_t> shape) {
  if (v.size() != expected)
    throw std::invalid_argument(std::string("ppo_loss_values: '") + name + "' holds " +
                                std::to_string(v.size()) + " values, expected " +
                                std::to_string(expected));
  return torch::tensor(v, torch::kFloat32).reshape(shape);
}

}  // namespace

PpoLossValues ppo_loss_values(const PpoLossBatch& b, const PpoConfig& ppo) {
  if (b.batch < 1 || b.action_dim < 1)
    throw std::invalid_argument("ppo_loss_values: batch and action_dim must be >= 1");
  const auto B = static_cast<std::size_t>(b.batch), BD = B * static_cast<std::size_t>(b.action_dim);
  const std::vector<std::int64_t> rows{b.batch, b.action_dim}, flat{b.batch};
  PpoMinibatch mb;
  mb.actions = tensor_of(b.actions, BD, "actions", rows);
  mb.mean = tensor_of(b.mean, BD, "mean", rows);
  mb.log_std = tensor_of(b.log_std, BD, "log_std", rows);
  mb.old_mean = tensor_of(b.old_mean, BD, "old_mean", rows);
  mb.old_log_std = tensor_of(b.old_log_std, BD, "old_log_std", rows);
  mb.old_log_prob = tensor_of(b.old_log_prob, B, "old_log_prob", flat);
  mb.value = tensor_of(b.value, B, "value", flat);
  mb.old_value = tensor_of(b.old_value, B, "old_value", flat);
  mb.returns = tensor_of(b.returns, B, "returns", flat);
  mb.advantages = tensor_of(b.advantages, B, "advantages", flat);
  const PpoLossTerms t = ppo_loss_terms(mb, ppo);
  PpoLossValues v;
  v.surrogate = t.surrogate.item<double>();
  v.value = t.value.item<double>();
  v.entropy = t.entropy.item<double>();
  v.total = t.total.item<double>();
  v.approx_kl = t.approx_kl;
  v.clip_fraction = clip_fraction(t.ratio, ppo);
  return v;
}

}  // namespace unipoint
