#include "policies/gae.h"

#include <cstdint>
#include <stdexcept>

namespace unipoint {

AdvantageBatch compute_gae(std::span<const float> rewards, std::span<const float> values,
                           std::span<const std::uint8_t> done, std::span<const float> last_values,
                           int steps, int envs, double gamma, double lambda) {
  const std::size_t n = static_cast<std::size_t>(steps) * static_cast<std::size_t>(envs);
  if (rewards.size() != n || values.size() != n || done.size() != n ||
      last_values.size() != static_cast<std::size_t>(envs))
    throw std::invalid_argument("compute_gae: buffer sizes do not match " + std::to_string(steps) +
                                " steps x " + std::to_string(envs) + " environments");
  AdvantageBatch out;
  out.advantages.assign(n, 0.0f);
  out.returns.assign(n, 0.0f);
  for (int e = 0; e < envs; ++e) {
    double next_advantage = 0.0;
    double next_value = last_values[static_cast<std::size_t>(e)];
    for (int t = steps - 1; t >= 0; --t) {
      const std::size_t i = static_cast<std::size_t>(t) * envs + e;
      const double not_done = done[i] ? 0.0 : 1.0;
      const double delta = rewards[i] + gamma * next_value * not_done - values[i];
      next_advantage = delta + gamma * lambda * not_done * next_advantage;
      out.advantages[i] = static_cast<float>(next_advantage);
      out.returns[i] = static_cast<float>(next_advantage + values[i]);
      next_value = values[i];
    }
  }
  return out;
}

}  // namespace unipoint
