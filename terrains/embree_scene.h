#pragma once
// Our narrow wrapper of Embree 3: a device and a committed scene of one triangle mesh, and batched
// ray casts against it. Nothing else in the project includes Embree headers; sensors (LiDAR,
// depth cameras, height and foot-sole scans) cast through RayScene::intersect() — an EmbreeScene,
// or an EmbreeInstanceScene (terrains/embree_instances.h) that instances several of them.
//
// Thread safety: a committed EmbreeScene is immutable; intersect() may be called from any number
// of threads at once. Devices and scenes are reference-counted by shared_ptr.

#include <Eigen/Core>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <span>
#include <string>

#include "terrains/terrain_mesh.h"

struct RTCDeviceTy;
struct RTCSceneTy;

namespace unipoint {

// An Embree device with an error callback. Errors raised inside Embree are recorded and turned
// into std::runtime_error by the call that caused them; bytes Embree allocates are counted.
class EmbreeDevice {
 public:
  // `config` is Embree's device configuration string ("" = defaults, e.g. "threads=1").
  explicit EmbreeDevice(const std::string& config = "");
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDeviceTy* handle() const { return device_; }
  // Throws std::runtime_error "<what>: Embree error <code>: <message>" if Embree reported an
  // error since the last check, and clears it.
  void throw_if_error(const std::string& what) const;
  // Bytes Embree currently holds for this device's scenes (from its memory monitor).
  std::int64_t allocated_bytes() const { return allocated_bytes_.load(); }

  // The process-wide shared device, made on first use.
  static std::shared_ptr<EmbreeDevice> shared();

 private:
  static void on_error(void* user, int code, const char* message);
  static bool on_memory(void* user, std::ptrdiff_t bytes, bool post);

  RTCDeviceTy* device_ = nullptr;
  mutable std::mutex error_mutex_;
  mutable std::string error_;  // first unreported error, "" if none
  std::atomic<std::int64_t> allocated_bytes_{0};
};

// A ray: origin and unit direction in the scene's (world) frame, searched over [tmin, tmax].
struct Ray {
  Eigen::Vector3f origin_W;
  Eigen::Vector3f dir_W;  // unit length (checked to 1e-4)
  float tmax = std::numeric_limits<float>::infinity();  // m
  float tmin = 0.0f;  // m; surfaces nearer than this are not seen (a sensor's own housing)
};

enum class RayStatus : std::uint8_t {
  kHit = 0,
  kMiss = 1,
  // non-finite origin/direction, NaN or negative tmax, tmin not in [0, tmax], or a non-unit
  // direction: answered without reaching Embree
  kRejected = 2,
};

struct RayHit {
  float distance = std::numeric_limits<float>::infinity();  // m along the ray; inf unless kHit
  std::uint32_t triangle = kNoTriangle;  // triangle index in the TerrainMesh; kNoTriangle unless kHit
  RayStatus status = RayStatus::kMiss;
  // the instance hit in an EmbreeInstanceScene (its index); 0 for a plain EmbreeScene
  std::uint32_t instance = 0;
  static constexpr std::uint32_t kNoTriangle = 0xffffffffu;
};

// Whether a ray passes the checks that keep bad rays away from Embree (see RayStatus::kRejected).
bool ray_is_valid(const Ray& ray);

// Anything rays are cast into. Committed scenes are immutable; intersect() is thread-safe.
class RayScene {
 public:
  virtual ~RayScene() = default;
  // Casts rays[i] into hits[i] (spans of equal size) through rtcIntersect1M in packets.
  // Returns the number of rejected rays; rejected rays never reach Embree.
  virtual std::size_t intersect(std::span<const Ray> rays, std::span<RayHit> hits) const = 0;
  // One ray.
  RayHit intersect(const Ray& ray) const;
};

namespace detail {
// The packet loop shared by the scene kinds: validates, casts into `scene`, fills hits (with the
// top-level instance index when the scene holds instances).
std::size_t intersect_rtc_scene(RTCSceneTy* scene, std::span<const Ray> rays,
                                std::span<RayHit> hits);
}  // namespace detail

// A committed scene of one triangle geometry (geometry id 0) made from a validated TerrainMesh.
// Both faces of a triangle are hit (no back-face culling), as in Bullet's rayTest.
class EmbreeScene final : public RayScene {
 public:
  // Validates the mesh (validate_mesh) before Embree sees it: Embree would silently drop
  // triangles with NaN or huge coordinates. `what` names the mesh in error messages.
  EmbreeScene(std::shared_ptr<EmbreeDevice> device, const TerrainMesh& mesh,
              const std::string& what = "terrain");
  ~EmbreeScene() override;
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  std::size_t intersect(std::span<const Ray> rays, std::span<RayHit> hits) const override;
  using RayScene::intersect;

  std::size_t num_triangles() const { return num_triangles_; }
  const std::shared_ptr<EmbreeDevice>& device() const { return device_; }
  // The committed Embree scene, for instancing by EmbreeInstanceScene only.
  RTCSceneTy* handle() const { return scene_; }

 private:
  std::shared_ptr<EmbreeDevice> device_;
  RTCSceneTy* scene_ = nullptr;
  std::size_t num_triangles_ = 0;
};

}  // namespace unipoint
