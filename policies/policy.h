#pragma once
// The policy interface every evaluator and trainer talks to. Torch-free: built-in networks,
// TorchScript files, C-ABI plug-ins and external processes all hide behind it, so the CLI and the
// benchmark harness never compile libtorch headers.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/random_stream.h"
#include "engine/observation.h"

namespace unipoint {

// What became of one act() call. Anything but kOk is a policy fault: the harness records the
// episode as such and goes on; the policy itself is never allowed to take the caller down.
enum class PolicyStatus {
  kOk = 0,
  kNonFinite,   // an action was NaN or infinite
  kWrongShape,  // the policy returned a different number of actions than B x 23
  kCrashed,     // the plug-in process died or closed its pipe
  kTimeout,     // the plug-in process did not answer in time
  kError,       // the plug-in reported an error, or the request was malformed
};
std::string_view policy_status_name(PolicyStatus s);

struct PolicyResult {
  PolicyStatus status = PolicyStatus::kOk;
  std::string message;  // empty when ok; otherwise one line naming policy, call and cause
  bool ok() const { return status == PolicyStatus::kOk; }
};

// Deterministic mean (evaluation) or a Gaussian sample with its log-probability (training).
enum class ActMode { kMean, kSample };

struct ActionBatch {
  FloatTensor actions;   // [B, 23]
  FloatTensor log_prob;  // [B], only in kSample mode
};

// Which observation fields a policy reads, and the token count it expects.
struct PolicyInputs {
  ObsFieldMask fields = 0;
  int num_tokens = kNumTokens;
};

// Not thread-safe: open one Policy per worker thread (the harness's one EpisodeRunner per worker).
class Policy {
 public:
  virtual ~Policy() = default;

  // "unipoint", "torchscript:policy.pt", "plugin:libfoo.so", "process:python3 p.py".
  virtual std::string name() const = 0;
  virtual PolicyInputs inputs() const = 0;
  virtual int action_dim() const { return kNumActions; }

  // Clears per-environment state (recurrent memory) of the listed environments.
  virtual void reset(std::span<const int> env_ids) = 0;

  // Fills out->actions [B, 23] from `obs`. Never throws for a policy fault; returns it.
  // kSample needs `rng` (one stream for the batch) and is supported by built-in networks only.
  virtual PolicyResult act(const Observation& obs, ActMode mode, RandomEngine* rng,
                           ActionBatch* out) = 0;

  // The cross-attention weight of each token in the last act() call (batch row 0), averaged over
  // heads: [num_tokens], zero for padded tokens. Empty for policies without point
  // cross-attention (the renderer colours tokens by it).
  virtual std::vector<float> last_attention() const { return {}; }

  // Convenience: the mean actions.
  PolicyResult act_mean(const Observation& obs, ActionBatch* out) {
    return act(obs, ActMode::kMean, nullptr, out);
  }
};

// Checks that `actions` holds exactly batch x action_dim finite floats; the fault checker every
// plug-in adapter runs on what comes back.
PolicyResult check_actions(const FloatTensor& actions, int batch, int action_dim,
                           const std::string& policy_name);

// Opens a policy by name or file:
//   a built-in network name ("unipoint", "blind", ... see network_kind.h), fresh weights from `seed`;
//   "ckpt:FILE" or a file saved by save_checkpoint (*.ckpt);
//   "torchscript:FILE" or *.pt / *.ts — a TorchScript module (docs/observation.md);
//   "plugin:FILE" or *.so — a C-ABI plug-in (policies/include/unipoint/policy_plugin.h);
//   "process:COMMAND ARGS" or *.py — an external process (docs/observation.md, wire protocol).
// Throws std::runtime_error naming the file and what was wrong.
std::unique_ptr<Policy> open_policy(const std::string& spec, std::uint64_t seed = 1);

}  // namespace unipoint
