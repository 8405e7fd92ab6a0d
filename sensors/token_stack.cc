#include "sensors/token_stack.h"

#include <stdexcept>

namespace unipoint {

TokenStack::TokenStack(std::size_t frames, std::size_t tokens_per_frame)
    : frames_(frames), k_(tokens_per_frame), ring_(frames) {
  if (frames == 0 || tokens_per_frame == 0) {
    throw std::invalid_argument("token stack: frames and tokens per frame must be positive");
  }
  reset();
}

void TokenStack::reset() {
  for (SampledFrame& f : ring_) {
    f.points_B.assign(k_, Eigen::Vector3f::Zero());
    f.valid = 0;
  }
  next_ = 0;
  held_ = 0;
}

void TokenStack::push(const SampledFrame& frame) {
  if (frame.points_B.size() != k_ || frame.valid > k_) {
    throw std::invalid_argument("token stack: frame has " + std::to_string(frame.points_B.size()) +
                                " slots, expected " + std::to_string(k_));
  }
  ring_[next_] = frame;
  next_ = (next_ + 1) % frames_;
  if (held_ < frames_) ++held_;
}

void TokenStack::write(float* tokens, float* mask) const {
  for (std::size_t slot = 0; slot < frames_; ++slot) {
    // slot 0 is the oldest of the last G pushes; ring index of that frame:
    const std::size_t ring_index = (next_ + slot) % frames_;
    const bool present = slot >= frames_ - held_;
    const SampledFrame& f = ring_[ring_index];
    const float code =
        frames_ > 1 ? static_cast<float>(slot) / static_cast<float>(frames_ - 1) : 1.0f;
    for (std::size_t i = 0; i < k_; ++i) {
      const std::size_t t = slot * k_ + i;
      const bool valid = present && i < f.valid;
      float* tok = tokens + 4 * t;
      tok[0] = valid ? f.points_B[i].x() : 0.0f;
      tok[1] = valid ? f.points_B[i].y() : 0.0f;
      tok[2] = valid ? f.points_B[i].z() : 0.0f;
      tok[3] = valid ? code : 0.0f;
      mask[t] = valid ? 1.0f : 0.0f;
    }
  }
}

}  // namespace unipoint
