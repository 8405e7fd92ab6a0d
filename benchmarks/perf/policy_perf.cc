// Policy forward cost: every built-in network at batch 1 (deployment) and batch 256 (training
// rollouts), one libtorch thread, and the round trip of each plug-in kind on the example policy.
//   build/release/perf/perf_policy [--benchmark_filter=unipoint]
// The compute table (`unipoint perf compute`) reports the same batch-1 figures with std and p99.

#include <benchmark/benchmark.h>

#include "policies/compute_table.h"
#include "policies/network_policy.h"
#include "policies/plugin_policy.h"
#include "policies/torch_runtime.h"

namespace unipoint {
namespace {

void BM_Network(benchmark::State& state, NetworkKind kind) {
  configure_torch_for_latency(1);
  NetworkConfig config;
  config.kind = kind;
  NetworkPolicy policy(config, 1);
  const Observation obs = benchmark_observation(static_cast<int>(state.range(0)), policy.inputs());
  ActionBatch out;
  for (auto _ : state) {
    policy.act_mean(obs, &out);
    benchmark::DoNotOptimize(out.actions.data.data());
  }
  const NetworkStats s = policy.stats();
  state.counters["params_M"] = static_cast<double>(s.actor_params) / 1e6;
  state.counters["MMACs"] = s.actor_macs / 1e6;
  state.counters["env_per_s"] = benchmark::Counter(static_cast<double>(state.range(0)),
                                                   benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Plugin(benchmark::State& state, const std::string& spec) {
  std::unique_ptr<Policy> policy = open_policy(spec);
  const Observation obs = benchmark_observation(static_cast<int>(state.range(0)), policy->inputs());
  ActionBatch out;
  for (auto _ : state) {
    policy->act_mean(obs, &out);
    benchmark::DoNotOptimize(out.actions.data.data());
  }
}

#define UNIPOINT_NET_BENCH(name, kind)                                          \
  BENCHMARK_CAPTURE(BM_Network, name, kind)->Arg(1)->Arg(256)->Unit(benchmark::kMicrosecond)
UNIPOINT_NET_BENCH(unipoint, NetworkKind::kUniPoint);
UNIPOINT_NET_BENCH(unipoint_softmax, NetworkKind::kUniPointSoftmax);
UNIPOINT_NET_BENCH(unipoint_voxel005, NetworkKind::kUniPointVoxel005);
UNIPOINT_NET_BENCH(blind, NetworkKind::kBlind);
UNIPOINT_NET_BENCH(height_sampling, NetworkKind::kHeightSampling);
UNIPOINT_NET_BENCH(depth_cnn, NetworkKind::kDepthCnn);
UNIPOINT_NET_BENCH(concat, NetworkKind::kConcat);

BENCHMARK_CAPTURE(BM_Plugin, c_abi, std::string("plugin:") + UNIPOINT_EXAMPLE_C_PLUGIN)
    ->Arg(1)->Arg(256)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Plugin, torchscript, std::string("torchscript:") + UNIPOINT_EXAMPLE_TORCHSCRIPT)
    ->Arg(1)->Arg(256)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Plugin, process_python, std::string("process:python3 ") + UNIPOINT_EXAMPLE_PROCESS_PLUGIN)
    ->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace unipoint

BENCHMARK_MAIN();
