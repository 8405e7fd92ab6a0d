// Cost of one policy step of the point pipeline (fusion + crop + voxel means + K sampling + frame
// stack) at the point counts of a JT128 frame plus two D435i frames.
//   build/release/perf/perf_point_pipeline [--benchmark_format=json]

#include <benchmark/benchmark.h>

#include <cmath>

#include "core/random_stream.h"
#include "sensors/point_fusion.h"
#include "sensors/point_pipeline.h"
#include "sensors/synthetic_cloud.h"

namespace unipoint {
namespace {

void BM_PointPipelineStep(benchmark::State& state) {
  const auto lidar_points = static_cast<std::size_t>(state.range(0));
  const auto camera_points = static_cast<std::size_t>(state.range(1));
  PointPipelineConfig cfg;
  cfg.voxel_m = static_cast<float>(state.range(2)) / 100.0f;
  PointPipeline pipeline(cfg);
  const SyntheticSensorSet set = synthetic_sensor_set(lidar_points, camera_points);
  const auto frames = set.views();
  const BoxB& torso_B = set.torso_B;
  PointCloud cloud_B;
  cloud_B.points.reserve(lidar_points + 2 * camera_points);
  auto rng = make_stream(7, 0, 0, StreamPurpose::kVoxelSampling);
  std::vector<float> tokens(cfg.token_count() * 4), mask(cfg.token_count());
  std::size_t occupied = 0;
  for (auto _ : state) {
    cloud_B.clear();
    fuse_to_base(frames, torso_B, &cloud_B);
    occupied = pipeline.push_frame(cloud_B, rng);
    pipeline.write_tokens(tokens.data(), mask.data());
    benchmark::DoNotOptimize(tokens.data());
  }
  state.counters["points"] = static_cast<double>(lidar_points + 2 * camera_points);
  state.counters["occupied_voxels"] = static_cast<double>(occupied);
  state.counters["points_per_s"] = benchmark::Counter(
      static_cast<double>(lidar_points + 2 * camera_points), benchmark::Counter::kIsIterationInvariantRate);
}
// args: LiDAR points in frame, points per camera, voxel size in cm
// fusion straight into the voxel grid (PointPipeline::push_frames, the sensor rig's way): no
// intermediate cloud
void BM_PointPipelineStepStreaming(benchmark::State& state) {
  const auto lidar_points = static_cast<std::size_t>(state.range(0));
  const auto camera_points = static_cast<std::size_t>(state.range(1));
  PointPipelineConfig cfg;
  cfg.voxel_m = static_cast<float>(state.range(2)) / 100.0f;
  PointPipeline pipeline(cfg);
  const SyntheticSensorSet set = synthetic_sensor_set(lidar_points, camera_points);
  const auto frames = set.views();
  auto rng = make_stream(7, 0, 0, StreamPurpose::kVoxelSampling);
  std::vector<float> tokens(cfg.token_count() * 4), mask(cfg.token_count());
  std::size_t occupied = 0;
  for (auto _ : state) {
    occupied = pipeline.push_frames(frames, set.torso_B, rng);
    pipeline.write_tokens(tokens.data(), mask.data());
    benchmark::DoNotOptimize(tokens.data());
  }
  state.counters["points"] = static_cast<double>(lidar_points + 2 * camera_points);
  state.counters["occupied_voxels"] = static_cast<double>(occupied);
}
BENCHMARK(BM_PointPipelineStepStreaming)
    ->Args({10000, 6144, 10})
    ->Args({57600, 6144, 10})
    ->Unit(benchmark::kMicrosecond);

BENCHMARK(BM_PointPipelineStep)
    ->Args({10000, 6144, 10})   // crop-aware JT128 + two 96x64 D435i frames (training default)
    ->Args({57600, 6144, 10})   // a full 20 Hz JT128 frame
    ->Args({57600, 30720, 10})  // full JT128 + two 256x120 cameras
    ->Args({10000, 6144, 5})    // 0.05 m ablation
    ->Args({10000, 6144, 20})   // 0.2 m ablation
    ->Unit(benchmark::kMicrosecond);

// the stages alone, on the training-default point counts
void BM_FusionOnly(benchmark::State& state) {
  const SyntheticSensorSet set = synthetic_sensor_set();
  const auto frames = set.views();
  const BoxB& torso_B = set.torso_B;
  PointCloud cloud_B;
  cloud_B.points.reserve(30000);
  for (auto _ : state) {
    cloud_B.clear();
    fuse_to_base(frames, torso_B, &cloud_B);
    benchmark::DoNotOptimize(cloud_B.points.data());
  }
}
BENCHMARK(BM_FusionOnly)->Unit(benchmark::kMicrosecond);

void BM_VoxelizeOnly(benchmark::State& state) {
  const auto cloud = synthetic_terrain_frame(22288, PointSource::kLidar, 1);
  VoxelGrid grid(paper_crop_box_B(), 0.1f);
  for (auto _ : state) {
    grid.clear();
    grid.add(cloud);
    benchmark::DoNotOptimize(grid.occupied().data());
  }
}
BENCHMARK(BM_VoxelizeOnly)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace unipoint

BENCHMARK_MAIN();
