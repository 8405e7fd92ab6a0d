#include "benchmarks/env_perf.h"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>

#include "benchmarks/peers/mujoco_robot.h"
#include "benchmarks/report.h"
#include "core/version.h"
#include "engine/vec_env.h"

namespace unipoint {
namespace {

double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

// Runs `step` repeatedly for about `seconds`; returns calls per second.
template <typename F>
double rate(double seconds, F&& step) {
  for (int i = 0; i < 10; ++i) step();  // warm-up
  long calls = 0;
  const double start = now_s();
  double elapsed = 0;
  do {
    for (int i = 0; i < 25; ++i) step();
    calls += 25;
    elapsed = now_s() - start;
  } while (elapsed < seconds);
  return static_cast<double>(calls) / elapsed;
}

}  // namespace

std::vector<EnvPerfFigure> measure_env_performance(const EnvPerfOptions& o) {
  std::vector<EnvPerfFigure> out;
  const auto robot = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  const auto grid = std::make_shared<const TerrainGrid>(TerrainGridOptions{});
  const EnvConfig cfg;  // the paper's training setting: randomization and noise on
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kNumActions);

  // one environment, one thread, each terrain at level 4 (standing at the start of the tile)
  double flat_rate = 0;
  for (TerrainType t : kAllTerrainTypes) {
    Env env(robot, cfg, 0, 0);
    env.reset(grid->tile(t, 4), 0, Eigen::Vector3d::Zero());
    std::uint64_t episode = 1;
    const double r = rate(o.seconds_per_case, [&] {
      if (env.step(zero).done()) env.reset(grid->tile(t, 4), episode++, Eigen::Vector3d::Zero());
    });
    if (t == TerrainType::kStairs) flat_rate = r;
    out.push_back({"control_steps_per_s." + std::string(terrain_type_name(t)) + ".threads1", r,
                   "1/s"});
  }

  // VecEnv on 1 and 2 threads
  for (int threads : {1, 2}) {
    VecEnvConfig vc;
    vc.num_envs = o.vec_envs;
    vc.threads = threads;
    VecEnv venv(robot, grid, vc);
    venv.reset_all();
    std::vector<float> actions(static_cast<std::size_t>(o.vec_envs) * kNumActions, 0.0f);
    const double r = rate(o.seconds_per_case, [&] { venv.step(actions); });
    out.push_back({"vec_env_control_steps_per_s.threads" + std::to_string(threads),
                   r * o.vec_envs, "1/s"});
    out.push_back({"vec_env_control_steps_per_s_per_core.threads" + std::to_string(threads),
                   r * o.vec_envs / threads, "1/s"});
  }

  // MuJoCo's bare physics step of the same robot at the same dt
  MujocoRobot mj(robot->config.urdf, robot->config.urdf.parent_path() / "meshes", cfg.physics_dt_s,
                 robot->standing_base_height);
  const double mj_rate = rate(o.seconds_per_case, [&] { mj.step(); });
  out.push_back({"mujoco_bare_physics_steps_per_s", mj_rate, "1/s"});
  out.push_back({"mujoco_contacts", static_cast<double>(mj.contacts()), ""});
  const double ours_physics = flat_rate * cfg.substeps;
  out.push_back({"physics_steps_per_s_in_task_step.flat", ours_physics, "1/s"});
  out.push_back({"ratio_task_physics_rate_over_mujoco_bare", ours_physics / mj_rate, ""});

  // memory per environment: resident growth over 16 live, reset environments
  const double before = resident_bytes();
  {
    std::vector<std::unique_ptr<Env>> envs;
    for (int i = 0; i < 16; ++i) {
      envs.push_back(std::make_unique<Env>(robot, cfg, 0, i));
      envs.back()->reset(grid->tile(TerrainType::kStones, 9), 0, Eigen::Vector3d::Zero());
      envs.back()->step(zero);
    }
    out.push_back({"memory_per_env_bytes", (resident_bytes() - before) / 16.0, "B"});
  }
  return out;
}

std::string env_perf_json(const std::vector<EnvPerfFigure>& figures) {
  nlohmann::json figs = nlohmann::json::object(), units = nlohmann::json::object();
  for (const auto& f : figures) {
    figs[f.name] = f.value;
    units[f.name] = f.unit;
  }
  const BuildInfo b = build_info();
  nlohmann::json j = {{"figures", figs},
                      {"units", units},
                      {"machine", machine_description()},
                      {"build", b.version + " " + b.git_commit + " " + b.build_type},
                      {"note", "sensorless task step: 4 x 5 ms physics substeps with PD, rewards "
                               "(incl. height and sole scans) and termination; robot standing at "
                               "the tile start under zero actions, randomization on"}};
  return j.dump(2) + "\n";
}

}  // namespace unipoint
