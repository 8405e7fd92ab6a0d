// Physics cost of the DR02 humanoid: steps per second of the robot standing on flat ground under
// PD (single thread, dt 5 ms, 10 solver iterations, the settings of robots/physics_world.h), with
// contact points per step as a counter, and the variants that show where the time goes; plus the
// cost of loading the model and of building it into a world (done at every DR reset).
//
//   build/<preset>/perf/perf_robot [--benchmark_filter=Standing]

#include <benchmark/benchmark.h>

#include <string>

#include "robots/physics_world.h"
#include "robots/robot.h"

namespace unipoint {
namespace {

const std::string kYaml = std::string(UNIPOINT_SOURCE_DIR) + "/robots/dr02/robot.yaml";

const RobotAsset& asset() {
  static const RobotAsset a = load_robot(kYaml);
  return a;
}

// args: self-collision on/off, joint limits on/off, solver iterations
void BM_StandingStep(benchmark::State& state) {
  const RobotAsset& a = asset();
  PhysicsSettings settings;
  settings.solver_iterations = static_cast<int>(state.range(2));
  PhysicsWorld world(settings);
  world.add_ground_plane();
  BuildOptions o = standing_build_options(a, settings.dt);
  o.self_collision = state.range(0) != 0;
  o.joint_limits = state.range(1) != 0;
  SimRobot robot(a.model, world.world(), o);
  const ActuatorScales ones = ActuatorScales::ones(a.num_actions());
  // settle first: the numbers are those of a robot standing, not landing
  for (int s = 0; s < 200; ++s) {
    apply_pd(a, ones, a.default_action_q, &robot);
    world.step();
  }
  double contacts = 0, touching = 0;
  for (auto _ : state) {
    apply_pd(a, ones, a.default_action_q, &robot);
    world.step();
    const ContactStats c = world.contact_stats();
    contacts += c.manifold_points;
    touching += c.points;
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
  state.counters["contacts_per_step"] = contacts / static_cast<double>(state.iterations());
  state.counters["touching_per_step"] = touching / static_cast<double>(state.iterations());
  state.counters["base_z"] = robot.base_pose().translation().z();
}
BENCHMARK(BM_StandingStep)
    ->ArgNames({"selfcol", "limits", "iters"})
    ->Args({1, 1, 10})
    ->Args({0, 1, 10})
    ->Args({1, 0, 10})
    ->Args({0, 0, 10})
    ->Args({1, 1, 20});

// Random residual targets at 50 Hz under PD alone: the robot soon falls and lies on the ground,
// the many-contact case (compare MEASUREMENTS.md's fallen proxy).
void BM_RandomActionStep(benchmark::State& state) {
  const RobotAsset& a = asset();
  PhysicsWorld world;
  world.add_ground_plane();
  SimRobot robot(a.model, world.world(), standing_build_options(a, world.settings().dt));
  const ActuatorScales ones = ActuatorScales::ones(a.num_actions());
  RandomEngine rng = make_stream(1, 0, 0, StreamPurpose::kGeneric);
  Eigen::VectorXd target = a.default_action_q;
  std::int64_t step = 0;
  double contacts = 0;
  for (auto _ : state) {
    if (step++ % 4 == 0)
      for (int i = 0; i < a.num_actions(); ++i)
        target[i] = a.default_action_q[i] + a.config.action_scale * uniform(rng, -0.2, 0.2);
    apply_pd(a, ones, target, &robot);
    world.step();
    contacts += world.contact_stats().manifold_points;
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
  state.counters["contacts_per_step"] = contacts / static_cast<double>(state.iterations());
  state.counters["base_z"] = robot.base_pose().translation().z();
}
BENCHMARK(BM_RandomActionStep);

void BM_LoadRobot(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(load_robot(kYaml));
}
BENCHMARK(BM_LoadRobot)->Unit(benchmark::kMillisecond);

void BM_BuildIntoWorld(benchmark::State& state) {
  const RobotAsset& a = asset();
  PhysicsWorld world;
  world.add_ground_plane();
  const BuildOptions o = standing_build_options(a, world.settings().dt);
  for (auto _ : state) {
    SimRobot robot(a.model, world.world(), o);
    benchmark::DoNotOptimize(robot.multibody());
  }
}
BENCHMARK(BM_BuildIntoWorld)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace unipoint

BENCHMARK_MAIN();
