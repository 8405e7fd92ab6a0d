#pragma once
// Speed and memory of the sensorless task step, beside MuJoCo 2.2.2 stepping the same robot URDF
// at the same dt (`unipoint perf env`, benchmarks/perf/env_perf.cc).

#include <string>
#include <vector>

namespace unipoint {

struct EnvPerfFigure {
  std::string name;   // e.g. "control_steps_per_s.flat.threads1"
  double value = 0;
  std::string unit;
};

struct EnvPerfOptions {
  double seconds_per_case = 2.0;  // wall time spent measuring each case
  int vec_envs = 8;               // environments in the threaded cases
};

// Measures: the full sensorless control step (4 physics substeps, PD, rewards, scans,
// termination) per terrain type with the robot standing at the start under zero actions, on one
// thread and through VecEnv on 1 and 2 threads; MuJoCo's bare mj_step rate for the same URDF; the
// ratio of our physics-step rate to MuJoCo's; resident memory per environment.
std::vector<EnvPerfFigure> measure_env_performance(const EnvPerfOptions& options);

// {"figures": {name: value, ...}, "units": {...}, "machine": ..., "build": ...}
std::string env_perf_json(const std::vector<EnvPerfFigure>& figures);

}  // namespace unipoint
