// Cost of one policy step of the point pipeline (fusion + crop + voxel means + K sampling + frame
// stack) at the point counts of a JT128 frame plus two D435i frames, and — when CMake found PCL
// (scripts/install-deps.sh --with-peers) — pcl::CropBox + pcl::VoxelGrid on the same cloud in the
// same run, after a cross-check that PCL's voxel centroids and ours agree.
//   build/release/perf/perf_point_pipeline [--benchmark_format=json]
//   build/release/perf/perf_point_pipeline --pcl_check_only          the cross-check alone (exit 1 on a mismatch)
//   valgrind --tool=callgrind --toggle-collect='*CASE_frame*' build/release/perf/perf_point_pipeline --frames_only=CASE --frames=N
//       runs one per-frame function N times and nothing else, for instruction counts; CASE is one of
//       pipeline, pipeline_streaming, ours_crop_voxel, voxelize_point_by_point, pcl_crop_voxel,
//       pcl_crop_voxel_copy
//       (results/perf/point_pipeline.md).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <utility>
#include <string>
#include <vector>

#include "core/random_stream.h"
#include "sensors/point_fusion.h"
#include "sensors/point_pipeline.h"
#include "sensors/synthetic_cloud.h"

#if UNIPOINT_HAVE_PCL
#include <pcl/filters/crop_box.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/pcl_config.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#endif

namespace unipoint {
namespace {

// ---- per-frame bodies, one function each (not inlined, so callgrind can count exactly them) ----

// (c) the whole policy step as the Env's training setting runs it, minus the ray casting: fusion
// (each sensor frame moved by its T_BS, torso-box points dropped) into a base-frame cloud, crop box,
// voxel means, K = 80 sampling, the G = 5 frame stack and the tokens [400, 4] + mask [400].
[[gnu::noinline]] std::size_t pipeline_frame(std::span<const SensorFrameView> frames, const BoxB& torso_B,
                                             PointPipeline* pipeline, PointCloud* cloud_B,
                                             RandomEngine* rng, float* tokens, float* mask) {
  cloud_B->clear();
  fuse_to_base(frames, torso_B, cloud_B);
  const std::size_t occupied = pipeline->push_frame(*cloud_B, *rng);
  pipeline->write_tokens(tokens, mask);
  return occupied;
}

// (c') the same with fusion straight into the grid (PointPipeline::push_frames): no intermediate cloud
[[gnu::noinline]] std::size_t pipeline_streaming_frame(std::span<const SensorFrameView> frames,
                                                       const BoxB& torso_B, PointPipeline* pipeline,
                                                       RandomEngine* rng, float* tokens, float* mask) {
  const std::size_t occupied = pipeline->push_frames(frames, torso_B, *rng);
  pipeline->write_tokens(tokens, mask);
  return occupied;
}

// (b) ours, the operation PCL's CropBox + VoxelGrid perform: the already fused base-frame cloud ->
// crop box -> the mean of every occupied voxel, written out (as PCL writes its output cloud).
// No fusion, no sampling.
[[gnu::noinline]] std::size_t ours_crop_voxel_frame(const PointCloud& cloud_B, VoxelGrid* grid,
                                                    std::vector<Eigen::Vector3f>* means_B) {
  grid->clear();
  grid->add(cloud_B.points);
  const auto occupied = grid->occupied();
  means_B->resize(occupied.size());
  for (std::size_t i = 0; i < occupied.size(); ++i) (*means_B)[i] = grid->mean_B(occupied[i]);
  return occupied.size();
}

// The training-default cloud of one policy step: a crop-aware JT128 frame (10,000 points) and two
// 96 x 64 D435i frames (6,144 points each), fused into the base frame (22,288 points before the
// torso box).
struct TypicalCloud {
  SyntheticSensorSet set = synthetic_sensor_set(10000, 6144);
  PointCloud cloud_B;
  TypicalCloud() { fuse_to_base(set.views(), set.torso_B, &cloud_B); }
};

const TypicalCloud& typical_cloud() {
  static const TypicalCloud cloud;
  return cloud;
}

#if UNIPOINT_HAVE_PCL
// PCL gets the same fused cloud, already converted to pcl::PointCloud<pcl::PointXYZ> (the
// conversion is not timed). CropBox's box is closed [min, max]; ours is half-open [min, max), so
// PCL is given max = the float just below ours, which keeps exactly the same points.
pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const PointCloud& cloud_B) {
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  out->reserve(cloud_B.size());
  for (const Point& p : cloud_B.points) out->push_back(pcl::PointXYZ(p.p.x(), p.p.y(), p.p.z()));
  out->width = static_cast<std::uint32_t>(out->size());
  out->height = 1;
  out->is_dense = true;  // no NaN in the cloud: PCL skips its per-point finiteness test (our crop test rejects NaN anyway)
  return out;
}

struct PclFilters {
  pcl::CropBox<pcl::PointXYZ> crop;
  pcl::VoxelGrid<pcl::PointXYZ> voxel;
  pcl::IndicesPtr inside = std::make_shared<pcl::Indices>();
  pcl::PointCloud<pcl::PointXYZ>::Ptr cropped = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();

  // `fast`: CropBox writes indices and VoxelGrid reads the input through them (no copy of the
  // cropped points) and averages x, y, z only (setDownsampleAllData(false); PointXYZ has nothing
  // else, so the output is the same). Otherwise the textbook use: CropBox -> a new cloud ->
  // VoxelGrid with its defaults.
  PclFilters(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const BoxB& crop_B, float leaf_m,
             bool fast) {
    const Eigen::Vector3f& lo = crop_B.min_B;
    const Eigen::Vector3f& hi = crop_B.max_B;
    const auto below = [](float v) { return std::nextafter(v, -std::numeric_limits<float>::infinity()); };
    crop.setMin(Eigen::Vector4f(lo.x(), lo.y(), lo.z(), 1.0f));
    crop.setMax(Eigen::Vector4f(below(hi.x()), below(hi.y()), below(hi.z()), 1.0f));
    crop.setInputCloud(cloud);
    voxel.setLeafSize(leaf_m, leaf_m, leaf_m);
    if (fast) {
      voxel.setInputCloud(cloud);
      voxel.setDownsampleAllData(false);
    }
  }
};

// (a) PCL: crop box + voxel centroids of the cropped cloud, output as a new pcl::PointCloud
[[gnu::noinline]] std::size_t pcl_crop_voxel_frame(PclFilters* f, pcl::PointCloud<pcl::PointXYZ>* out) {
  f->crop.filter(*f->inside);
  f->voxel.setIndices(f->inside);
  f->voxel.filter(*out);
  return out->size();
}
[[gnu::noinline]] std::size_t pcl_crop_voxel_copy_frame(PclFilters* f, pcl::PointCloud<pcl::PointXYZ>* out) {
  f->crop.filter(*f->cropped);
  f->voxel.setInputCloud(f->cropped);
  f->voxel.filter(*out);
  return out->size();
}

// The cross-check, on the benchmark's cloud and on the same frames seen through tilted mounts:
//  - CropBox keeps exactly the points our crop test keeps;
//  - every point PCL puts in another voxel than we do lies on a voxel face (within 1e-6 m of a
//    plane k * 0.1 m), where PCL's floor(p / leaf) and our floor((p - box min) / leaf) round
//    differently in float. The benchmark's synthetic floors sit at z = -0.9 + k * 0.15 m, so many of
//    its points lie exactly on such planes; the tilted frames have none;
//  - every voxel holding the same points on both sides has PCL's centroid within 1e-5 m of our mean;
//  - both PCL paths (indices, copy) give the same centroids.
// On a cloud without face points that is: the same occupied voxels, means within 1e-5 m.
struct CrossCheck {
  bool ok = false;
  std::string text;
};

struct CloudCheck {
  bool ok = false;
  std::string text;
};

CloudCheck check_cloud(const char* name, const PointCloud& cloud_B) {
  const BoxB crop_B = paper_crop_box_B();
  const float leaf_m = 0.1f;
  VoxelGrid grid(crop_B, leaf_m);
  std::vector<Eigen::Vector3f> ours;
  ours_crop_voxel_frame(cloud_B, &grid, &ours);
  const auto cloud = to_pcl(cloud_B);
  PclFilters fast(cloud, crop_B, leaf_m, true), copy(cloud, crop_B, leaf_m, false);
  fast.voxel.setSaveLeafLayout(true);  // for getCentroidIndex below
  pcl::PointCloud<pcl::PointXYZ> out, out_copy;
  pcl_crop_voxel_frame(&fast, &out);
  pcl_crop_voxel_copy_frame(&copy, &out_copy);

  // the two PCL paths
  double paths_diff = out.size() == out_copy.size() ? 0.0 : std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < std::min(out.size(), out_copy.size()); ++i) {
    paths_diff = std::max({paths_diff, std::abs(static_cast<double>(out[i].x) - out_copy[i].x),
                           std::abs(static_cast<double>(out[i].y) - out_copy[i].y),
                           std::abs(static_cast<double>(out[i].z) - out_copy[i].z)});
  }

  // the crop: the same points, point by point
  std::vector<char> pcl_in(cloud_B.size(), 0);
  for (const auto i : *fast.inside) pcl_in[static_cast<std::size_t>(i)] = 1;
  std::size_t crop_differs = 0, ours_inside = 0;
  for (std::size_t i = 0; i < cloud_B.size(); ++i) {
    const bool in = grid.cell_of(cloud_B.points[i].p) >= 0;
    ours_inside += in;
    crop_differs += in != static_cast<bool>(pcl_in[i]);
  }

  // voxel membership: our cell and PCL's output index of every point inside the box
  const Eigen::Vector3i origin = (crop_B.min_B / leaf_m).array().round().cast<int>();  // box min on the lattice
  std::vector<std::uint32_t> count_c(static_cast<std::size_t>(grid.dims().prod()), 0);
  std::vector<std::uint32_t> count_p(out.size(), 0);
  std::map<std::pair<std::uint32_t, int>, std::uint32_t> count_cp;
  std::size_t moved = 0, moved_off_face = 0;  // off face: unexplained (or lost by PCL)
  for (std::size_t i = 0; i < cloud_B.size(); ++i) {
    const Eigen::Vector3f& v = cloud_B.points[i].p;
    const std::int64_t c = grid.cell_of(v);
    if (c < 0 || !pcl_in[i]) continue;
    const int p = fast.voxel.getCentroidIndex(pcl::PointXYZ(v.x(), v.y(), v.z()));
    if (p < 0 || static_cast<std::size_t>(p) >= out.size()) {
      ++moved_off_face;  // PCL lost the point: counts as a failure
      continue;
    }
    ++count_c[static_cast<std::size_t>(c)];
    ++count_p[static_cast<std::size_t>(p)];
    ++count_cp[{static_cast<std::uint32_t>(c), p}];
    // the voxel coordinates on both sides, on the same lattice
    const auto cu = static_cast<std::uint32_t>(c);
    const Eigen::Vector3i ours_ijk(static_cast<int>(cu % static_cast<std::uint32_t>(grid.dims().x())),
                                   static_cast<int>(cu / static_cast<std::uint32_t>(grid.dims().x()) %
                                                    static_cast<std::uint32_t>(grid.dims().y())),
                                   static_cast<int>(cu / static_cast<std::uint32_t>(grid.dims().x() * grid.dims().y())));
    const Eigen::Vector3i pcl_ijk = fast.voxel.getGridCoordinates(v.x(), v.y(), v.z()) - origin;
    if (ours_ijk == pcl_ijk) continue;
    ++moved;
    for (int a = 0; a < 3; ++a) {
      if (ours_ijk[a] == pcl_ijk[a]) continue;
      const double plane = std::round(static_cast<double>(v[a]) / leaf_m) * static_cast<double>(leaf_m);
      if (std::abs(static_cast<double>(v[a]) - plane) > 1e-6) ++moved_off_face;
    }
  }
  std::size_t same = 0;
  double worst = 0.0;
  for (const auto& [cp, n] : count_cp) {
    const auto [c, p] = cp;
    if (n != count_c[c] || n != count_p[static_cast<std::size_t>(p)]) continue;
    ++same;
    const Eigen::Vector3f m = grid.mean_B(c);
    const pcl::PointXYZ& q = out[static_cast<std::size_t>(p)];
    worst = std::max({worst, std::abs(static_cast<double>(m.x()) - q.x), std::abs(static_cast<double>(m.y()) - q.y),
                      std::abs(static_cast<double>(m.z()) - q.z)});
  }
  const bool ok = crop_differs == 0 && moved_off_face == 0 && worst <= 1e-5 && paths_diff <= 1e-6 &&
                  (moved > 0 || (same == ours.size() && same == out.size()));
  char line[640];
  std::snprintf(line, sizeof line,
                "%s: %zu points, in crop box PCL %zu / ours %zu (%zu differ); occupied voxels PCL %zu / "
                "ours %zu, %zu with the same points, largest centroid difference among them %.2g m; "
                "points in another voxel: %zu, %zu of them off a voxel face; PCL indices vs copy path "
                "%.2g m -> %s",
                name, cloud_B.size(), fast.inside->size(), ours_inside, crop_differs, out.size(), ours.size(),
                same, worst, moved, moved_off_face, paths_diff, ok ? "agree" : "DISAGREE");
  return CloudCheck{ok, line};
}

CrossCheck pcl_cross_check() {
  const TypicalCloud& tc = typical_cloud();
  // the same frames through tilted, offset mounts: no point on a voxel face
  std::array<SensorFrameView, 3> views = tc.set.views();
  views[0].T_BS = Eigen::Translation3f(0.013f, -0.007f, 0.021f) * Eigen::AngleAxisf(0.031f, Eigen::Vector3f::UnitY());
  views[1].T_BS = Eigen::Translation3f(0.027f, 0.011f, -0.017f) * Eigen::AngleAxisf(0.043f, Eigen::Vector3f::UnitX());
  views[2].T_BS = Eigen::Translation3f(-0.019f, 0.005f, 0.009f) * Eigen::AngleAxisf(-0.037f, Eigen::Vector3f(0.6f, 0.8f, 0.0f));
  PointCloud tilted_B;
  fuse_to_base(views, tc.set.torso_B, &tilted_B);
  const CloudCheck a = check_cloud("benchmark cloud", tc.cloud_B);
  const CloudCheck b = check_cloud("tilted mounts", tilted_B);
  return CrossCheck{a.ok && b.ok, a.text + "; " + b.text};
}

const CrossCheck& cross_check() {
  static const CrossCheck check = pcl_cross_check();
  return check;
}
#endif

// ---- Google Benchmark cases ----

void BM_PointPipelineStep(benchmark::State& state) {
  const auto lidar_points = static_cast<std::size_t>(state.range(0));
  const auto camera_points = static_cast<std::size_t>(state.range(1));
  PointPipelineConfig cfg;
  cfg.voxel_m = static_cast<float>(state.range(2)) / 100.0f;
  PointPipeline pipeline(cfg);
  const SyntheticSensorSet set = synthetic_sensor_set(lidar_points, camera_points);
  const auto frames = set.views();
  PointCloud cloud_B;
  cloud_B.points.reserve(lidar_points + 2 * camera_points);
  auto rng = make_stream(7, 0, 0, StreamPurpose::kVoxelSampling);
  std::vector<float> tokens(cfg.token_count() * 4), mask(cfg.token_count());
  std::size_t occupied = 0;
  for (auto _ : state) {
    occupied = pipeline_frame(frames, set.torso_B, &pipeline, &cloud_B, &rng, tokens.data(), mask.data());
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
    occupied = pipeline_streaming_frame(frames, set.torso_B, &pipeline, &rng, tokens.data(), mask.data());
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

// the same point by point, as the sensor rig adds the fused and degraded points (VoxelGrid::add(p))
[[gnu::noinline]] std::size_t voxelize_point_by_point_frame(const std::vector<Point>& cloud, VoxelGrid* grid) {
  grid->clear();
  std::size_t inside = 0;
  for (const Point& p : cloud) inside += grid->add(p.p);
  return inside;
}
void BM_VoxelizePointByPoint(benchmark::State& state) {
  const auto cloud = synthetic_terrain_frame(22288, PointSource::kLidar, 1);
  VoxelGrid grid(paper_crop_box_B(), 0.1f);
  for (auto _ : state) {
    benchmark::DoNotOptimize(voxelize_point_by_point_frame(cloud, &grid));
    benchmark::DoNotOptimize(grid.occupied().data());
  }
}
BENCHMARK(BM_VoxelizePointByPoint)->Unit(benchmark::kMicrosecond);

// (b) ours: crop + the mean of every occupied voxel, on the fused typical cloud — the work PCL's
// two filters do below. Beside it on the same cloud: (a) PCL.
void BM_OursCropVoxelMeans(benchmark::State& state) {
  const TypicalCloud& tc = typical_cloud();
  VoxelGrid grid(paper_crop_box_B(), 0.1f);
  std::vector<Eigen::Vector3f> means_B;
  std::size_t occupied = 0;
  for (auto _ : state) {
    occupied = ours_crop_voxel_frame(tc.cloud_B, &grid, &means_B);
    benchmark::DoNotOptimize(means_B.data());
  }
  state.counters["points"] = static_cast<double>(tc.cloud_B.size());
  state.counters["occupied_voxels"] = static_cast<double>(occupied);
}
BENCHMARK(BM_OursCropVoxelMeans)->Unit(benchmark::kMicrosecond);

#if UNIPOINT_HAVE_PCL
// (a) PCL 1.x: pcl::CropBox<PointXYZ> + pcl::VoxelGrid<PointXYZ>, leaf 0.1 m, on the same fused
// cloud given as pcl::PointCloud<PointXYZ>. arg 1: the fast path (indices, x/y/z only), arg 0:
// CropBox -> new cloud -> VoxelGrid with defaults. The filters are set up once; each iteration
// filters and writes a new output cloud (PCL's API allocates it per call).
void BM_PclCropVoxelGrid(benchmark::State& state) {
  const CrossCheck& check = cross_check();
  if (!check.ok) {
    state.SkipWithError(("PCL and our voxel means disagree: " + check.text).c_str());
    return;
  }
  const bool fast = state.range(0) != 0;
  const TypicalCloud& tc = typical_cloud();
  const auto cloud = to_pcl(tc.cloud_B);
  PclFilters f(cloud, paper_crop_box_B(), 0.1f, fast);
  pcl::PointCloud<pcl::PointXYZ> out;
  std::size_t occupied = 0;
  for (auto _ : state) {
    occupied = fast ? pcl_crop_voxel_frame(&f, &out) : pcl_crop_voxel_copy_frame(&f, &out);
    benchmark::DoNotOptimize(out.points.data());
  }
  state.counters["points"] = static_cast<double>(tc.cloud_B.size());
  state.counters["occupied_voxels"] = static_cast<double>(occupied);
}
BENCHMARK(BM_PclCropVoxelGrid)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);
#endif

// ---- --frames_only: one per-frame function N times, nothing else (for callgrind) ----

int run_frames_only(const std::string& which, long frames) {
  const TypicalCloud& tc = typical_cloud();
  const auto views = tc.set.views();
  PointPipelineConfig cfg;
  std::vector<float> tokens(cfg.token_count() * 4), mask(cfg.token_count());
  std::size_t sink = 0;
  if (which == "pipeline" || which == "pipeline_streaming") {
    PointPipeline pipeline(cfg);
    PointCloud cloud_B;
    cloud_B.points.reserve(tc.set.size());
    auto rng = make_stream(7, 0, 0, StreamPurpose::kVoxelSampling);
    for (long i = 0; i < frames; ++i) {
      sink += which == "pipeline"
                  ? pipeline_frame(views, tc.set.torso_B, &pipeline, &cloud_B, &rng, tokens.data(), mask.data())
                  : pipeline_streaming_frame(views, tc.set.torso_B, &pipeline, &rng, tokens.data(), mask.data());
    }
  } else if (which == "voxelize_point_by_point") {
    const auto cloud = synthetic_terrain_frame(22288, PointSource::kLidar, 1);
    VoxelGrid grid(paper_crop_box_B(), 0.1f);
    for (long i = 0; i < frames; ++i) sink += voxelize_point_by_point_frame(cloud, &grid);
  } else if (which == "ours_crop_voxel") {
    VoxelGrid grid(paper_crop_box_B(), 0.1f);
    std::vector<Eigen::Vector3f> means_B;
    for (long i = 0; i < frames; ++i) sink += ours_crop_voxel_frame(tc.cloud_B, &grid, &means_B);
#if UNIPOINT_HAVE_PCL
  } else if (which == "pcl_crop_voxel" || which == "pcl_crop_voxel_copy") {
    const bool fast = which == "pcl_crop_voxel";
    const auto cloud = to_pcl(tc.cloud_B);
    PclFilters f(cloud, paper_crop_box_B(), 0.1f, fast);
    pcl::PointCloud<pcl::PointXYZ> out;
    for (long i = 0; i < frames; ++i) {
      sink += fast ? pcl_crop_voxel_frame(&f, &out) : pcl_crop_voxel_copy_frame(&f, &out);
    }
#endif
  } else {
    std::fprintf(stderr, "perf_point_pipeline: unknown --frames_only case '%s'\n", which.c_str());
    return 2;
  }
  std::printf("%s: %ld frames, %zu occupied voxels per frame\n", which.c_str(), frames,
              frames > 0 ? sink / static_cast<std::size_t>(frames) : 0);
  return 0;
}

}  // namespace
}  // namespace unipoint

int main(int argc, char** argv) {
  // our own flags first (Google Benchmark rejects what it does not know)
  std::string frames_only;
  long frames = 100;
  bool pcl_check_only = false;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--frames_only=", 14) == 0) {
      frames_only = argv[i] + 14;
    } else if (std::strncmp(argv[i], "--frames=", 9) == 0) {
      frames = std::strtol(argv[i] + 9, nullptr, 10);
    } else if (std::strcmp(argv[i], "--pcl_check_only") == 0) {
      pcl_check_only = true;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  if (!frames_only.empty()) return unipoint::run_frames_only(frames_only, frames);
#if UNIPOINT_HAVE_PCL
  const unipoint::CrossCheck& check = unipoint::cross_check();
  std::fprintf(stderr, "PCL %s cross-check: %s\n", PCL_VERSION_PRETTY, check.text.c_str());
  if (pcl_check_only) return check.ok ? 0 : 1;
  benchmark::AddCustomContext("pcl_version", PCL_VERSION_PRETTY);
  benchmark::AddCustomContext("pcl_cross_check", check.text);
#else
  if (pcl_check_only) {
    std::fprintf(stderr, "perf_point_pipeline: built without PCL (scripts/install-deps.sh --with-peers)\n");
    return 1;
  }
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
