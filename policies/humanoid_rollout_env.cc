#include "policies/humanoid_rollout_env.h"

#include "robots/robot.h"
#include "terrains/terrain_grid.h"

namespace unipoint {

HumanoidRolloutEnv::HumanoidRolloutEnv(const VecEnvConfig& config, std::uint64_t grid_seed)
    : control_dt_s_(config.env.control_dt_s()) {
  const std::filesystem::path robot_yaml =
      config.env.robot_yaml.empty() ? default_robot_yaml() : config.env.robot_yaml;
  robot_ = std::make_shared<const RobotAsset>(load_robot(robot_yaml));
  TerrainGridOptions go;
  go.seed = grid_seed;
  go.level0_values = config.curriculum.level0_values;
  grid_ = std::make_shared<const TerrainGrid>(go);
  venv_ = std::make_unique<VecEnv>(robot_, grid_, config);
}

}  // namespace unipoint
