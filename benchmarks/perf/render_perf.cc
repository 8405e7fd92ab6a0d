// Cost of videos: rendering one 640 x 480 frame off-screen (OSMesa llvmpipe: a level-9 stairs
// tile, the robot with its shadow, 400 attention-coloured tokens, 2,000 points, arrows and the
// text strip) from each camera, and encoding one frame to H.264 (libx264, one thread).
//   build/release/perf/perf_render --benchmark_out=results/perf/render.json --benchmark_out_format=json
// items_per_second is frames per second.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "engine/env_config.h"
#include "engine/render/scene_renderer.h"
#include "engine/render/video_writer.h"
#include "robots/robot.h"
#include "terrains/terrain_generator.h"

namespace unipoint {
namespace {

constexpr int kW = 640, kH = 480;

struct Scene {
  TerrainMesh terrain = generate_level_tile(TerrainType::kStairs, 9, 1);
  RobotAsset robot = load_robot(default_robot_yaml());
  SceneFrame frame;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();

  Scene() {
    X_WB.translation() = Eigen::Vector3d(terrain.meta.start.x + 1.0, terrain.meta.start.y,
                                         terrain.meta.start.z + robot.standing_base_height);
    frame.X_W_bodies = robot.model->forward_kinematics(robot.default_q, X_WB);
    frame.shadow_plane_z = terrain.meta.start.z;
    // a LiDAR-like ring of points and 400 tokens ahead of the robot
    PointSet points, tokens;
    for (int i = 0; i < 2000; ++i) {
      const float a = 0.0031f * static_cast<float>(i), r = 1.0f + 0.002f * static_cast<float>(i);
      points.p_W.emplace_back(float(X_WB.translation().x()) + r * std::cos(a), r * std::sin(a), 0.0f);
      points.rgb.push_back({255, 140, 20});
    }
    for (int i = 0; i < 400; ++i) {
      tokens.p_W.emplace_back(float(X_WB.translation().x()) + 0.1f * float(i % 20) - 0.8f,
                              0.07f * float(i / 20) - 0.7f, 0.02f);
      tokens.rgb.push_back(attention_color(static_cast<float>(i % 37) / 36.0f));
    }
    tokens.size_px = 5.0f;
    frame.point_sets = {points, tokens};
    frame.arrows = {{X_WB.translation(), X_WB.translation() + Eigen::Vector3d(1, 0, 0), {60, 220, 80}}};
    frame.text = "UNIPOINT | STAIRS L9 | T 1.00 S | V +0.50 CMD +1.00 M/S";
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void BM_RenderFrame(benchmark::State& state) {
  const auto mode = static_cast<CameraMode>(state.range(0));
  const Scene& s = scene();
  SceneRenderer r(kW, kH);
  r.set_terrain(s.terrain);
  r.set_robot(*s.robot.model);
  Eigen::Isometry3d X_WS = s.X_WB;
  X_WS.translation() += Eigen::Vector3d(0.1, 0, 0.3);
  const CameraPose camera = place_camera(mode, s.X_WB, X_WS);
  RgbImage img;
  for (auto _ : state) {
    r.render(camera, s.frame, &img);
    benchmark::DoNotOptimize(img.rgb.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(camera_mode_name(mode)) + " " + r.backend());
}
BENCHMARK(BM_RenderFrame)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodeFrameH264(benchmark::State& state) {
  const Scene& s = scene();
  SceneRenderer r(kW, kH);
  r.set_terrain(s.terrain);
  r.set_robot(*s.robot.model);
  // a real sequence: the robot walking past, one frame per 4 cm
  std::vector<RgbImage> frames;
  for (int i = 0; i < 50; ++i) {
    SceneFrame f = s.frame;
    for (auto& X : f.X_W_bodies) X.translation().x() += 0.04 * i;
    Eigen::Isometry3d X_WB = s.X_WB;
    X_WB.translation().x() += 0.04 * i;
    frames.push_back(r.render(place_camera(CameraMode::kChase, X_WB), f));
  }
  const auto file = std::filesystem::temp_directory_path() / "unipoint_perf_render.mp4";
  std::size_t i = 0;
  std::string codec;
  {
    VideoWriter v(file, kW, kH);
    codec = v.codec_name();
    for (auto _ : state) v.write(frames[i++ % frames.size()]);
    v.finish();
  }
  state.counters["mp4_kB_per_frame"] =
      static_cast<double>(std::filesystem::file_size(file)) / 1024.0 / static_cast<double>(i);
  std::filesystem::remove(file);
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(codec + " veryfast crf 23, 1 thread");
}
BENCHMARK(BM_EncodeFrameH264)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace unipoint

BENCHMARK_MAIN();
