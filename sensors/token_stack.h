#pragma once
// The last G sampled frames as the policy's point tokens [G*K, 4] = (x, y, z, frame code) and a
// validity mask [G*K]. Each frame stays in the base frame of its own capture: the robot has no
// odometry to re-register older frames, and neither does the paper's policy. Slots are ordered
// oldest frame first; frame code = slot / (G - 1), so the oldest frame is 0 and the newest 1
// (G = 1 gives 1). Padding tokens are all zero and masked.

#include <cstdint>
#include <vector>

#include "sensors/voxel_sampler.h"

namespace unipoint {

class TokenStack {
 public:
  TokenStack(std::size_t frames, std::size_t tokens_per_frame);

  // Forgets every frame (episode reset): all slots masked.
  void reset();
  // Appends the newest frame, dropping the oldest once G are held.
  void push(const SampledFrame& frame);

  // Writes tokens [G*K*4] and mask [G*K] (1 valid, 0 padding). Until G frames have arrived the
  // missing oldest slots are masked.
  void write(float* tokens, float* mask) const;

  std::size_t frames() const { return frames_; }
  std::size_t tokens_per_frame() const { return k_; }
  std::size_t token_count() const { return frames_ * k_; }
  std::size_t frames_held() const { return held_; }

 private:
  std::size_t frames_;
  std::size_t k_;
  std::vector<SampledFrame> ring_;  // ring buffer of G frames
  std::size_t next_ = 0;            // slot the next push writes
  std::size_t held_ = 0;            // frames pushed since reset, capped at G
};

}  // namespace unipoint
