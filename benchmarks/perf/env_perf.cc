// The sensorless task step per terrain type and MuJoCo's bare step of the same robot, as Google
// Benchmark cases (`unipoint perf env` measures the same and writes results/perf/env.json).
//   build/release/perf/perf_env [--benchmark_format=json]

#include <benchmark/benchmark.h>

#include "benchmarks/peers/mujoco_robot.h"
#include "engine/vec_env.h"

namespace unipoint {
namespace {

const std::shared_ptr<const RobotAsset>& robot() {
  static const auto r = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  return r;
}
const std::shared_ptr<const TerrainGrid>& grid() {
  static const auto g = std::make_shared<const TerrainGrid>(TerrainGridOptions{});
  return g;
}

void BM_EnvControlStep(benchmark::State& state) {
  const auto type = static_cast<TerrainType>(state.range(0));
  Env env(robot(), EnvConfig{}, 0, 0);
  env.reset(grid()->tile(type, 4), 0, Eigen::Vector3d::Zero());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kNumActions);
  std::uint64_t episode = 1;
  for (auto _ : state) {
    if (env.step(zero).done()) env.reset(grid()->tile(type, 4), episode++, Eigen::Vector3d::Zero());
  }
  state.SetLabel(std::string(terrain_type_name(type)));
  state.counters["control_steps_per_s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EnvControlStep)->DenseRange(0, 7)->Unit(benchmark::kMicrosecond);

void BM_VecEnvStep(benchmark::State& state) {
  VecEnvConfig c;
  c.num_envs = 8;
  c.threads = static_cast<int>(state.range(0));
  VecEnv venv(robot(), grid(), c);
  venv.reset_all();
  std::vector<float> actions(8 * kNumActions, 0.0f);
  for (auto _ : state) venv.step(actions);
  state.counters["control_steps_per_s"] = benchmark::Counter(8, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_VecEnvStep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MujocoBareStep(benchmark::State& state) {
  MujocoRobot mj(robot()->config.urdf, robot()->config.urdf.parent_path() / "meshes", 0.005,
                 robot()->standing_base_height);
  for (auto _ : state) mj.step();
  state.counters["physics_steps_per_s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["contacts"] = mj.contacts();
}
BENCHMARK(BM_MujocoBareStep)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace unipoint

BENCHMARK_MAIN();
