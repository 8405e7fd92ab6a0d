#include "policies/unipoint_fast.h"

#include <algorithm>
#include <cmath>

namespace unipoint {
namespace {

// elu(x) = x for x > 0, exp(x) - 1 otherwise (alpha 1, as torch's default). Eigen's array exp
// is vectorized; a scalar std::exp per element cost more than all the matrix products together.
// Written as max(x, 0) + exp(min(x, 0)) - 1, which Eigen vectorizes (its select() does not).
template <class M>
void elu_inplace(M&& m) {
  m = (m.array().cwiseMax(0.0f) + m.array().cwiseMin(0.0f).exp() - 1.0f).matrix();
}

// phi(x) = elu(x) + 1, the linear-attention feature map
template <class M>
RowMatrixXf phi(const M& m) {
  return (m.array().cwiseMax(0.0f) + m.array().cwiseMin(0.0f).exp()).matrix();
}

Eigen::VectorXf dense(const DenseLayer& l, const Eigen::Ref<const Eigen::VectorXf>& x) {
  Eigen::VectorXf y = l.b;
  y.noalias() += l.w * x;
  return y;
}

}  // namespace

void unipoint_fast_forward(const UniPointFastWeights& w, const Observation& obs, int env,
                           float* actions, float* attention) {
  // valid tokens only: padding is neither key nor value, and its own outputs are never read
  const int n_all = obs.num_tokens();
  const float* tok = obs.tokens.data.data() + static_cast<std::size_t>(env) * n_all * kTokenDim;
  const float* msk = obs.token_mask.data.data() + static_cast<std::size_t>(env) * n_all;
  int n = 0;
  for (int i = 0; i < n_all; ++i) n += msk[i] > 0.5f;
  RowMatrixXf t(n, kTokenDim);
  for (int i = 0, r = 0; i < n_all; ++i)
    if (msk[i] > 0.5f) t.row(r++) = Eigen::Map<const Eigen::RowVector4f>(tok + i * kTokenDim);

  // point features [n, 32]
  RowMatrixXf x = (t * w.embed.w.transpose()).rowwise() + w.embed.b.transpose();
  elu_inplace(x);
  const int dim = static_cast<int>(x.cols()), dh = dim / w.heads;
  for (const auto& layer : w.attention) {
    RowMatrixXf p = (x * layer.qkv.w.transpose()).rowwise() + layer.qkv.b.transpose();
    RowMatrixXf att(n, dim);
    for (int h = 0; h < w.heads; ++h) {
      // phi = elu + 1
      const RowMatrixXf fq = phi(p.middleCols(h * dh, dh));
      const RowMatrixXf fk = phi(p.middleCols(dim + h * dh, dh));
      const RowMatrixXf kv = fk.transpose() * p.middleCols(2 * dim + h * dh, dh);  // [dh, dh]
      const Eigen::VectorXf z = fk.colwise().sum().transpose();                    // [dh]
      const Eigen::VectorXf den = (fq * z).cwiseMax(1e-6f);
      att.middleCols(h * dh, dh) = (fq * kv).array().colwise() / den.array();
    }
    x += att;
    // LayerNorm over the feature dimension (biased variance, eps 1e-5, as torch)
    const Eigen::VectorXf mean = x.rowwise().mean();
    x.colwise() -= mean;
    const Eigen::ArrayXf inv_std = (x.array().square().rowwise().mean() + 1e-5f).rsqrt();
    x = ((x.array().colwise() * inv_std).rowwise() * layer.norm_w.transpose().array()).rowwise() +
        layer.norm_b.transpose().array();
  }

  // s_t from proprio history and command
  Eigen::VectorXf in(kProprioHistory * kProprioDim + kCommandDim);
  const std::size_t hist = static_cast<std::size_t>(kProprioHistory) * kProprioDim;
  in.head(hist) = Eigen::Map<const Eigen::VectorXf>(obs.proprio_history.data.data() + env * hist, hist);
  in.tail(kCommandDim) = Eigen::Map<const Eigen::VectorXf>(obs.command.data.data() + env * kCommandDim, kCommandDim);
  // element by element: the normalization vectors are allocated in torch_policies.cc, compiled
  // without AVX, so they are only 16-byte aligned and must not meet Eigen's aligned AVX loads
  for (Eigen::Index i = 0; i < in.size(); ++i) {
    const float x = (in[i] - w.proprio_mean[i]) * w.proprio_inv_std[i];
    in[i] = std::min(std::max(x, -w.norm_clip), w.norm_clip);
  }
  Eigen::VectorXf s = dense(w.proprio[0], in);
  elu_inplace(s);
  s = dense(w.proprio[1], s);
  elu_inplace(s);

  // cross-attention: u_h = W_k,h^T q_h, scores = X u_h / sqrt(d), context_h = X^T softmax
  const int heads = static_cast<int>(w.key.size());
  const Eigen::VectorXf q = dense(w.query, s);
  Eigen::VectorXf context = Eigen::VectorXf::Zero(heads * dim);
  const float scale = 1.0f / std::sqrt(static_cast<float>(dim));
  if (attention) std::fill(attention, attention + n_all, 0.0f);
  for (int h = 0; h < heads && n > 0; ++h) {
    const Eigen::VectorXf u = w.key[h].transpose() * q.segment(h * dim, dim) * scale;
    Eigen::VectorXf e = x * u;
    e = (e.array() - e.maxCoeff()).exp().matrix();
    e /= e.sum();
    if (attention) {
      // back to the token indices of obs (the valid ones in order)
      for (int i = 0, r = 0; i < n_all; ++i) {
        if (msk[i] > 0.5f) attention[i] += e[r++] / static_cast<float>(heads);
      }
    }
    context.segment(h * dim, dim).noalias() = x.transpose() * e;
  }
  const Eigen::VectorXf c = dense(w.out, context);

  Eigen::VectorXf joint(s.size() + c.size());
  joint << s, c;
  Eigen::VectorXf h = dense(w.trunk[0], joint);
  elu_inplace(h);
  h = dense(w.trunk[1], h);
  elu_inplace(h);
  Eigen::Map<Eigen::VectorXf>(actions, kNumActions) = dense(w.mean, h);
}

}  // namespace unipoint
