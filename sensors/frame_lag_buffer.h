#pragma once
// The 0..max frame buffer lag of one sensor: every completed frame is pushed, and a reader takes
// the one `lag` frames old (the paper's 0-1 frame lag, drawn per episode). One template for the
// point frames of the LiDAR and cameras and for the cameras' depth images, so that a policy
// reading images sees them exactly as late as one reading the points.

#include <deque>
#include <utility>
#include <vector>

#include "sensors/point_cloud.h"

namespace unipoint {

template <class Frame>
class LagBuffer {
 public:
  explicit LagBuffer(int max_lag = 1) : max_lag_(max_lag) {}
  void reset() { frames_.clear(); }
  void push(Frame frame) {
    frames_.push_back(std::move(frame));
    while (static_cast<int>(frames_.size()) > max_lag_ + 1) frames_.pop_front();
  }
  // The frame that the next push() will drop, moved out with its old contents (a default Frame
  // while the buffer is not full), so that the next frame can be written into its storage without
  // allocating. Call it just before filling and pushing that frame: the buffer holds one frame
  // fewer until the push.
  Frame take_spare() {
    Frame spare{};
    if (static_cast<int>(frames_.size()) == max_lag_ + 1) {
      spare = std::move(frames_.front());
      frames_.pop_front();
    }
    return spare;
  }
  // The frame `lag` pushes before the newest (0 = newest); nullptr until enough have arrived.
  const Frame* get(int lag) const {
    if (lag < 0 || lag > max_lag_ || static_cast<int>(frames_.size()) <= lag) return nullptr;
    return &frames_[frames_.size() - 1 - static_cast<std::size_t>(lag)];
  }

 private:
  int max_lag_;
  std::deque<Frame> frames_;  // newest at the back, at most max_lag + 1
};

// A sensor's point frames (sensor or base frame, as the caller keeps them).
using FrameLagBuffer = LagBuffer<std::vector<Point>>;

}  // namespace unipoint
