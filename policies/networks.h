#pragma once
// policies-private: the networks as libtorch modules. Includes torch headers, so only
// policies/*.cc may include this file (never a header that engine/, sensors/ or benchmarks/ see).
//
// Every matrix product goes through linear()/matmul_counted()/conv2d() below, which add their
// multiply-accumulates to the thread's MacCounter when one is active: FLOPs are counted from the
// shapes the module graph actually executes, never typed in by hand.

#include <torch/torch.h>

#include <map>
#include <string>
#include <vector>

#include "engine/observation.h"
#include "policies/network_kind.h"

namespace unipoint::nets {

// ---- counting ---------------------------------------------------------------------------------

struct MacCounter {
  double total = 0;
  std::map<std::string, double> by_block;
  std::string block = "other";
};

// The counter of this thread (nullptr: not counting).
MacCounter*& active_mac_counter();

// Attributes the MACs inside its scope to `name` (a top-level block of the actor).
class MacBlock {
 public:
  explicit MacBlock(const char* name);
  ~MacBlock();
  MacBlock(const MacBlock&) = delete;
  MacBlock& operator=(const MacBlock&) = delete;

 private:
  std::string previous_;
};

torch::Tensor linear(torch::nn::Linear& layer, const torch::Tensor& x);
torch::Tensor matmul_counted(const torch::Tensor& a, const torch::Tensor& b);
torch::Tensor conv2d(torch::nn::Conv2d& layer, const torch::Tensor& x);
void add_macs(double macs);

// ---- observation as tensors -------------------------------------------------------------------

// Views (no copy) of the fields in `fields`; throws naming the field if a shape is off.
struct TorchObs {
  std::int64_t batch = 0;
  torch::Tensor proprio_history, command, tokens, token_mask, height_map, depth, privileged, gait_clock;
};
TorchObs to_torch(const Observation& obs, ObsFieldMask fields, int num_tokens);

// ---- building blocks --------------------------------------------------------------------------

// Linear layers with ELU between them (and after the last when activate_last).
class MlpImpl : public torch::nn::Module {
 public:
  MlpImpl(std::int64_t in, std::vector<std::int64_t> widths, bool activate_last);
  torch::Tensor forward(torch::Tensor x);

 private:
  std::vector<torch::nn::Linear> layers_;
  bool activate_last_;
};
TORCH_MODULE(Mlp);

// One self-attention layer over point features: x <- LayerNorm(x + Attention(x)), where the
// attention is either Katharopoulos linear attention with feature map elu+1, or standard softmax
// attention. Masked tokens are neither keys nor values.
class SelfAttentionImpl : public torch::nn::Module {
 public:
  SelfAttentionImpl(std::int64_t dim, std::int64_t heads, bool softmax);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& mask);

  torch::nn::Linear qkv{nullptr};
  torch::nn::LayerNorm norm{nullptr};

 private:
  std::int64_t dim_, heads_;
  bool softmax_;
};
TORCH_MODULE(SelfAttention);

// Linear attention kernel alone, O(N d^2): phi(Q) (phi(K)^T V) / (phi(Q) . sum phi(K)).
// q, k, v: [B, h, N, d]; mask [B, N] (1 valid).
torch::Tensor linear_attention(const torch::Tensor& q, const torch::Tensor& k,
                               const torch::Tensor& v, const torch::Tensor& mask);
// Standard attention softmax(Q K^T / sqrt(d)) V over valid keys.
torch::Tensor softmax_attention(const torch::Tensor& q, const torch::Tensor& k,
                                const torch::Tensor& v, const torch::Tensor& mask);

// tokens [B, N, 4] -> point features [B, N, 32]: embedding then two self-attention layers.
class PointEncoderImpl : public torch::nn::Module {
 public:
  explicit PointEncoderImpl(bool softmax);
  torch::Tensor forward(const torch::Tensor& tokens, const torch::Tensor& mask);

 private:
  torch::nn::Linear embed_{nullptr};
  SelfAttention layer1_{nullptr}, layer2_{nullptr};
};
TORCH_MODULE(PointEncoder);

// Proprio-queried cross-attention: 16 softmax heads of dimension 32; queries from s_t, keys
// W_k,h p_n from the point features, values the point features themselves; heads concatenated
// and projected. q . (W_k p) is evaluated as (W_k^T q) . p: the same scores at a fraction of
// the multiply-accumulates, and the key bias would cancel in the softmax, so there is none.
class CrossAttentionImpl : public torch::nn::Module {
 public:
  CrossAttentionImpl(std::int64_t state_dim, std::int64_t point_dim, std::int64_t heads);
  // With `weights` given, also the softmax weights [B, heads, N], detached. Nothing is kept in
  // the module: the trainer's update workers run forwards of one module on several threads at
  // once, and a member written by each forward was a data race (found in session 18; the likely
  // cause of two UniPoint runs' stops, docs/training.md "Update workers").
  torch::Tensor forward(const torch::Tensor& s, const torch::Tensor& points,
                        const torch::Tensor& mask, torch::Tensor* weights = nullptr);

  torch::nn::Linear query{nullptr}, out{nullptr};
  torch::Tensor key_weight;  // [heads, head_dim (query side), point_dim]

 private:
  std::int64_t heads_, point_dim_;
};
TORCH_MODULE(CrossAttention);

// DPL-style depth encoder for one 64 x 88 image: three 5x5/3x3 convolutions with 2x2 max pooling,
// then a linear layer to 256.
class DepthEncoderImpl : public torch::nn::Module {
 public:
  DepthEncoderImpl();
  torch::Tensor forward(const torch::Tensor& image);  // [B, 1, 64, 88] -> [B, 256]

 private:
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr}, conv3_{nullptr};
  torch::nn::Linear fc_{nullptr};
};
TORCH_MODULE(DepthEncoder);

// ---- the actor-critic -------------------------------------------------------------------------

struct ActorOutput {
  torch::Tensor mean;     // [B, 23]
  torch::Tensor log_std;  // [B, 23], clipped to [-6, 2]
  // [B, heads, N] cross-attention weights, detached (undefined for a network without one)
  torch::Tensor attention;
};

class ActorCriticImpl : public torch::nn::Module {
 public:
  explicit ActorCriticImpl(const NetworkConfig& config);
  ActorOutput actor(const TorchObs& obs);
  torch::Tensor critic(const TorchObs& obs);  // [B, 1]
  const NetworkConfig& config() const { return config_; }
  // Width of the proprio input: 378 (history then command), 380 with the gait clock after them.
  std::int64_t proprio_input_dim() const;
  // The running normalization of the proprio input [378 or 380] and of the
  // privileged vector [282]: x <- clamp((x - mean) / std, -clip, clip). Identity (and no clip)
  // until a trainer sets it; stored in checkpoints as buffers. The clip matters: a component that
  // barely varies (gravity while standing) has a tiny std, and the first fall would otherwise
  // feed the network values in the hundreds.
  void set_normalization(const torch::Tensor& proprio_mean, const torch::Tensor& proprio_std,
                         const torch::Tensor& privileged_mean, const torch::Tensor& privileged_std,
                         float clip);
  float norm_clip() const { return norm_clip_.item<float>(); }
  const torch::Tensor& proprio_norm_mean() const { return proprio_mean_; }
  const torch::Tensor& proprio_norm_inv_std() const { return proprio_inv_std_; }
  // Multiplies the mean head's weights by `scale` and zeroes its bias (a trainer's initialization).
  void scale_mean_head(float scale);
  // Sets the state-independent log-std (a warm start's new exploration noise); throws when the
  // log-std is state-dependent (a head, not one parameter).
  void set_action_log_std(float log_std);
  ObsFieldMask actor_fields() const;
  int num_tokens() const;

 private:
  torch::Tensor normalized_proprio(const TorchObs& obs) const;
  torch::Tensor proprio_input(const TorchObs& obs) const;

  NetworkConfig config_;
  torch::Tensor proprio_mean_, proprio_inv_std_, privileged_mean_, privileged_inv_std_, norm_clip_;
  Mlp proprio_{nullptr};
  PointEncoder points_{nullptr};
  CrossAttention cross_{nullptr};
  torch::nn::Linear concat_reduce_{nullptr};
  Mlp concat_mlp_{nullptr};
  Mlp height_{nullptr};
  DepthEncoder depth_front_{nullptr}, depth_rear_{nullptr};
  Mlp trunk_{nullptr};
  torch::nn::Linear mean_head_{nullptr}, log_std_head_{nullptr};
  torch::Tensor log_std_;
  Mlp critic_{nullptr};
};
TORCH_MODULE(ActorCritic);

// Copies every weight and buffer of `src`, a network without the gait clock, into `dst`, the
// same network with it: the first layers of the proprio MLP and of the critic gain zero columns
// for the clock, and the clock's normalization is mean 0, std sqrt(1/2) (sin and cos of a
// uniform phase). `dst` then acts and values exactly as `src` did, whatever the clock reads, and
// training can learn to use it (a warm start of a standing policy into a clocked one).
void copy_adding_gait_clock(const ActorCriticImpl& src, ActorCriticImpl* dst);

// Copies `blind`, a blind network, into `dst`, a perceptive one (any other kind) with the same
// gait-clock and log-std settings: the proprio MLP, the trunk, the heads, the critic and the
// normalization come from `blind`; the trunk's first layer gets zero columns for the perception
// features; the perception encoder keeps its own initialization. `dst` then acts and values
// exactly as `blind` did, whatever it perceives. Training reaches the encoder through those
// columns: their first gradient is the encoder's output times the trunk's, and once they are
// not zero the encoder's own gradients are not either (a warm start of a perceptive policy from
// a walking blind one).
void copy_blind_into_perceptive(const ActorCriticImpl& blind, ActorCriticImpl* dst);

// Builds a network with weights drawn from `seed` (torch's generator, seeded).
ActorCritic make_actor_critic(const NetworkConfig& config, std::uint64_t seed);

// Counts parameters (by top-level block) and batch-1 multiply-accumulates of the actor.
NetworkStats count_network(ActorCritic& net);

}  // namespace unipoint::nets
