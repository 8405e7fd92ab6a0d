#pragma once
// The built-in networks (DESIGN.md "Policies", the paper's Baselines section), torch-free: names,
// the observation fields each reads, and what `unipoint policy info` prints.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/observation.h"

namespace unipoint {

enum class NetworkKind {
  kUniPoint,          // linear self-attention + proprio-queried cross-attention, 0.1 m voxels
  kUniPointSoftmax,   // the same with standard softmax self-attention
  kUniPointVoxel005,  // the same network on 0.05 m voxels (8x the tokens: K = 640 per frame)
  kUniPointVoxel02,   // the same network on 0.2 m voxels (400 tokens, more of them padding)
  kBlind,             // proprio history + command only
  kHeightSampling,    // 0.1 m base-frame height map + proprio
  kDepthCnn,          // front and rear depth images through a DPL-style CNN + proprio
  kConcat,            // UniPoint's point path, cross-attention replaced by an MLP
};

struct NetworkKindInfo {
  NetworkKind kind;
  std::string_view name;         // CLI / checkpoint name
  std::string_view description;  // one line
  ObsFieldMask actor_fields;     // what the actor reads (the critic adds privileged)
  int num_tokens;                // N when tokens are read, else 0
};

const std::vector<NetworkKindInfo>& network_kinds();
const NetworkKindInfo& network_kind_info(NetworkKind kind);
// Throws std::runtime_error listing the valid names.
NetworkKind network_kind_from_name(std::string_view name);
bool is_network_kind_name(std::string_view name);
// `unipoint train --policy`'s names: the short names height and cnn beside the network
// names. Throws std::runtime_error listing both.
NetworkKind policy_kind_from_name(std::string_view name);

// How the Gaussian head's log-std is produced; both are clipped to [kLogStdMin, kLogStdMax].
enum class LogStdMode { kStateIndependent, kStateDependent };
inline constexpr float kLogStdMin = -6.0f;
inline constexpr float kLogStdMax = 2.0f;

struct NetworkConfig {
  NetworkKind kind = NetworkKind::kUniPoint;
  LogStdMode log_std = LogStdMode::kStateIndependent;
  float init_log_std = 0.0f;  // initial value of the state-independent log-std
  // Also reads the gait clock (ObsField::kGaitClock, appended to the proprio input after the
  // command): not in the paper; for policies trained with a contact schedule
  // (the gait_contact reward term). Checkpoints record it.
  bool gait_clock = false;
};

// What the actor of `config` reads: its kind's fields, plus the gait clock when it has one.
ObsFieldMask actor_fields(const NetworkConfig& config);

// Sizes counted from a built network (policies/networks.cc walks the module tree).
struct NetworkStats {
  std::int64_t actor_params = 0;   // everything the deployed policy needs
  std::int64_t critic_params = 0;  // training-only value network
  double actor_macs = 0;           // multiply-accumulates of one batch-1 actor forward
  // per top-level actor block: name, parameters, multiply-accumulates at batch 1
  struct Block {
    std::string name;
    std::int64_t params = 0;
    double macs = 0;
  };
  std::vector<Block> blocks;
};

// Builds a network of `config` with weights from `seed` and counts it.
NetworkStats network_stats(const NetworkConfig& config);

}  // namespace unipoint
