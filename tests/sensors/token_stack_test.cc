#include "sensors/token_stack.h"

#include <gtest/gtest.h>

namespace unipoint {
namespace {

SampledFrame frame_with(float x, std::size_t valid, std::size_t k = 3) {
  SampledFrame f;
  f.points_B.assign(k, Eigen::Vector3f::Zero());
  for (std::size_t i = 0; i < valid; ++i) f.points_B[i] = Eigen::Vector3f(x, float(i), 0.5f);
  f.valid = valid;
  return f;
}

TEST(TokenStack, OrdersOldestToNewestWithFrameCodes) {
  TokenStack stack(5, 3);
  for (int i = 1; i <= 7; ++i) stack.push(frame_with(static_cast<float>(i), 3));
  std::vector<float> tokens(5 * 3 * 4), mask(5 * 3);
  stack.write(tokens.data(), mask.data());
  // the last five pushes were frames 3..7: slot 0 holds frame 3 (code 0), slot 4 frame 7 (code 1)
  for (std::size_t slot = 0; slot < 5; ++slot) {
    for (std::size_t i = 0; i < 3; ++i) {
      const std::size_t t = slot * 3 + i;
      EXPECT_FLOAT_EQ(tokens[4 * t + 0], static_cast<float>(slot + 3));
      EXPECT_FLOAT_EQ(tokens[4 * t + 1], static_cast<float>(i));
      EXPECT_FLOAT_EQ(tokens[4 * t + 3], static_cast<float>(slot) / 4.0f);
      EXPECT_FLOAT_EQ(mask[t], 1.0f);
    }
  }
}

TEST(TokenStack, MissingFramesAfterResetAreMaskedOldestFirst) {
  TokenStack stack(5, 3);
  stack.push(frame_with(9.0f, 3));
  stack.reset();
  stack.push(frame_with(1.0f, 2));
  stack.push(frame_with(2.0f, 3));
  std::vector<float> tokens(60), mask(15);
  stack.write(tokens.data(), mask.data());
  // slots 0..2 empty; slot 3 = frame 1 (2 valid + 1 pad); slot 4 = frame 2
  for (std::size_t t = 0; t < 9; ++t) EXPECT_EQ(mask[t], 0.0f) << t;
  EXPECT_EQ(mask[9], 1.0f);
  EXPECT_EQ(mask[10], 1.0f);
  EXPECT_EQ(mask[11], 0.0f);
  EXPECT_FLOAT_EQ(tokens[4 * 9], 1.0f);
  EXPECT_FLOAT_EQ(tokens[4 * 12], 2.0f);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(tokens[4 * 11 + c], 0.0f) << "padding must be zero";
  EXPECT_EQ(stack.frames_held(), 2u);
}

TEST(TokenStack, RejectsFrameOfWrongSize) {
  TokenStack stack(5, 3);
  EXPECT_THROW(stack.push(frame_with(1.0f, 2, 4)), std::invalid_argument);
}

}  // namespace
}  // namespace unipoint
