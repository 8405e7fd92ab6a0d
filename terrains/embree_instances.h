#pragma once
// A two-level Embree scene: instances of committed EmbreeScenes (their BVHs shared, never copied),
// each placed by its own rigid transform that can be moved and re-committed cheaply. It is what
// lets one environment see the shared terrain together with its own robot's links, which move
// every physics substep (self-occlusion), without rebuilding any triangle BVH.
//
// Thread safety: add/set_*/commit belong to one owner thread; intersect() after commit() may be
// called from any number of threads until the next change.

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <vector>

#include "terrains/embree_scene.h"

struct RTCGeometryTy;

namespace unipoint {

class EmbreeInstanceScene final : public RayScene {
 public:
  explicit EmbreeInstanceScene(std::shared_ptr<EmbreeDevice> device);
  ~EmbreeInstanceScene() override;
  EmbreeInstanceScene(const EmbreeInstanceScene&) = delete;
  EmbreeInstanceScene& operator=(const EmbreeInstanceScene&) = delete;

  // Adds an instance of `scene` (kept alive here) at the identity pose; returns its index, which
  // hits report as RayHit::instance. Instances are numbered 0, 1, ... in the order added.
  std::uint32_t add(std::shared_ptr<const EmbreeScene> scene);
  // Points instance `index` at another scene (a new terrain tile).
  void set_scene(std::uint32_t index, std::shared_ptr<const EmbreeScene> scene);
  // Pose of the instance's own frame in the world: p_W = X_W_instance * p_instance.
  void set_pose(std::uint32_t index, const Eigen::Isometry3f& X_W_instance);
  // Rebuilds the top-level BVH over the instances (tens of microseconds); needed after any
  // add/set_* before the next intersect().
  void commit();

  // Throws std::logic_error when changed since the last commit().
  std::size_t intersect(std::span<const Ray> rays, std::span<RayHit> hits) const override;
  using RayScene::intersect;

  std::size_t size() const { return instances_.size(); }

 private:
  void check_index(std::uint32_t index, const char* what) const;

  std::shared_ptr<EmbreeDevice> device_;
  RTCSceneTy* scene_ = nullptr;
  std::vector<RTCGeometryTy*> instances_;                 // instance geometries, by index
  std::vector<std::shared_ptr<const EmbreeScene>> used_;  // the scene each instance shows
  bool committed_ = false;
};

}  // namespace unipoint
