// Cost of terrain tiles: generating a tile's mesh, building its Bullet shape and Embree scene,
// the whole 8 x 10 grid, and Embree ray casting over a tile with a JT128-sized ray pattern.
//   build/release/perf/perf_terrain [--benchmark_format=json]

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "terrains/bullet_terrain.h"
#include "terrains/embree_scene.h"
#include "terrains/terrain_generator.h"
#include "terrains/terrain_grid.h"

namespace unipoint {
namespace {

TerrainType type_arg(const benchmark::State& state) {
  return kAllTerrainTypes.at(static_cast<std::size_t>(state.range(0)));
}

void type_args(benchmark::internal::Benchmark* b) {
  for (int t = 0; t < kNumTerrainTypes; ++t) b->Arg(t);
}

// Mesh generation and validation of one level-9 tile (the largest of each type).
void BM_GenerateTile(benchmark::State& state) {
  const TerrainType type = type_arg(state);
  std::size_t triangles = 0;
  for (auto _ : state) {
    TerrainMesh m = generate_level_tile(type, 9, 1);
    triangles = m.num_triangles();
    benchmark::DoNotOptimize(m.vertices.data());
  }
  state.SetLabel(std::string(terrain_type_name(type)));
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_GenerateTile)->Apply(type_args)->Unit(benchmark::kMicrosecond);

void BM_BuildBulletShape(benchmark::State& state) {
  const TerrainType type = type_arg(state);
  const TerrainMesh m = generate_level_tile(type, 9, 1);
  for (auto _ : state) {
    BulletTerrain b(m);
    benchmark::DoNotOptimize(b.shape());
  }
  state.SetLabel(std::string(terrain_type_name(type)));
}
BENCHMARK(BM_BuildBulletShape)->Apply(type_args)->Unit(benchmark::kMicrosecond);

void BM_BuildEmbreeScene(benchmark::State& state) {
  const TerrainType type = type_arg(state);
  const TerrainMesh m = generate_level_tile(type, 9, 1);
  const auto device = EmbreeDevice::shared();
  for (auto _ : state) {
    EmbreeScene s(device, m);
    benchmark::DoNotOptimize(&s);
  }
  state.SetLabel(std::string(terrain_type_name(type)));
}
BENCHMARK(BM_BuildEmbreeScene)->Apply(type_args)->Unit(benchmark::kMicrosecond);

// The whole grid, as training builds it once at start-up.
void BM_GenerateGrid(benchmark::State& state) {
  TerrainGridStats stats;
  for (auto _ : state) {
    TerrainGrid grid;
    stats = grid.stats();
    benchmark::DoNotOptimize(&grid);
  }
  state.counters["triangles"] = static_cast<double>(stats.triangles);
  state.counters["mesh_KiB"] = stats.mesh_bytes / 1024.0;
  state.counters["bullet_KiB"] = stats.bullet_bytes / 1024.0;
  state.counters["embree_KiB"] = static_cast<double>(stats.embree_bytes) / 1024.0;
}
BENCHMARK(BM_GenerateGrid)->Unit(benchmark::kMillisecond);

// A JT128-sized frame: 128 channels from -4.4 to +88.8 deg elevation (the shipped channel
// table's span, mounted tilted so the dome looks down: elevation measured from straight down)
// x 900 azimuth steps, from a head 1.6 m over the track 2 m past the start.
std::vector<Ray> jt128_like_rays(const TerrainMesh& m) {
  std::vector<Ray> rays;
  rays.reserve(128 * 900);
  const Eigen::Vector3f origin(float(m.meta.start.x + 2.0), 0.0f, 1.6f);
  for (int c = 0; c < 128; ++c) {
    const double from_down = (-4.4 + (88.8 + 4.4) * c / 127.0) * std::numbers::pi / 180.0;
    for (int a = 0; a < 900; ++a) {
      const double az = 2.0 * std::numbers::pi * a / 900.0;
      const Eigen::Vector3f d(float(std::sin(from_down) * std::cos(az)),
                              float(std::sin(from_down) * std::sin(az)),
                              float(-std::cos(from_down)));
      rays.push_back(Ray{origin, d.normalized(), 30.0f});
    }
  }
  return rays;
}

void BM_EmbreeCastJT128(benchmark::State& state) {
  const TerrainType type = type_arg(state);
  const TerrainMesh m = generate_level_tile(type, 9, 1);
  const EmbreeScene scene(EmbreeDevice::shared(), m);
  const std::vector<Ray> rays = jt128_like_rays(m);
  std::vector<RayHit> hits(rays.size());
  for (auto _ : state) {
    scene.intersect(rays, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  std::size_t n_hit = 0;
  for (const RayHit& h : hits) n_hit += h.status == RayStatus::kHit;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rays.size()));
  state.SetLabel(std::string(terrain_type_name(type)));
  state.counters["hit_fraction"] = static_cast<double>(n_hit) / rays.size();
}
BENCHMARK(BM_EmbreeCastJT128)->Apply(type_args)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace unipoint

BENCHMARK_MAIN();
