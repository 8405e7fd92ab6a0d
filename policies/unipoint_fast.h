#pragma once
// A batch-1 forward of the UniPoint actor (linear-attention kinds) in plain Eigen, for deployment
// latency: libtorch spends more time dispatching the ~110 small ops of one batch-1 forward than
// computing them. Same weights and arithmetic as policies/networks.cc (tests/policies checks
// the two agree); padded tokens are skipped outright, which the mask makes exact. Torch-free.

#include <Eigen/Core>

#include <vector>

#include "engine/observation.h"

namespace unipoint {

using RowMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct DenseLayer {
  RowMatrixXf w;      // [out, in]
  Eigen::VectorXf b;  // [out]
};

struct UniPointFastWeights {
  DenseLayer embed;                          // 4 -> 32
  struct Attention {
    DenseLayer qkv;                          // 32 -> 96
    Eigen::VectorXf norm_w, norm_b;          // LayerNorm(32)
  } attention[2];
  int heads = 2;                             // self-attention heads (16 wide)
  Eigen::VectorXf proprio_mean, proprio_inv_std;  // input normalization (378), as the torch net
  float norm_clip = 0;                             // |normalized input| bound (inf: none)
  DenseLayer proprio[2];                     // 378 -> 512 -> 512
  DenseLayer query;                          // 512 -> 16 x 32
  std::vector<RowMatrixXf> key;              // 16 x [32 (query side), 32 (point side)]
  DenseLayer out;                            // 512 -> 512
  DenseLayer trunk[2];                       // 1024 -> 512 -> 512
  DenseLayer mean;                           // 512 -> 23
};

// Mean actions [23] of environment `env` of `obs`. With `attention` set, also each token's
// cross-attention weight averaged over heads ([N], zero for padding).
void unipoint_fast_forward(const UniPointFastWeights& w, const Observation& obs, int env,
                           float* actions, float* attention = nullptr);

}  // namespace unipoint
