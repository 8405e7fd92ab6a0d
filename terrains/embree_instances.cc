#include "terrains/embree_instances.h"

#include <embree3/rtcore.h>

#include <stdexcept>
#include <string>

namespace unipoint {

EmbreeInstanceScene::EmbreeInstanceScene(std::shared_ptr<EmbreeDevice> device)
    : device_(std::move(device)) {
  if (!device_) throw std::invalid_argument("EmbreeInstanceScene needs a device");
  scene_ = rtcNewScene(device_->handle());
  // the top level is rebuilt every physics substep: fast build over a few dozen instances
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_LOW);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_ROBUST);
  device_->throw_if_error("EmbreeInstanceScene");
}

EmbreeInstanceScene::~EmbreeInstanceScene() {
  for (RTCGeometry g : instances_) rtcReleaseGeometry(g);
  if (scene_) rtcReleaseScene(scene_);
}

void EmbreeInstanceScene::check_index(std::uint32_t index, const char* what) const {
  if (index >= instances_.size()) {
    throw std::out_of_range(std::string("EmbreeInstanceScene::") + what + ": instance " +
                            std::to_string(index) + " of " + std::to_string(instances_.size()));
  }
}

std::uint32_t EmbreeInstanceScene::add(std::shared_ptr<const EmbreeScene> scene) {
  if (!scene) throw std::invalid_argument("EmbreeInstanceScene::add: no scene");
  RTCGeometry g = rtcNewGeometry(device_->handle(), RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(g, scene->handle());
  const auto index = static_cast<std::uint32_t>(instances_.size());
  // geometry id = instance index, so that RTCHit::instID[0] is the index directly
  rtcAttachGeometryByID(scene_, g, index);
  instances_.push_back(g);
  used_.push_back(std::move(scene));
  set_pose(index, Eigen::Isometry3f::Identity());
  device_->throw_if_error("EmbreeInstanceScene::add");
  return index;
}

void EmbreeInstanceScene::set_scene(std::uint32_t index, std::shared_ptr<const EmbreeScene> scene) {
  check_index(index, "set_scene");
  if (!scene) throw std::invalid_argument("EmbreeInstanceScene::set_scene: no scene");
  rtcSetGeometryInstancedScene(instances_[index], scene->handle());
  rtcCommitGeometry(instances_[index]);
  used_[index] = std::move(scene);
  committed_ = false;
}

void EmbreeInstanceScene::set_pose(std::uint32_t index, const Eigen::Isometry3f& X_W_instance) {
  check_index(index, "set_pose");
  // Embree's 3x4 column-major layout is Eigen's default storage of the affine part
  const Eigen::Matrix<float, 3, 4> m = X_W_instance.affine();
  rtcSetGeometryTransform(instances_[index], 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m.data());
  rtcCommitGeometry(instances_[index]);
  committed_ = false;
}

void EmbreeInstanceScene::commit() {
  rtcCommitScene(scene_);
  device_->throw_if_error("EmbreeInstanceScene::commit");
  committed_ = true;
}

std::size_t EmbreeInstanceScene::intersect(std::span<const Ray> rays,
                                           std::span<RayHit> hits) const {
  if (!committed_) {
    throw std::logic_error("EmbreeInstanceScene::intersect: changed since the last commit()");
  }
  return detail::intersect_rtc_scene(scene_, rays, hits);
}

}  // namespace unipoint
