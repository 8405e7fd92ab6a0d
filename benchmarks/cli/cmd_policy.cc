// `unipoint policy info NAME|FILE`: what a policy reads and returns, and (for built-in networks
// and checkpoints) its parameters and multiply-accumulates counted from the module graph.
// `unipoint policy list`: the built-in networks.

#include <iomanip>
#include <iostream>

#include "benchmarks/cli/command_registry.h"
#include "policies/network_policy.h"
#include "policies/policy.h"

namespace unipoint::cli {
namespace {

std::string field_list(const PolicyInputs& in) {
  std::string out;
  for (int i = 0; i < kNumObsFields; ++i) {
    const auto f = static_cast<ObsField>(i);
    if (!(in.fields & field_bit(f))) continue;
    FloatTensor shape;
    shape.shape = expected_shape(f, 1, in.num_tokens);
    std::string s = shape.shape_string();
    s.replace(1, 1, "B");  // [1, ...] -> [B, ...]
    out += (out.empty() ? "" : ", ") + std::string(obs_field_name(f)) + " " + s;
  }
  return out.empty() ? "(none)" : out;
}

void print_info(const std::string& spec) {
  std::unique_ptr<Policy> policy = open_policy(spec);
  const PolicyInputs in = policy->inputs();
  std::cout << "policy      " << policy->name() << "\n"
            << "obs spec    version " << kObservationSpecVersion << " (docs/observation.md)\n"
            << "inputs      " << field_list(in) << "\n"
            << "outputs     actions [B, " << policy->action_dim() << "]";
  auto* net = dynamic_cast<NetworkPolicy*>(policy.get());
  if (!net) {
    std::cout << " (deterministic)\n";
    if (spec.rfind("torchscript:", 0) == 0 || spec.ends_with(".pt") || spec.ends_with(".ts")) {
      const std::string path = spec.rfind("torchscript:", 0) == 0 ? spec.substr(12) : spec;
      const std::int64_t n = torchscript_parameter_count(path);
      std::cout << "parameters  " << std::fixed << std::setprecision(3) << n / 1e6
                << " M weights (parameters and buffers of the TorchScript module)\n"
                << "FLOPs       not counted for TorchScript modules\n";
    } else {
      std::cout << "parameters  unknown (plug-in)\nFLOPs       unknown (plug-in)\n";
    }
    return;
  }
  const auto& kind = network_kind_info(net->config().kind);
  std::cout << " (Gaussian mean), log_std [B, 23] clipped to [" << kLogStdMin << ", " << kLogStdMax
            << "], " << (net->config().log_std == LogStdMode::kStateDependent ? "state-dependent" : "state-independent")
            << "\n"
            << "network     " << kind.name << ": " << kind.description << "\n";
  const NetworkStats s = net->stats();
  std::cout << std::fixed << std::setprecision(3) << "parameters  " << s.actor_params / 1e6
            << " M actor (" << s.actor_params << ")\n"
            << "FLOPs       " << s.actor_macs / 1e6
            << " M multiply-accumulates per batch-1 forward (matrix products and convolutions)\n"
            << "critic      proprio_history, command, privileged [B, " << kPrivilegedDim << "] -> value; "
            << s.critic_params / 1e6 << " M parameters (training only)\n"
            << "blocks      " << std::left << std::setw(18) << "name" << std::right << std::setw(12)
            << "params" << std::setw(14) << "MMACs" << "\n";
  for (const auto& b : s.blocks)
    std::cout << "            " << std::left << std::setw(18) << b.name << std::right << std::setw(12)
              << b.params << std::setw(14) << b.macs / 1e6 << "\n";
  if (spec != kind.name) {
    const CheckpointMeta& m = net->meta();
    std::cout << "checkpoint  steps " << m.steps << ", wall time " << m.wall_time_s << " s, machine '"
              << m.machine << "', seed " << m.seed << ", git " << m.git_commit << ", saved "
              << m.saved_utc << "\n";
  }
}

const CommandRegistrar reg(40, "policy", [](CLI::App& app) {
  CLI::App* policy = app.add_subcommand("policy", "Inspect policies: built-in networks, checkpoints, plug-ins");
  policy->require_subcommand(1);
  CLI::App* info = policy->add_subcommand(
      "info", "Parameters, FLOPs, inputs and outputs of NAME|FILE (network name, *.ckpt, *.pt, "
              "*.so[?config], *.py, process:COMMAND)");
  auto spec = std::make_shared<std::string>();
  info->add_option("policy", *spec, "Network name or file")->required();
  info->callback([spec] { print_info(*spec); });
  CLI::App* list = policy->add_subcommand("list", "The built-in networks");
  list->callback([] {
    for (const auto& k : network_kinds())
      std::cout << std::left << std::setw(20) << k.name << k.description << "\n";
  });
});

}  // namespace
}  // namespace unipoint::cli
