// The torch side of policies/network_policy.h: built-in networks as policies, checkpoints, and
// TorchScript plug-ins.

#include <torch/script.h>
#include <torch/torch.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/utc_time.h"
#include "policies/network_policy.h"
#include "policies/networks.h"
#include "policies/unipoint_fast.h"

namespace unipoint {
namespace {

constexpr const char* kMetaKey = "unipoint_meta";

// Copies a float tensor of any shape into a FloatTensor.
FloatTensor to_float_tensor(const torch::Tensor& t) {
  const torch::Tensor c = t.to(torch::kFloat32).contiguous();
  FloatTensor out;
  out.shape.assign(c.sizes().begin(), c.sizes().end());
  out.data.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  return out;
}

nlohmann::json meta_to_json(const CheckpointMeta& m) {
  return {{"format", "unipoint-checkpoint-1"}, {"network", m.network},
          {"obs_spec_version", m.obs_spec_version}, {"log_std_mode", m.log_std_mode},
          {"gait_clock", m.gait_clock},
          {"steps", m.steps}, {"wall_time_s", m.wall_time_s}, {"machine", m.machine},
          {"seed", m.seed}, {"git_commit", m.git_commit}, {"saved_utc", m.saved_utc}};
}

CheckpointMeta meta_from_archive(torch::serialize::InputArchive& archive, const std::string& path) {
  c10::IValue value;
  if (!archive.try_read(kMetaKey, value) || !value.isString())
    throw std::runtime_error("checkpoint '" + path + "': no '" + kMetaKey +
                             "' entry; not a UniPoint network checkpoint");
  CheckpointMeta m;
  try {
    const nlohmann::json j = nlohmann::json::parse(value.toStringRef());
    m.network = j.at("network").get<std::string>();
    m.obs_spec_version = j.at("obs_spec_version").get<std::uint32_t>();
    m.log_std_mode = j.at("log_std_mode").get<std::string>();
    // absent in checkpoints from before the gait clock existed: those never read it
    m.gait_clock = j.value("gait_clock", false);
    m.steps = j.at("steps").get<std::int64_t>();
    m.wall_time_s = j.at("wall_time_s").get<double>();
    m.machine = j.at("machine").get<std::string>();
    m.seed = j.at("seed").get<std::uint64_t>();
    m.git_commit = j.at("git_commit").get<std::string>();
    m.saved_utc = j.at("saved_utc").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("checkpoint '" + path + "': metadata '" + kMetaKey +
                             "' is malformed: " + e.what());
  }
  return m;
}

torch::serialize::InputArchive open_archive(const std::string& path) {
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error& e) {
    throw std::runtime_error("checkpoint '" + path + "': cannot be read as a torch archive (" +
                             e.msg().substr(0, e.msg().find('\n')) + ")");
  }
  return archive;
}

LogStdMode log_std_mode_from_name(const std::string& s, const std::string& path) {
  if (s == "state_independent") return LogStdMode::kStateIndependent;
  if (s == "state_dependent") return LogStdMode::kStateDependent;
  throw std::runtime_error("checkpoint '" + path + "': log_std_mode '" + s +
                           "', expected state_independent or state_dependent");
}

PolicyResult error_result(const std::string& name, const std::string& what) {
  return {PolicyStatus::kError, "policy '" + name + "': " + what};
}

}  // namespace

// ---- NetworkPolicy ----------------------------------------------------------------------------

struct NetworkPolicy::Impl {
  nets::ActorCritic net{nullptr};
  // batch-1 Eigen forward (policies/unipoint_fast.h), rebuilt whenever the weights change
  bool fast_enabled = true;
  UniPointFastWeights fast;
  std::int64_t fast_version = -1;
  // token attention of the last act(): the fast path's per token, or the torch path's
  // cross-attention weights [B, heads, N] (undefined for a network without cross-attention)
  std::vector<float> attention;
  torch::Tensor attention_weights;
  bool attention_fast = false;

  static bool cpu_supports_fast() {
#if defined(UNIPOINT_FAST_AVX2)
    // unipoint_fast.cc was compiled with -mavx2 -mfma
    static const bool ok = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return ok;
#else
    return true;
#endif
  }

  bool fast_applies(NetworkKind k) const {
    return fast_enabled && cpu_supports_fast() && (k == NetworkKind::kUniPoint || k == NetworkKind::kUniPointVoxel005 ||
                            k == NetworkKind::kUniPointVoxel02);
  }

  // Sum of the parameters' and buffers' version counters: any in-place update (optimizer step,
  // normalization update, load) bumps it.
  std::int64_t weights_version() const {
    std::int64_t v = 0;
    for (const auto& p : net->parameters()) v += static_cast<std::int64_t>(p._version());
    for (const auto& b : net->buffers()) v += static_cast<std::int64_t>(b._version());
    return v;
  }

  void refresh_fast() {
    const std::int64_t version = weights_version();
    if (version == fast_version) return;
    const auto params = net->named_parameters();
    auto get = [&](const std::string& key) {
      const torch::Tensor* t = params.find(key);
      if (!t) throw std::runtime_error("fast path: no parameter '" + key + "'");
      return t->detach().to(torch::kFloat32).contiguous();
    };
    auto matrix = [&](const std::string& key) {
      const torch::Tensor t = get(key);
      return RowMatrixXf(Eigen::Map<const RowMatrixXf>(t.data_ptr<float>(), t.size(0), t.size(1)));
    };
    auto vector = [&](const std::string& key) {
      const torch::Tensor t = get(key);
      return Eigen::VectorXf(Eigen::Map<const Eigen::VectorXf>(t.data_ptr<float>(), t.numel()));
    };
    auto vector_of = [](const torch::Tensor& buffer) {
      const torch::Tensor t = buffer.detach().to(torch::kFloat32).contiguous();
      return Eigen::VectorXf(Eigen::Map<const Eigen::VectorXf>(t.data_ptr<float>(), t.numel()));
    };
    auto layer = [&](const std::string& prefix) {
      return DenseLayer{matrix(prefix + ".weight"), vector(prefix + ".bias")};
    };
    UniPointFastWeights w;
    w.proprio_mean = vector_of(net->proprio_norm_mean());
    w.proprio_inv_std = vector_of(net->proprio_norm_inv_std());
    w.norm_clip = net->norm_clip();
    w.embed = layer("points.embed");
    for (int i = 0; i < 2; ++i) {
      const std::string a = "points.attention" + std::to_string(i + 1);
      w.attention[i].qkv = layer(a + ".qkv");
      w.attention[i].norm_w = vector(a + ".norm.weight");
      w.attention[i].norm_b = vector(a + ".norm.bias");
    }
    w.heads = 2;
    w.proprio[0] = layer("proprio.l0");
    w.proprio[1] = layer("proprio.l1");
    w.query = layer("cross_attention.query");
    const torch::Tensor key = get("cross_attention.key_weight");
    for (std::int64_t h = 0; h < key.size(0); ++h)
      w.key.emplace_back(Eigen::Map<const RowMatrixXf>(key[h].contiguous().data_ptr<float>(),
                                                       key.size(1), key.size(2)));
    w.out = layer("cross_attention.out");
    w.trunk[0] = layer("trunk.l0");
    w.trunk[1] = layer("trunk.l1");
    w.mean = layer("mean_head");
    fast = std::move(w);
    fast_version = version;
  }
};

NetworkPolicy::NetworkPolicy(const NetworkConfig& config, std::uint64_t seed)
    : config_(config), impl_(std::make_unique<Impl>()) {
  impl_->net = nets::make_actor_critic(config, seed);
  impl_->net->eval();
  meta_.network = std::string(network_kind_info(config.kind).name);
  meta_.seed = seed;
  meta_.log_std_mode =
      config.log_std == LogStdMode::kStateDependent ? "state_dependent" : "state_independent";
  meta_.gait_clock = config.gait_clock;
}

NetworkPolicy::~NetworkPolicy() = default;

std::string NetworkPolicy::name() const { return std::string(network_kind_info(config_.kind).name); }

PolicyInputs NetworkPolicy::inputs() const {
  const auto& info = network_kind_info(config_.kind);
  return {actor_fields(config_), info.num_tokens > 0 ? info.num_tokens : kNumTokens};
}

void NetworkPolicy::reset(std::span<const int>) {}  // feed-forward: no state

nets::ActorCriticImpl& NetworkPolicy::module() const { return *impl_->net; }

void NetworkPolicy::set_fast_path(bool enabled) { impl_->fast_enabled = enabled; }

NetworkStats NetworkPolicy::stats() const { return nets::count_network(impl_->net); }

PolicyResult NetworkPolicy::act(const Observation& obs, ActMode mode, RandomEngine* rng,
                                ActionBatch* out) {
  const PolicyInputs in = inputs();
  try {
    if (mode == ActMode::kMean && obs.batch == 1 && !config_.gait_clock && impl_->fast_applies(config_.kind)) {
      obs.validate(in.fields, in.num_tokens);
      impl_->refresh_fast();
      out->actions.resize({1, kNumActions});
      impl_->attention.resize(static_cast<std::size_t>(obs.num_tokens()));
      unipoint_fast_forward(impl_->fast, obs, 0, out->actions.data.data(), impl_->attention.data());
      impl_->attention_fast = true;
      return check_actions(out->actions, obs.batch, kNumActions, name());
    }
    torch::InferenceMode guard;
    impl_->attention_fast = false;
    impl_->attention_weights = torch::Tensor();
    const nets::ActorOutput a = impl_->net->actor(nets::to_torch(obs, in.fields, in.num_tokens));
    impl_->attention_weights = a.attention;
    out->actions = to_float_tensor(a.mean);
    if (mode == ActMode::kSample) {
      if (rng == nullptr) return error_result(name(), "sampling needs a random stream");
      const FloatTensor log_std = to_float_tensor(a.log_std);
      out->log_prob.resize({obs.batch});
      const double half_log_2pi = 0.5 * std::log(2.0 * M_PI);
      for (int b = 0; b < obs.batch; ++b) {
        double lp = 0;
        for (int j = 0; j < kNumActions; ++j) {
          const std::size_t i = static_cast<std::size_t>(b) * kNumActions + j;
          const double eps = standard_normal(*rng);
          out->actions.data[i] += static_cast<float>(std::exp(log_std.data[i]) * eps);
          lp += -0.5 * eps * eps - log_std.data[i] - half_log_2pi;
        }
        out->log_prob.data[b] = static_cast<float>(lp);
      }
    }
  } catch (const std::exception& e) {
    // c10::Error derives from std::exception; a malformed batch is reported, not thrown
    return error_result(name(), std::string(e.what()).substr(0, std::string(e.what()).find('\n')));
  }
  return check_actions(out->actions, obs.batch, kNumActions, name());
}

std::vector<float> NetworkPolicy::last_attention() const {
  if (impl_->attention_fast) return impl_->attention;
  const torch::Tensor& w = impl_->attention_weights;
  if (!w.defined() || w.dim() != 3 || w.size(0) < 1) return {};
  torch::InferenceMode guard;
  const torch::Tensor m = w[0].mean(0).to(torch::kFloat).contiguous();
  return std::vector<float>(m.data_ptr<float>(), m.data_ptr<float>() + m.numel());
}

FloatTensor NetworkPolicy::value(const Observation& obs) const {
  const ObsFieldMask fields = field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kCommand) |
                              field_bit(ObsField::kPrivileged) |
                              (config_.gait_clock ? field_bit(ObsField::kGaitClock) : 0u);
  torch::InferenceMode guard;
  return to_float_tensor(impl_->net->critic(nets::to_torch(obs, fields, kNumTokens)).squeeze(1));
}

FloatTensor NetworkPolicy::log_std(const Observation& obs) const {
  const PolicyInputs in = inputs();
  torch::InferenceMode guard;
  return to_float_tensor(impl_->net->actor(nets::to_torch(obs, in.fields, in.num_tokens)).log_std);
}

void NetworkPolicy::save_checkpoint(const std::filesystem::path& path, CheckpointMeta meta) const {
  meta.network = name();
  meta.obs_spec_version = kObservationSpecVersion;
  meta.log_std_mode = meta_.log_std_mode;
  meta.gait_clock = meta_.gait_clock;
  if (meta.saved_utc.empty()) meta.saved_utc = utc_now_iso8601();
  torch::serialize::OutputArchive archive;
  archive.write(kMetaKey, c10::IValue(meta_to_json(meta).dump()));
  impl_->net->save(archive);
  AtomicFileWriter writer(path);
  archive.save_to(writer.stream());
  writer.commit();
}

CheckpointMeta read_checkpoint_meta(const std::filesystem::path& path) {
  torch::serialize::InputArchive archive = open_archive(path.string());
  return meta_from_archive(archive, path.string());
}

std::unique_ptr<NetworkPolicy> NetworkPolicy::load_checkpoint(const std::filesystem::path& path,
                                                              std::optional<NetworkKind> expected) {
  const std::string p = path.string();
  torch::serialize::InputArchive archive = open_archive(p);
  const CheckpointMeta meta = meta_from_archive(archive, p);
  if (meta.obs_spec_version != kObservationSpecVersion)
    throw std::runtime_error("checkpoint '" + p + "': saved for observation spec version " +
                             std::to_string(meta.obs_spec_version) + ", this build reads version " +
                             std::to_string(kObservationSpecVersion));
  if (!is_network_kind_name(meta.network))
    throw std::runtime_error("checkpoint '" + p + "': field 'network' is '" + meta.network +
                             "', not a known network");
  NetworkConfig config;
  config.kind = network_kind_from_name(meta.network);
  if (expected && *expected != config.kind)
    throw std::runtime_error("checkpoint '" + p + "': holds network '" + meta.network +
                             "', expected '" + std::string(network_kind_info(*expected).name) + "'");
  config.log_std = log_std_mode_from_name(meta.log_std_mode, p);
  config.gait_clock = meta.gait_clock;
  auto policy = std::make_unique<NetworkPolicy>(config, meta.seed);
  try {
    policy->impl_->net->load(archive);
  } catch (const c10::Error& e) {
    throw std::runtime_error("checkpoint '" + p + "': weights do not fit network '" +
                             meta.network + "' (" + e.msg().substr(0, e.msg().find('\n')) + ")");
  }
  policy->meta_ = meta;
  return policy;
}

// ---- TorchScript ------------------------------------------------------------------------------

namespace {

class TorchScriptPolicy final : public Policy {
 public:
  explicit TorchScriptPolicy(const std::filesystem::path& path) : path_(path.string()) {
    try {
      module_ = torch::jit::load(path_);
    } catch (const std::exception& e) {
      throw std::runtime_error("TorchScript file '" + path_ + "': cannot be loaded (" +
                               std::string(e.what()).substr(0, std::string(e.what()).find('\n')) +
                               ")");
    }
    module_.eval();
    inputs_.fields = field_bit(ObsField::kProprioHistory) | field_bit(ObsField::kCommand);
    if (module_.hasattr("unipoint_spec_version")) {
      const c10::IValue v = module_.attr("unipoint_spec_version");
      if (!v.isInt() || v.toInt() != kObservationSpecVersion)
        throw std::runtime_error("TorchScript file '" + path_ +
                                 "': attribute 'unipoint_spec_version' is " + v.tagKind() + " " +
                                 (v.isInt() ? std::to_string(v.toInt()) : "") +
                                 ", this build reads observation spec " +
                                 std::to_string(kObservationSpecVersion));
    }
    if (module_.hasattr("unipoint_inputs")) {
      const c10::IValue v = module_.attr("unipoint_inputs");
      if (!v.isList())
        throw std::runtime_error("TorchScript file '" + path_ +
                                 "': attribute 'unipoint_inputs' must be List[str]");
      inputs_.fields = 0;
      for (const c10::IValue& name : v.toListRef()) {
        if (!name.isString())
          throw std::runtime_error("TorchScript file '" + path_ +
                                   "': attribute 'unipoint_inputs' must be List[str]");
        try {
          inputs_.fields |= field_bit(obs_field_from_name(name.toStringRef()));
        } catch (const std::runtime_error& e) {
          throw std::runtime_error("TorchScript file '" + path_ + "': attribute 'unipoint_inputs': " +
                                   e.what());
        }
      }
    }
    if (module_.hasattr("unipoint_num_tokens"))
      inputs_.num_tokens = static_cast<int>(module_.attr("unipoint_num_tokens").toInt());
  }

  std::string name() const override { return "torchscript:" + path_; }
  PolicyInputs inputs() const override { return inputs_; }
  void reset(std::span<const int>) override {}

  PolicyResult act(const Observation& obs, ActMode mode, RandomEngine*, ActionBatch* out) override {
    if (mode != ActMode::kMean) return error_result(name(), "TorchScript policies act by mean only");
    try {
      torch::NoGradGuard no_grad;
      const nets::TorchObs t = nets::to_torch(obs, inputs_.fields, inputs_.num_tokens);
      c10::Dict<std::string, at::Tensor> dict;
      const torch::Tensor* fields[] = {&t.proprio_history, &t.command, &t.tokens, &t.token_mask,
                                       &t.height_map, &t.depth, &t.privileged, &t.gait_clock};
      for (int i = 0; i < kNumObsFields; ++i)
        if (inputs_.fields & (1u << i))
          dict.insert(std::string(obs_field_name(static_cast<ObsField>(i))), *fields[i]);
      const c10::IValue result = module_.forward({dict});
      if (!result.isTensor())
        return {PolicyStatus::kWrongShape, "policy '" + name() + "': forward returned " +
                                               result.tagKind() + ", expected Tensor [B, 23]"};
      const torch::Tensor a = result.toTensor();
      out->actions = to_float_tensor(a);
      if (a.dim() != 2) {
        return {PolicyStatus::kWrongShape, "policy '" + name() + "': returned shape " +
                                               out->actions.shape_string() + ", expected [" +
                                               std::to_string(obs.batch) + ", 23]"};
      }
    } catch (const std::exception& e) {
      return error_result(name(), std::string(e.what()).substr(0, std::string(e.what()).find('\n')));
    }
    return check_actions(out->actions, obs.batch, kNumActions, name());
  }

 private:
  std::string path_;
  torch::jit::Module module_;
  PolicyInputs inputs_;
};

}  // namespace

std::unique_ptr<Policy> open_torchscript_policy(const std::filesystem::path& path) {
  return std::make_unique<TorchScriptPolicy>(path);
}

std::int64_t torchscript_parameter_count(const std::filesystem::path& path) {
  try {
    torch::jit::Module m = torch::jit::load(path.string());
    std::int64_t n = 0;
    for (const auto& p : m.parameters()) n += p.numel();
    // exported policies often hold frozen weights as buffers
    for (const auto& b : m.buffers()) n += b.numel();
    return n;
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace unipoint
