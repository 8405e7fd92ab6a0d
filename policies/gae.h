#pragma once
// Generalized advantage estimation over one rollout of T steps x N environments (row t*N + n).
// `done` marks a step after which the episode ended (the next value belongs to a new episode);
// time-outs are handled by the caller adding gamma * V(s_t) to the reward of that step (the
// truncated episode's continuation value), as legged_gym and rsl_rl do.

#include <cstdint>
#include <span>
#include <vector>

namespace unipoint {

struct AdvantageBatch {
  std::vector<float> advantages;  // (T*N)
  std::vector<float> returns;     // (T*N) advantages + values: the value target
};

AdvantageBatch compute_gae(std::span<const float> rewards, std::span<const float> values,
                           std::span<const std::uint8_t> done, std::span<const float> last_values,
                           int steps, int envs, double gamma, double lambda);

}  // namespace unipoint
