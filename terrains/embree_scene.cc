#include "terrains/embree_scene.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace unipoint {
namespace {

const char* error_name(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "none";
    case RTC_ERROR_UNKNOWN: return "unknown";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "?";
}

// rays per rtcIntersect1M call: a stack buffer that stays in L1
constexpr std::size_t kPacket = 64;

}  // namespace

bool ray_is_valid(const Ray& r) {
  if (!r.origin_W.allFinite() || !r.dir_W.allFinite()) return false;
  if (std::isnan(r.tmax) || r.tmax < 0.0f) return false;
  if (!(r.tmin >= 0.0f && r.tmin <= r.tmax)) return false;  // also rejects a NaN or inf tmin
  return std::abs(r.dir_W.squaredNorm() - 1.0f) <= 2e-4f;
}

EmbreeDevice::EmbreeDevice(const std::string& config) {
  device_ = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (device_ == nullptr) {
    const RTCError code = rtcGetDeviceError(nullptr);
    throw std::runtime_error("Embree: cannot create a device (config '" + config + "'): " +
                             error_name(code));
  }
  rtcSetDeviceErrorFunction(
      device_,
      [](void* user, RTCError code, const char* message) {
        on_error(user, static_cast<int>(code), message);
      },
      this);
  rtcSetDeviceMemoryMonitorFunction(
      device_,
      [](void* user, ssize_t bytes, bool post) { return on_memory(user, bytes, post); }, this);
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

void EmbreeDevice::on_error(void* user, int code, const char* message) {
  auto* self = static_cast<EmbreeDevice*>(user);
  std::lock_guard<std::mutex> lock(self->error_mutex_);
  if (self->error_.empty()) {
    self->error_ = std::string("Embree error ") + error_name(static_cast<RTCError>(code)) + ": " +
                   (message ? message : "");
  }
}

bool EmbreeDevice::on_memory(void* user, std::ptrdiff_t bytes, bool /*post*/) {
  static_cast<EmbreeDevice*>(user)->allocated_bytes_ += bytes;
  return true;  // never refuse an allocation
}

void EmbreeDevice::throw_if_error(const std::string& what) const {
  std::string error;
  {
    std::lock_guard<std::mutex> lock(error_mutex_);
    error.swap(error_);
  }
  if (!error.empty()) throw std::runtime_error(what + ": " + error);
}

std::shared_ptr<EmbreeDevice> EmbreeDevice::shared() {
  static std::shared_ptr<EmbreeDevice> device = std::make_shared<EmbreeDevice>();
  return device;
}

EmbreeScene::EmbreeScene(std::shared_ptr<EmbreeDevice> device, const TerrainMesh& mesh,
                         const std::string& what)
    : device_(std::move(device)), num_triangles_(mesh.num_triangles()) {
  if (!device_) throw std::invalid_argument(what + ": EmbreeScene needs a device");
  validate_mesh(mesh, what);
  RTCDevice dev = device_->handle();
  RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree-owned copies of the arrays (Embree pads them as its SIMD loads need)
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                        mesh.num_vertices()));
  auto* i = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t),
      mesh.num_triangles()));
  if (v == nullptr || i == nullptr) {
    if (geom) rtcReleaseGeometry(geom);
    device_->throw_if_error(what);
    throw std::runtime_error(what + ": Embree could not allocate the geometry buffers");
  }
  std::memcpy(v, mesh.vertices.data(), mesh.vertices.size() * sizeof(float));
  std::memcpy(i, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
  rtcCommitGeometry(geom);
  scene_ = rtcNewScene(dev);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  // robust traversal: no ray slips between two triangles sharing an edge
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcAttachGeometryByID(scene_, geom, 0);
  rtcReleaseGeometry(geom);  // the scene holds it now
  rtcCommitScene(scene_);
  try {
    device_->throw_if_error(what);
  } catch (...) {
    rtcReleaseScene(scene_);
    throw;
  }
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
}

std::size_t EmbreeScene::intersect(std::span<const Ray> rays, std::span<RayHit> hits) const {
  return detail::intersect_rtc_scene(scene_, rays, hits);
}

RayHit RayScene::intersect(const Ray& ray) const {
  RayHit hit;
  intersect(std::span<const Ray>(&ray, 1), std::span<RayHit>(&hit, 1));
  return hit;
}

std::size_t detail::intersect_rtc_scene(RTCSceneTy* scene, std::span<const Ray> rays,
                                        std::span<RayHit> hits) {
  if (rays.size() != hits.size()) {
    throw std::invalid_argument("EmbreeScene::intersect: " + std::to_string(rays.size()) +
                                " rays but " + std::to_string(hits.size()) + " hit slots");
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // Every caller hands over rays in sweep or pixel order, neighbours next to each other, and
  // Embree's coherent stream mode then traces them as packets: a D435i frame cast 2.2-2.8x
  // faster (stairs 899 -> 317 us, beam 583 -> 271 us), the JT128's fan no slower (perf_sensor
  // BM_*Wrapper, session 5). The analytic-hit and crop-aware = full casting tests pass as before.
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(16) RTCRayHit packet[kPacket];
  std::size_t where[kPacket];  // packet slot -> ray index
  std::size_t rejected = 0;
  std::size_t next = 0;
  while (next < rays.size()) {
    // fill a packet with valid rays; rejected ones are answered directly
    unsigned n = 0;
    for (; next < rays.size() && n < kPacket; ++next) {
      const Ray& r = rays[next];
      if (!ray_is_valid(r)) {
        hits[next] = RayHit{std::numeric_limits<float>::infinity(), RayHit::kNoTriangle,
                            RayStatus::kRejected};
        ++rejected;
        continue;
      }
      RTCRayHit& rh = packet[n];
      rh.ray.org_x = r.origin_W.x();
      rh.ray.org_y = r.origin_W.y();
      rh.ray.org_z = r.origin_W.z();
      rh.ray.dir_x = r.dir_W.x();
      rh.ray.dir_y = r.dir_W.y();
      rh.ray.dir_z = r.dir_W.z();
      rh.ray.tnear = r.tmin;
      rh.ray.tfar = r.tmax;
      rh.ray.time = 0.0f;
      rh.ray.mask = 0xffffffffu;
      rh.ray.id = n;
      rh.ray.flags = 0;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      where[n++] = next;
    }
    if (n == 0) continue;
    rtcIntersect1M(scene, &context, packet, n, sizeof(RTCRayHit));
    for (unsigned k = 0; k < n; ++k) {
      const RTCRayHit& rh = packet[k];
      RayHit& out = hits[where[k]];
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        out = RayHit{};
      } else {
        // instID[0] is the instance's geometry id in the top-level scene; a plain scene has none
        const std::uint32_t inst = rh.hit.instID[0] == RTC_INVALID_GEOMETRY_ID ? 0u : rh.hit.instID[0];
        out = RayHit{rh.ray.tfar, rh.hit.primID, RayStatus::kHit, inst};
      }
    }
  }
  return rejected;
}

}  // namespace unipoint
