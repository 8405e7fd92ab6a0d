// Ray casting of the simulated sensors, per terrain type (level 5, the robot standing at the
// tile's start): our casting path beside a bare rtcIntersect1M over the same rays in the same run
// (the overhead ratio), full versus crop-aware casting (rays actually cast), and the sensors' cost
// inside the control step beside the sensorless step (physics, rewards, scans).
//   build/release/perf/perf_sensor --benchmark_format=json > results/perf/sensors.json
// Cases: Jt128*/D435i* per terrain type 0..7 (terrains/terrain_types.h order); *Rig/mode:
// 0 full casting, 1 crop-aware, 2 crop-aware + self-occlusion (the training setting);
// BM_EnvStep also 3: mode 2 without points (the depth CNN's setting), 4: without points or images.

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <algorithm>
#include <map>
#include <mutex>

#include "engine/env.h"
#include "engine/self_occlusion_scene.h"
#include "engine/sensor_rig.h"
#include "terrains/terrain_grid.h"

namespace unipoint {
namespace {

const std::shared_ptr<const RobotAsset>& robot() {
  static const auto r = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  return r;
}
const std::shared_ptr<const TerrainGrid>& grid() {
  static const auto g = std::make_shared<const TerrainGrid>(TerrainGridOptions{});
  return g;
}

// The robot standing at a tile's start: its body and sensor poses, and the sensors' rays.
struct Scene {
  TerrainTile tile;
  std::vector<Eigen::Isometry3d> X_W_bodies;
  Eigen::Isometry3d X_WB, X_W_lidar, X_W_front, X_W_rear;
  std::vector<Ray> lidar_rays, camera_rays;  // one JT128 frame; one frame of both cameras
};

Eigen::Isometry3d sensor_pose(const std::vector<Eigen::Isometry3d>& X, const std::string& frame) {
  const RobotAsset& a = *robot();
  for (std::size_t i = 0; i < a.config.sensor_frames.size(); ++i) {
    if (a.config.sensor_frames[i] == frame) return a.model->link_pose(X, a.sensor_frame_links[i]);
  }
  throw std::runtime_error("no sensor frame " + frame);
}

void append_rays(const Eigen::Isometry3d& X_WS, const std::vector<Eigen::Vector3f>& dirs_S,
                 std::vector<Ray>* rays) {
  const Eigen::Matrix3f R = X_WS.linear().cast<float>();
  for (const Eigen::Vector3f& d : dirs_S) {
    rays->push_back(Ray{X_WS.translation().cast<float>(), (R * d).normalized(), 30.0f});
  }
}

const Scene& scene_of(int type) {
  static std::mutex mutex;
  static std::map<int, Scene> scenes;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = scenes.find(type);
  if (it != scenes.end()) return it->second;
  Scene s;
  s.tile = grid()->tile(static_cast<TerrainType>(type), 5);
  EnvConfig cfg;
  cfg.domain_randomization = false;
  Env env(robot(), cfg, 0, 0);
  env.reset(s.tile, 0, Eigen::Vector3d::Zero());
  s.X_W_bodies = env.state().X_W_bodies;
  s.X_WB = env.state().X_WB;
  s.X_W_lidar = sensor_pose(s.X_W_bodies, "jt128");
  s.X_W_front = sensor_pose(s.X_W_bodies, "d435i_front");
  s.X_W_rear = sensor_pose(s.X_W_bodies, "d435i_rear");
  const SensorRigConfig rig;
  const LidarRayPattern pattern =
      make_jt128_pattern(rig.jt128, load_lidar_channels(rig.jt128.channel_file));
  append_rays(s.X_W_lidar, pattern.direction_S, &s.lidar_rays);
  const auto camera_dirs = d435i_ray_directions(rig.d435i);
  append_rays(s.X_W_front, camera_dirs, &s.camera_rays);
  append_rays(s.X_W_rear, camera_dirs, &s.camera_rays);
  return scenes.emplace(type, std::move(s)).first->second;
}

void label(benchmark::State& state, std::size_t rays_per_iteration) {
  state.SetLabel(std::string(terrain_type_name(static_cast<TerrainType>(state.range(0)))));
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays_per_iteration),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}

// Embree alone: the same rays in one rtcIntersect1M call, reinitialized every iteration, in the
// coherent stream mode that EmbreeScene::intersect uses.
void bare(benchmark::State& state, const std::vector<Ray>& rays) {
  const Scene& s = scene_of(static_cast<int>(state.range(0)));
  std::vector<RTCRayHit> rh(rays.size());
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  for (auto _ : state) {
    for (std::size_t i = 0; i < rays.size(); ++i) {
      RTCRayHit& r = rh[i];
      r.ray.org_x = rays[i].origin_W.x();
      r.ray.org_y = rays[i].origin_W.y();
      r.ray.org_z = rays[i].origin_W.z();
      r.ray.dir_x = rays[i].dir_W.x();
      r.ray.dir_y = rays[i].dir_W.y();
      r.ray.dir_z = rays[i].dir_W.z();
      r.ray.tnear = 0.0f;
      r.ray.tfar = rays[i].tmax;
      r.ray.time = 0.0f;
      r.ray.mask = 0xffffffffu;
      r.ray.id = static_cast<unsigned>(i);
      r.ray.flags = 0;
      r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect1M(s.tile.embree->handle(), &context, rh.data(), static_cast<unsigned>(rh.size()),
                   sizeof(RTCRayHit));
    benchmark::DoNotOptimize(rh.data());
  }
  label(state, rays.size());
}

// Our wrapper: validation, packets of 64, hit records.
void wrapper(benchmark::State& state, const std::vector<Ray>& rays) {
  const Scene& s = scene_of(static_cast<int>(state.range(0)));
  std::vector<RayHit> hits(rays.size());
  for (auto _ : state) {
    s.tile.embree->intersect(rays, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  label(state, rays.size());
}

void BM_Jt128Bare(benchmark::State& state) { bare(state, scene_of(static_cast<int>(state.range(0))).lidar_rays); }
void BM_Jt128Wrapper(benchmark::State& state) { wrapper(state, scene_of(static_cast<int>(state.range(0))).lidar_rays); }
void BM_D435iBare(benchmark::State& state) { bare(state, scene_of(static_cast<int>(state.range(0))).camera_rays); }
void BM_D435iWrapper(benchmark::State& state) { wrapper(state, scene_of(static_cast<int>(state.range(0))).camera_rays); }

SensorRigConfig rig_config(int mode, bool lidar, bool cameras) {
  SensorRigConfig c;
  c.lidar = lidar;
  c.cameras = cameras;
  c.crop_aware_casting = mode >= 1;
  c.self_occlusion = mode >= 2;
  return c;
}

// The sensor rig's whole frame: rays from the pattern, casting, range noise and points (the
// robot's links moved every substep with self-occlusion). Rates count the pattern's rays, so
// crop-aware casting shows as a higher rate; `rays_cast_per_frame` is what reached Embree.
void rig_frame(benchmark::State& state, bool lidar) {
  const Scene& s = scene_of(static_cast<int>(state.range(0)));
  const int mode = static_cast<int>(state.range(1));
  SensorRig rig(rig_config(mode, lidar, !lidar));
  rig.reset(1, 0, 0);
  // as the Env does: the LiDAR's view leaves out the head, the cameras' the torso
  const RobotAsset& a = *robot();
  const auto body_of_link = [&](int link) { return a.model->links()[static_cast<std::size_t>(link)].body; };
  SelfOcclusionScene occlusion(a.model, {body_of_link(a.sensor_frame_links[0]), body_of_link(a.sensor_frame_links[1])});
  occlusion.set_terrain(s.tile.embree);
  occlusion.update(s.X_W_bodies);
  const RayScene* terrain = s.tile.embree.get();
  const SensorScenes scenes = mode >= 2 ? SensorScenes{&occlusion.scene(0), &occlusion.scene(1), &occlusion.scene(1)}
                                        : SensorScenes{terrain, terrain, terrain};
  // a JT128 frame is 10 substeps of 5 ms; a camera frame is one 1/60 s substep (both cameras)
  const double dt = lidar ? 0.005 : 1.0 / 60.0;
  const int substeps = lidar ? 10 : 1;
  double t = 0.0;
  std::size_t frames = 0;
  for (auto _ : state) {
    for (int k = 0; k < substeps; ++k) {
      if (mode >= 2) {
        // as the Env: new poses, then the view that casts now is moved and committed
        occlusion.update(s.X_W_bodies);
        occlusion.scene(lidar ? 0 : 1);
      }
      rig.on_substep(t, t + dt, scenes, s.X_WB, s.X_W_lidar, s.X_W_front, s.X_W_rear);
      t += dt;
    }
    ++frames;
  }
  const auto& c = rig.ray_counts();
  const std::size_t pattern = lidar ? c.lidar_pattern : c.camera_pattern;
  const std::size_t cast = lidar ? c.lidar_cast : c.camera_cast;
  label(state, pattern / std::max<std::size_t>(frames, 1));
  state.counters["rays_cast_per_frame"] = static_cast<double>(cast) / static_cast<double>(std::max<std::size_t>(frames, 1));
  state.counters["pattern_rays_per_cast_ray"] = static_cast<double>(pattern) / static_cast<double>(std::max<std::size_t>(cast, 1));
  state.counters["robot_hits_per_frame"] = static_cast<double>(c.on_robot) / static_cast<double>(std::max<std::size_t>(frames, 1));
}
void BM_Jt128Rig(benchmark::State& state) { rig_frame(state, true); }
void BM_D435iRig(benchmark::State& state) { rig_frame(state, false); }

BENCHMARK(BM_Jt128Bare)->DenseRange(0, 7)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Jt128Wrapper)->DenseRange(0, 7)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Jt128Rig)->ArgsProduct({benchmark::CreateDenseRange(0, 7, 1), {0, 1, 2}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_D435iBare)->DenseRange(0, 7)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_D435iWrapper)->DenseRange(0, 7)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_D435iRig)->ArgsProduct({benchmark::CreateDenseRange(0, 7, 1), {0, 1, 2}})->Unit(benchmark::kMicrosecond);

// Moving the robot's links in one per-environment view and committing it (view 0: the LiDAR's,
// without the head, every physics substep; 1: the cameras', without the torso, at 60 Hz).
void BM_SelfOcclusionUpdate(benchmark::State& state) {
  const Scene& s = scene_of(0);
  const RobotAsset& a = *robot();
  const auto body_of_link = [&](int link) { return a.model->links()[static_cast<std::size_t>(link)].body; };
  SelfOcclusionScene occlusion(a.model, {body_of_link(a.sensor_frame_links[0]), body_of_link(a.sensor_frame_links[1])});
  occlusion.set_terrain(s.tile.embree);
  for (auto _ : state) {
    occlusion.update(s.X_W_bodies);
    benchmark::DoNotOptimize(&occlusion.scene(static_cast<std::size_t>(state.range(0))));
  }
  state.counters["robot_triangles"] = static_cast<double>(occlusion.num_robot_triangles());
}
BENCHMARK(BM_SelfOcclusionUpdate)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The depth CNN's image degradation (sensors/depth_image_degradation.h) at the paper's training
// setting, on one camera's 88 x 64 frame as the D435i forms it in the scene of terrain 0: copying
// the lagged frame and degrading it, which SensorRig::policy_depth() does for both cameras at
// every control step of a policy that reads them (86.8 us per camera on session 14's Zen 4 VM,
// 8 % of BM_EnvStep/0/2's 2,202 us).
void BM_DepthImageDegradation(benchmark::State& state) {
  const Scene& s = scene_of(0);
  SensorRigConfig config;
  config.lidar = false;
  SensorRig rig(config);
  rig.reset(1, 0, 0);
  for (int k = 0; k < 8; ++k) rig.on_substep(k * 0.005, (k + 1) * 0.005, *s.tile.embree, s.X_WB, s.X_W_lidar, s.X_W_front, s.X_W_rear);
  const DepthImage raw = rig.depth(0);
  DegradationStreams rng = make_depth_image_streams(1, 0, 0);
  DepthImage image;
  std::size_t valid = 0;
  for (float z : raw.depth_m) valid += z > 0.0f;
  for (auto _ : state) {
    image = raw;
    degrade_depth_image(config.degradation, false, static_cast<float>(config.d435i.min_depth_m()), kDepthMaxRange,
                        &rng, &image);
    benchmark::DoNotOptimize(image.depth_m.data());
  }
  state.counters["valid_pixels"] = static_cast<double>(valid);
}
BENCHMARK(BM_DepthImageDegradation)->Unit(benchmark::kMicrosecond);

// One control step of a standing robot (4 physics substeps, PD, rewards, scans, termination):
// mode -1 without sensors, else with the LiDAR, both cameras and the point pipeline in that
// casting mode; mode 3 is mode 2 for a policy that reads only the images (the depth CNN: no
// LiDAR sweep, no cloud, SensorRigConfig::points off), mode 4 for one that reads neither (a
// blind policy in a bench beside a perceptive one). The sensors' cost per control step is the
// difference to mode -1.
void BM_EnvStep(benchmark::State& state) {
  const auto type = static_cast<TerrainType>(state.range(0));
  const int mode = static_cast<int>(state.range(1));
  EnvConfig cfg;
  cfg.simulate_sensors = mode >= 0;
  if (mode >= 0) cfg.sensors = rig_config(std::min(mode, 2), true, true);
  cfg.sensors.points = mode < 3;
  cfg.sensors.images = mode != 4;
  Env env(robot(), cfg, 0, 0);
  const TerrainTile tile = scene_of(static_cast<int>(type)).tile;
  env.reset(tile, 0, Eigen::Vector3d::Zero());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kNumActions);
  std::uint64_t episode = 1;
  std::size_t steps = 0, lidar_cast = 0, lidar_pattern = 0, camera_cast = 0;
  const auto count = [&] {
    if (!env.sensors()) return;
    const auto& c = env.sensors()->ray_counts();  // since the episode's reset
    lidar_cast += c.lidar_cast;
    lidar_pattern += c.lidar_pattern;
    camera_cast += c.camera_cast;
  };
  for (auto _ : state) {
    ++steps;
    if (env.step(zero).done()) {
      count();
      env.reset(tile, episode++, Eigen::Vector3d::Zero());
    }
  }
  count();
  state.SetLabel(std::string(terrain_type_name(type)));
  state.counters["control_steps_per_s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
  if (env.sensors()) {
    const double n = static_cast<double>(std::max<std::size_t>(steps, 1));
    state.counters["lidar_rays_cast_per_step"] = static_cast<double>(lidar_cast) / n;
    state.counters["lidar_pattern_rays_per_step"] = static_cast<double>(lidar_pattern) / n;
    state.counters["camera_rays_cast_per_step"] = static_cast<double>(camera_cast) / n;
  }
}
BENCHMARK(BM_EnvStep)->ArgsProduct({benchmark::CreateDenseRange(0, 7, 1), {-1, 0, 1, 2, 3, 4}})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace unipoint

BENCHMARK_MAIN();
