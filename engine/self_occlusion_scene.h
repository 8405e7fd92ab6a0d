#pragma once
// The robot's own links as ray-cast geometry, so that the sensors' rays stop on the robot
// (self-occlusion): a ray toward the robot's own arm ends on the arm, and the sensor rig drops it
// (points on the robot are never returned).
//
// Geometry: each body's visual shapes (meshes, boxes, spheres, cylinders of every link fixed to
// it) as one EmbreeScene in the body frame, built once per environment. The per-environment
// EmbreeInstanceScene holds the terrain tile's shared scene as instance 0 and one instance per
// body, moved to the body poses every physics substep — no triangle BVH is rebuilt, only the top
// level over ~30 instances.

#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <vector>

#include "robots/robot_model.h"
#include "terrains/embree_instances.h"
#include "terrains/embree_scene.h"
#include "terrains/terrain_mesh.h"

namespace unipoint {

// The visual shapes of the links of `body`, triangulated in the body frame (degenerate triangles
// of the mesh files dropped). Empty when the body has no visual geometry.
TerrainMesh body_visual_mesh(const RobotModel& model, int body);

// The terrain and the robot as the sensors see them. Each view leaves out one body: the one a
// sensor is mounted on. A real mount keeps its sensor's field of view clear, while the model's
// simple link shapes would not (the DR02 head sphere lies right under the JT128 and would hide
// 60 deg around straight down); every other link — arms, torso, legs — occludes.
class SelfOcclusionScene {
 public:
  static constexpr std::uint32_t kTerrainInstance = 0;

  // One view per entry of `view_excluded_body` (a body index, or -1 to leave nothing out).
  SelfOcclusionScene(std::shared_ptr<const RobotModel> model, std::vector<int> view_excluded_body);

  // The terrain of the episode (the robot's scenes are built on its Embree device).
  void set_terrain(std::shared_ptr<const EmbreeScene> terrain);
  // Takes every body's pose in the world (RobotModel::bodies() order) for the views' next use.
  void update(const std::vector<Eigen::Isometry3d>& X_W_bodies);

  // Terrain plus robot as of the last update(); valid after set_terrain() and update(). A view
  // is moved and committed here, on first use after an update (about 50 us each), so a view
  // that casts nothing in a substep (a camera between frames) costs nothing.
  const RayScene& scene(std::size_t view);
  std::size_t num_views() const { return views_.size(); }
  // The body a hit in `view` landed on, or -1 for the terrain and for misses.
  int body_of(std::size_t view, const RayHit& hit) const;
  // Whether a hit landed on the robot.
  static bool on_robot(const RayHit& hit) {
    return hit.status == RayStatus::kHit && hit.instance != kTerrainInstance;
  }
  std::size_t num_robot_triangles() const { return robot_triangles_; }

 private:
  struct View {
    int excluded_body = -1;
    std::unique_ptr<EmbreeInstanceScene> scene;
    std::vector<int> instance_body;                       // by instance; -1 for the terrain
    std::vector<std::optional<std::uint32_t>> body_instance;  // by body
    bool stale = true;                                    // poses newer than the commit
  };
  void build(const std::shared_ptr<EmbreeDevice>& device);

  std::shared_ptr<const RobotModel> model_;
  std::shared_ptr<EmbreeDevice> device_;                 // the device the scenes below live on
  std::vector<std::shared_ptr<const EmbreeScene>> body_scenes_;  // by body; null if no geometry
  std::vector<View> views_;
  std::size_t robot_triangles_ = 0;
  std::vector<Eigen::Isometry3d> X_W_bodies_;  // as of the last update()
  bool updated_ = false;
};

}  // namespace unipoint
