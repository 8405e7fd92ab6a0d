#include "policies/networks.h"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace unipoint::nets {
namespace F = torch::nn::functional;

// ---- counting ---------------------------------------------------------------------------------

MacCounter*& active_mac_counter() {
  thread_local MacCounter* counter = nullptr;
  return counter;
}

MacBlock::MacBlock(const char* name) {
  if (MacCounter* c = active_mac_counter()) {
    previous_ = c->block;
    c->block = name;
  }
}

MacBlock::~MacBlock() {
  if (MacCounter* c = active_mac_counter()) c->block = previous_;
}

void add_macs(double macs) {
  if (MacCounter* c = active_mac_counter()) {
    c->total += macs;
    c->by_block[c->block] += macs;
  }
}

torch::Tensor linear(torch::nn::Linear& layer, const torch::Tensor& x) {
  const auto& o = layer->options;
  add_macs(static_cast<double>(x.numel() / o.in_features()) * o.in_features() * o.out_features());
  // a batch-1 row through addmm is ~5x slower than BLAS gemv (measured: 512x1024 at 118 us via
  // linear, 20 us via addmv), and batch 1 is the deployment case
  if (x.dim() == 2 && x.size(0) == 1 && layer->bias.defined())
    return torch::addmv(layer->bias, layer->weight, x[0]).unsqueeze(0);
  return layer->forward(x);
}

torch::Tensor matmul_counted(const torch::Tensor& a, const torch::Tensor& b) {
  torch::Tensor r = torch::matmul(a, b);
  // every output element is a dot product over the contracted dimension
  add_macs(static_cast<double>(r.numel()) * a.size(-1));
  return r;
}

torch::Tensor conv2d(torch::nn::Conv2d& layer, const torch::Tensor& x) {
  torch::Tensor r = layer->forward(x);
  const auto& o = layer->options;
  const auto k = o.kernel_size();
  add_macs(static_cast<double>(r.numel()) * (o.in_channels() / o.groups()) * (*k)[0] * (*k)[1]);
  return r;
}

// ---- observation as tensors -------------------------------------------------------------------

TorchObs to_torch(const Observation& obs, ObsFieldMask fields, int num_tokens) {
  obs.validate(fields, num_tokens);
  TorchObs t;
  t.batch = obs.batch;
  auto view = [&](ObsField f) -> torch::Tensor {
    if (!(fields & field_bit(f))) return {};
    const FloatTensor& src = obs.field(f);
    // read-only use: the networks never write into their inputs
    return torch::from_blob(const_cast<float*>(src.data.data()), src.shape, torch::kFloat32);
  };
  t.proprio_history = view(ObsField::kProprioHistory);
  t.command = view(ObsField::kCommand);
  t.tokens = view(ObsField::kTokens);
  t.token_mask = view(ObsField::kTokenMask);
  t.height_map = view(ObsField::kHeightMap);
  t.depth = view(ObsField::kDepth);
  t.privileged = view(ObsField::kPrivileged);
  t.gait_clock = view(ObsField::kGaitClock);
  return t;
}

// ---- building blocks --------------------------------------------------------------------------

MlpImpl::MlpImpl(std::int64_t in, std::vector<std::int64_t> widths, bool activate_last)
    : activate_last_(activate_last) {
  // fixed names (GCC 12 warns falsely on "l" + std::to_string(i) under -Werror=restrict)
  static const char* const kNames[] = {"l0", "l1", "l2", "l3", "l4", "l5", "l6", "l7"};
  if (widths.size() > std::size(kNames)) throw std::runtime_error("Mlp: at most 8 layers");
  for (std::size_t i = 0; i < widths.size(); ++i) {
    layers_.push_back(register_module(kNames[i], torch::nn::Linear(in, widths[i])));
    in = widths[i];
  }
}

torch::Tensor MlpImpl::forward(torch::Tensor x) {
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    x = linear(layers_[i], x);
    if (activate_last_ || i + 1 < layers_.size()) x = F::elu(x);
  }
  return x;
}

torch::Tensor linear_attention(const torch::Tensor& q, const torch::Tensor& k,
                               const torch::Tensor& v, const torch::Tensor& mask) {
  // feature map phi(x) = elu(x) + 1 > 0; masked keys get phi = 0, so they add nothing
  const torch::Tensor phi_q = F::elu(q) + 1.0;
  const torch::Tensor phi_k = (F::elu(k) + 1.0) * mask.unsqueeze(1).unsqueeze(-1);
  const torch::Tensor kv = matmul_counted(phi_k.transpose(-1, -2), v);  // [B, h, d, d]
  const torch::Tensor z = phi_k.sum(2, /*keepdim=*/true);       // [B, h, 1, d]
  const torch::Tensor num = matmul_counted(phi_q, kv);                  // [B, h, N, d]
  const torch::Tensor den = matmul_counted(phi_q, z.transpose(-1, -2));  // [B, h, N, 1]
  // all keys masked: den = 0 and num = 0; the clamp keeps the result 0 instead of NaN
  return num / den.clamp_min(1e-6);
}

torch::Tensor softmax_attention(const torch::Tensor& q, const torch::Tensor& k,
                                const torch::Tensor& v, const torch::Tensor& mask) {
  // the 1/sqrt(d) scale goes on q ([N, d]) rather than on the [N, N] scores, and masking is an
  // additive bias: both keep the number of passes over the N x N matrix at three
  const double scale = 1.0 / std::sqrt(static_cast<double>(q.size(-1)));
  const torch::Tensor bias = ((mask - 1.0f) * 1e9f).unsqueeze(1).unsqueeze(2);  // [B, 1, 1, N]
  const torch::Tensor scores = matmul_counted(q * scale, k.transpose(-1, -2)) + bias;
  // with every key masked the row is uniform over them: finite, and (as masked tokens are zeroed
  // at the input) independent of what the padding held
  return matmul_counted(torch::softmax(scores, -1), v);
}

SelfAttentionImpl::SelfAttentionImpl(std::int64_t dim, std::int64_t heads, bool softmax)
    : dim_(dim), heads_(heads), softmax_(softmax) {
  qkv = register_module("qkv", torch::nn::Linear(dim, 3 * dim));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({dim})));
}

torch::Tensor SelfAttentionImpl::forward(const torch::Tensor& x, const torch::Tensor& mask) {
  const std::int64_t b = x.size(0), n = x.size(1), d = dim_ / heads_;
  // [B, N, 3, h, d] -> three [B, h, N, d]
  const torch::Tensor p = linear(qkv, x).view({b, n, 3, heads_, d}).permute({2, 0, 3, 1, 4});
  const torch::Tensor att = softmax_ ? softmax_attention(p[0], p[1], p[2], mask)
                                     : linear_attention(p[0], p[1], p[2], mask);
  return norm->forward(x + att.permute({0, 2, 1, 3}).reshape({b, n, dim_}));
}

PointEncoderImpl::PointEncoderImpl(bool softmax) {
  embed_ = register_module("embed", torch::nn::Linear(kTokenDim, 32));
  // d = 16 per head for the attention kernels (the paper's N = 400, d = 16)
  layer1_ = register_module("attention1", SelfAttention(32, 2, softmax));
  layer2_ = register_module("attention2", SelfAttention(32, 2, softmax));
}

torch::Tensor PointEncoderImpl::forward(const torch::Tensor& tokens, const torch::Tensor& mask) {
  // padding is zeroed before anything touches it, so whatever a masked slot holds (even NaN)
  // cannot reach the output
  const torch::Tensor valid = (mask > 0.5).unsqueeze(-1);
  const torch::Tensor x0 = torch::where(valid, tokens, torch::zeros({}, tokens.options()));
  torch::Tensor x = F::elu(linear(embed_, x0));
  x = layer1_->forward(x, mask);
  return layer2_->forward(x, mask);
}

CrossAttentionImpl::CrossAttentionImpl(std::int64_t state_dim, std::int64_t point_dim,
                                       std::int64_t heads)
    : heads_(heads), point_dim_(point_dim) {
  query = register_module("query", torch::nn::Linear(state_dim, heads * point_dim));
  const double bound = 1.0 / std::sqrt(static_cast<double>(point_dim));
  // uniform in [-bound, bound) as torch's Linear init (rand, not uniform_: GCC 12 at -O1 warns
  // falsely inside uniform_'s optional<Generator>)
  key_weight = register_parameter(
      "key_weight", (torch::rand({heads, point_dim, point_dim}) * 2.0 - 1.0) * bound);
  out = register_module("out", torch::nn::Linear(heads * point_dim, state_dim));
}

torch::Tensor CrossAttentionImpl::forward(const torch::Tensor& s, const torch::Tensor& points,
                                          const torch::Tensor& mask, torch::Tensor* weights) {
  const std::int64_t b = s.size(0);
  const torch::Tensor q = linear(query, s).view({b, heads_, 1, point_dim_});
  // u_h = W_k,h^T q_h, so that u_h . p_n = q_h . (W_k,h p_n)
  const torch::Tensor u = matmul_counted(q, key_weight).squeeze(2);  // [B, h, d]
  const double scale = 1.0 / std::sqrt(static_cast<double>(point_dim_));
  const torch::Tensor valid = mask.unsqueeze(1);  // [B, 1, N]
  const torch::Tensor scores =
      matmul_counted(u * scale, points.transpose(1, 2)) + (valid - 1.0f) * 1e9f;  // [B, h, N]
  // times the mask: with no valid token at all the context is 0 rather than an average of padding
  const torch::Tensor w = torch::softmax(scores, -1) * valid;
  if (weights != nullptr) *weights = w.detach();  // for Policy::last_attention (a handle, no copy)
  const torch::Tensor context = matmul_counted(w, points);  // [B, h, d]
  return linear(out, context.reshape({b, heads_ * point_dim_}));
}

DepthEncoderImpl::DepthEncoderImpl() {
  using torch::nn::Conv2dOptions;
  conv1_ = register_module("conv1", torch::nn::Conv2d(Conv2dOptions(1, 32, 5).padding(2)));
  conv2_ = register_module("conv2", torch::nn::Conv2d(Conv2dOptions(32, 64, 3).padding(1)));
  conv3_ = register_module("conv3", torch::nn::Conv2d(Conv2dOptions(64, 64, 3).padding(1)));
  // 64 x 88 -> 32 x 44 -> 16 x 22 -> 8 x 11 after three 2x2 poolings
  fc_ = register_module("fc", torch::nn::Linear(64 * (kDepthHeight / 8) * (kDepthWidth / 8), 256));
}

torch::Tensor DepthEncoderImpl::forward(const torch::Tensor& image) {
  torch::Tensor x = F::max_pool2d(F::elu(conv2d(conv1_, image)), F::MaxPool2dFuncOptions(2));
  x = F::max_pool2d(F::elu(conv2d(conv2_, x)), F::MaxPool2dFuncOptions(2));
  x = F::max_pool2d(F::elu(conv2d(conv3_, x)), F::MaxPool2dFuncOptions(2));
  return F::elu(linear(fc_, x.flatten(1)));
}

// ---- the actor-critic -------------------------------------------------------------------------

namespace {

constexpr std::int64_t kState = 512;
constexpr std::int64_t kPointDim = 32;
constexpr std::int64_t kHeads = 16;
constexpr std::int64_t kConcatPerToken = 8;
constexpr std::int64_t kHeightFeatures = 128;
constexpr std::int64_t kDepthFeatures = 256;

bool uses_points(NetworkKind k) {
  return k == NetworkKind::kUniPoint || k == NetworkKind::kUniPointSoftmax ||
         k == NetworkKind::kUniPointVoxel005 || k == NetworkKind::kUniPointVoxel02 ||
         k == NetworkKind::kConcat;
}

constexpr std::int64_t kProprioInput = kProprioHistory * kProprioDim + kCommandDim;

}  // namespace

std::int64_t ActorCriticImpl::proprio_input_dim() const {
  return kProprioInput + (config_.gait_clock ? kGaitClockDim : 0);
}

torch::Tensor ActorCriticImpl::proprio_input(const TorchObs& obs) const {
  std::vector<torch::Tensor> parts{
      obs.proprio_history.reshape({obs.batch, kProprioHistory * kProprioDim}), obs.command};
  if (config_.gait_clock) {
    if (!obs.gait_clock.defined())
      throw std::runtime_error("this network reads the gait clock, and the observation has none");
    parts.push_back(obs.gait_clock);
  }
  return torch::cat(parts, 1);
}

ActorCriticImpl::ActorCriticImpl(const NetworkConfig& config) : config_(config) {
  const NetworkKind k = config.kind;
  const std::int64_t proprio_in = proprio_input_dim();
  // identity until a trainer sets them: an untrained network acts exactly as without them
  proprio_mean_ = register_buffer("proprio_norm_mean", torch::zeros({proprio_in}));
  proprio_inv_std_ = register_buffer("proprio_norm_inv_std", torch::ones({proprio_in}));
  privileged_mean_ = register_buffer("privileged_norm_mean", torch::zeros({kPrivilegedDim}));
  privileged_inv_std_ = register_buffer("privileged_norm_inv_std", torch::ones({kPrivilegedDim}));
  norm_clip_ = register_buffer("norm_clip", torch::full({1}, std::numeric_limits<float>::infinity()));
  proprio_ = register_module("proprio", Mlp(proprio_in, std::vector<std::int64_t>{kState, kState}, true));
  std::int64_t trunk_in = kState;
  if (uses_points(k)) {
    points_ = register_module("points", PointEncoder(k == NetworkKind::kUniPointSoftmax));
    if (k == NetworkKind::kConcat) {
      const std::int64_t n = network_kind_info(k).num_tokens;
      concat_reduce_ = register_module("concat_reduce", torch::nn::Linear(kPointDim, kConcatPerToken));
      concat_mlp_ = register_module("concat_mlp", Mlp(n * kConcatPerToken, std::vector<std::int64_t>{kState}, true));
    } else {
      cross_ = register_module("cross_attention", CrossAttention(kState, kPointDim, kHeads));
    }
    trunk_in += kState;
  } else if (k == NetworkKind::kHeightSampling) {
    height_ = register_module("height", Mlp(kHeightMapNx * kHeightMapNy, std::vector<std::int64_t>{256, kHeightFeatures}, true));
    trunk_in += kHeightFeatures;
  } else if (k == NetworkKind::kDepthCnn) {
    depth_front_ = register_module("depth_front", DepthEncoder());
    depth_rear_ = register_module("depth_rear", DepthEncoder());
    trunk_in += 2 * kDepthFeatures;
  }
  trunk_ = register_module("trunk", Mlp(trunk_in, std::vector<std::int64_t>{kState, kState}, true));
  mean_head_ = register_module("mean_head", torch::nn::Linear(kState, kNumActions));
  if (config.log_std == LogStdMode::kStateDependent) {
    log_std_head_ = register_module("log_std_head", torch::nn::Linear(kState, kNumActions));
  } else {
    log_std_ = register_parameter("log_std", torch::full({kNumActions}, config.init_log_std));
  }
  critic_ = register_module("critic", Mlp(proprio_in + kPrivilegedDim, std::vector<std::int64_t>{512, 512, 256, 1}, false));
}

void ActorCriticImpl::scale_mean_head(float scale) {
  torch::NoGradGuard no_grad;
  mean_head_->weight.mul_(scale);
  mean_head_->bias.zero_();
}

void ActorCriticImpl::set_action_log_std(float log_std) {
  if (!log_std_.defined())
    throw std::runtime_error("set_action_log_std: this network's log-std is state-dependent (log_std_mode)");
  torch::NoGradGuard no_grad;
  log_std_.fill_(log_std);
}

ObsFieldMask ActorCriticImpl::actor_fields() const { return unipoint::actor_fields(config_); }

int ActorCriticImpl::num_tokens() const { return network_kind_info(config_.kind).num_tokens; }

ActorOutput ActorCriticImpl::actor(const TorchObs& obs) {
  ActorOutput out;
  torch::Tensor s;
  {
    MacBlock block("proprio");
    s = proprio_->forward(normalized_proprio(obs));
  }
  std::vector<torch::Tensor> parts{s};
  if (!points_.is_empty()) {
    torch::Tensor p;
    {
      MacBlock block("points");
      p = points_->forward(obs.tokens, obs.token_mask);
    }
    if (!cross_.is_empty()) {
      MacBlock block("cross_attention");
      parts.push_back(cross_->forward(s, p, obs.token_mask, &out.attention));
    } else {
      MacBlock block("concat");
      const torch::Tensor per_token = F::elu(linear(concat_reduce_, p)) * obs.token_mask.unsqueeze(-1);
      parts.push_back(concat_mlp_->forward(per_token.flatten(1)));
    }
  } else if (!height_.is_empty()) {
    MacBlock block("height");
    parts.push_back(height_->forward(obs.height_map.flatten(1)));
  } else if (!depth_front_.is_empty()) {
    MacBlock block("depth");
    // metric depth to [-0.5, 0.5]
    const torch::Tensor d = obs.depth.clamp(0.0, kDepthMaxRange) * (1.0 / kDepthMaxRange) - 0.5;
    parts.push_back(depth_front_->forward(d.narrow(1, 0, 1)));
    parts.push_back(depth_rear_->forward(d.narrow(1, 1, 1)));
  }
  MacBlock block("trunk");
  const torch::Tensor h = trunk_->forward(parts.size() == 1 ? s : torch::cat(parts, 1));
  {
    MacBlock head("head");
    out.mean = linear(mean_head_, h);
    const torch::Tensor raw = log_std_head_.is_empty()
                                  ? log_std_.unsqueeze(0).expand({obs.batch, kNumActions})
                                  : linear(log_std_head_, h);
    out.log_std = raw.clamp(kLogStdMin, kLogStdMax);
  }
  return out;
}

torch::Tensor ActorCriticImpl::critic(const TorchObs& obs) {
  const torch::Tensor privileged =
      ((obs.privileged - privileged_mean_) * privileged_inv_std_).clamp(-norm_clip_, norm_clip_);
  return critic_->forward(torch::cat({normalized_proprio(obs), privileged}, 1));
}

torch::Tensor ActorCriticImpl::normalized_proprio(const TorchObs& obs) const {
  return ((proprio_input(obs) - proprio_mean_) * proprio_inv_std_).clamp(-norm_clip_, norm_clip_);
}

void ActorCriticImpl::set_normalization(const torch::Tensor& proprio_mean,
                                        const torch::Tensor& proprio_std,
                                        const torch::Tensor& privileged_mean,
                                        const torch::Tensor& privileged_std, float clip) {
  torch::NoGradGuard no_grad;
  norm_clip_.fill_(clip);
  proprio_mean_.copy_(proprio_mean);
  proprio_inv_std_.copy_(1.0 / proprio_std);
  privileged_mean_.copy_(privileged_mean);
  privileged_inv_std_.copy_(1.0 / privileged_std);
}

namespace {

// Copies every named tensor of `to_all` from its namesake in `from_all`; `widen` may copy one
// itself (returning true) where the shapes differ by design. A name missing from the source is
// an error unless `may_be_new` says the destination has it on its own (`who` names the caller).
template <class To, class From, class Widen, class MayBeNew>
void copy_named(To to_all, const From& from_all, const char* who, const char* what, const Widen& widen,
                const MayBeNew& may_be_new) {
  for (auto& item : to_all) {
    const torch::Tensor* from = from_all.find(item.key());
    if (!from) {
      if (may_be_new(item.key())) continue;
      throw std::runtime_error(std::string(who) + ": no " + what + " '" + item.key() + "' in the source");
    }
    if (!widen(item.key(), item.value(), *from)) item.value().copy_(*from);
  }
}

bool is_new_never(const std::string&) { return false; }
bool widen_never(const std::string&, torch::Tensor&, const torch::Tensor&) { return false; }

}  // namespace

void copy_adding_gait_clock(const ActorCriticImpl& src, ActorCriticImpl* dst) {
  if (src.config().gait_clock || !dst->config().gait_clock || src.config().kind != dst->config().kind ||
      src.config().log_std != dst->config().log_std)
    throw std::runtime_error("copy_adding_gait_clock: expected the same network without and with the clock");
  torch::NoGradGuard no_grad;
  constexpr std::int64_t p = kProprioInput, c = kGaitClockDim;
  constexpr const char* who = "copy_adding_gait_clock";
  copy_named(dst->named_parameters(), src.named_parameters(), who, "parameter",
             [&](const std::string& key, torch::Tensor& to, const torch::Tensor& from) {
               if (key != "proprio.l0.weight" && key != "critic.l0.weight") return false;
               // input columns: proprio [0, p), then the clock [p, p + c), then (critic) the privileged
               to.zero_();
               to.slice(1, 0, p).copy_(from.slice(1, 0, p));
               to.slice(1, p + c).copy_(from.slice(1, p));
               return true;
             },
             is_new_never);
  copy_named(dst->named_buffers(), src.named_buffers(), who, "buffer",
             [&](const std::string& key, torch::Tensor& to, const torch::Tensor& from) {
               if (key != "proprio_norm_mean" && key != "proprio_norm_inv_std") return false;
               to.slice(0, 0, p).copy_(from.slice(0, 0, p));
               to.slice(0, p).fill_(key == "proprio_norm_mean" ? 0.0 : std::sqrt(2.0));
               return true;
             },
             is_new_never);
}

void copy_blind_into_perceptive(const ActorCriticImpl& blind, ActorCriticImpl* dst) {
  if (blind.config().kind != NetworkKind::kBlind || dst->config().kind == NetworkKind::kBlind ||
      blind.config().gait_clock != dst->config().gait_clock || blind.config().log_std != dst->config().log_std)
    throw std::runtime_error(
        "copy_blind_into_perceptive: expected a blind network and a perceptive one with the same "
        "gait_clock and log_std settings");
  torch::NoGradGuard no_grad;
  constexpr const char* who = "copy_blind_into_perceptive";
  // the perception encoder: the top-level blocks the blind network does not have (derived, so a
  // new encoder needs no list here; a missing name inside a shared block is still an error)
  std::set<std::string> blind_blocks;
  for (const auto& item : blind.named_parameters()) blind_blocks.insert(item.key().substr(0, item.key().find('.')));
  const auto is_perception = [&](const std::string& key) {
    return blind_blocks.count(key.substr(0, key.find('.'))) == 0;
  };
  copy_named(dst->named_parameters(), blind.named_parameters(), who, "parameter",
             [&](const std::string& key, torch::Tensor& to, const torch::Tensor& from) {
               if (key != "trunk.l0.weight") return false;
               // input columns: the proprio features [0, kState), then the perception features
               to.zero_();
               to.slice(1, 0, kState).copy_(from);
               return true;
             },
             is_perception);
  copy_named(dst->named_buffers(), blind.named_buffers(), who, "buffer", widen_never, is_perception);
}

ActorCritic make_actor_critic(const NetworkConfig& config, std::uint64_t seed) {
  torch::manual_seed(seed);
  return ActorCritic(config);
}

NetworkStats count_network(ActorCritic& net) {
  NetworkStats stats;
  std::map<std::string, std::int64_t> params;
  for (const auto& p : net->named_parameters()) {
    const std::string& key = p.key();
    std::string block = key.substr(0, key.find('.'));
    if (block == "mean_head" || block == "log_std_head" || block == "log_std") block = "head";
    if (block == "depth_front" || block == "depth_rear") block = "depth";
    if (block == "concat_reduce" || block == "concat_mlp") block = "concat";
    if (block == "critic") {
      stats.critic_params += p.value().numel();
    } else {
      stats.actor_params += p.value().numel();
      params[block] += p.value().numel();
    }
  }
  // one batch-1 forward on a zero observation (every valid token) with the counter active
  Observation obs;
  const int n = net->num_tokens() > 0 ? net->num_tokens() : kNumTokens;
  obs.allocate(1, net->actor_fields(), n);
  std::fill(obs.token_mask.data.begin(), obs.token_mask.data.end(), 1.0f);
  MacCounter counter;
  {
    torch::InferenceMode guard;
    active_mac_counter() = &counter;
    try {
      net->actor(to_torch(obs, net->actor_fields(), n));
    } catch (...) {
      active_mac_counter() = nullptr;
      throw;
    }
    active_mac_counter() = nullptr;
  }
  stats.actor_macs = counter.total;
  for (const auto& [name, count] : params) {
    const auto it = counter.by_block.find(name);
    stats.blocks.push_back({name, count, it == counter.by_block.end() ? 0.0 : it->second});
  }
  return stats;
}

}  // namespace unipoint::nets

namespace unipoint {

NetworkStats network_stats(const NetworkConfig& config) {
  nets::ActorCritic net = nets::make_actor_critic(config, 1);
  return nets::count_network(net);
}

}  // namespace unipoint
