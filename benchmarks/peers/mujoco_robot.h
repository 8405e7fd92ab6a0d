#pragma once
// The project's robot URDF compiled by MuJoCo 2.2.2 (Debian libmujoco-dev), as the peer reference
// of the environment benchmark: the same links, masses, inertias, joints and collision shapes,
// with a floating base over a ground plane and the same physics step.

#include <filesystem>
#include <memory>

struct mjModel_;
struct mjData_;

namespace unipoint {

class MujocoRobot {
 public:
  // Converts the URDF (meshes resolved from `mesh_dir`, visuals discarded) to MJCF, adds a free
  // joint under the root link and a ground plane, and loads it with timestep `dt`. Throws
  // std::runtime_error with MuJoCo's message when it cannot.
  MujocoRobot(const std::filesystem::path& urdf, const std::filesystem::path& mesh_dir, double dt,
              double base_height);
  ~MujocoRobot();
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;

  void step();
  int num_dofs() const;  // nv
  int contacts() const;  // active contacts after the last step
  double base_height() const;

 private:
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
};

}  // namespace unipoint
