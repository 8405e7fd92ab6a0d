#pragma once
// Built-in networks and TorchScript files as Policy objects, and network checkpoints. Torch-free
// header (pimpl); the torch side lives in policies/torch_policies.cc.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "policies/network_kind.h"
#include "policies/policy.h"

namespace unipoint {

// Training metadata stored in every checkpoint next to the weights.
struct CheckpointMeta {
  std::string network;                                 // NetworkKind name, e.g. "unipoint"
  std::uint32_t obs_spec_version = kObservationSpecVersion;
  std::string log_std_mode = "state_independent";     // or "state_dependent"
  bool gait_clock = false;                             // the actor reads ObsField::kGaitClock
  std::int64_t steps = 0;                              // environment steps trained
  double wall_time_s = 0;                              // training wall time
  std::string machine;                                 // host name
  std::uint64_t seed = 0;                              // run seed
  std::string git_commit;                              // commit of the training build
  std::string saved_utc;                               // ISO 8601 time of saving
};

namespace nets {
class ActorCriticImpl;
}

class NetworkPolicy final : public Policy {
 public:
  // Fresh weights drawn from `seed`.
  NetworkPolicy(const NetworkConfig& config, std::uint64_t seed);
  ~NetworkPolicy() override;

  std::string name() const override;
  PolicyInputs inputs() const override;
  void reset(std::span<const int> env_ids) override;
  PolicyResult act(const Observation& obs, ActMode mode, RandomEngine* rng,
                   ActionBatch* out) override;
  std::vector<float> last_attention() const override;

  const NetworkConfig& config() const { return config_; }
  NetworkStats stats() const;
  // Value estimates [B] from the asymmetric critic (needs the privileged field).
  FloatTensor value(const Observation& obs) const;
  // Log-std [B, 23] after clipping.
  FloatTensor log_std(const Observation& obs) const;

  // Writes weights and `meta` (its network field is set from this policy) atomically.
  void save_checkpoint(const std::filesystem::path& path, CheckpointMeta meta) const;
  // Loads a checkpoint; with `expected` set, one of another network kind is an error, and one
  // of another observation spec version always is.
  static std::unique_ptr<NetworkPolicy> load_checkpoint(
      const std::filesystem::path& path, std::optional<NetworkKind> expected = std::nullopt);
  const CheckpointMeta& meta() const { return meta_; }

  // Batch-1 mean actions of the linear-attention UniPoint kinds run through a plain-Eigen
  // forward (policies/unipoint_fast.h) unless disabled; on by default.
  void set_fast_path(bool enabled);

  // The torch module (policies-private users: trainer, tests); see policies/networks.h.
  nets::ActorCriticImpl& module() const;

 private:
  struct Impl;
  NetworkConfig config_;
  CheckpointMeta meta_;
  std::unique_ptr<Impl> impl_;
};

// Reads only the metadata of a checkpoint (for `unipoint policy info`).
CheckpointMeta read_checkpoint_meta(const std::filesystem::path& path);

// A TorchScript module per the convention in docs/observation.md.
std::unique_ptr<Policy> open_torchscript_policy(const std::filesystem::path& path);

// Parameters plus buffers of a TorchScript module (-1 if the file cannot be read).
std::int64_t torchscript_parameter_count(const std::filesystem::path& path);

}  // namespace unipoint
