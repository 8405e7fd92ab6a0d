// `unipoint perf compute`: the paper's compute table for this build (results/perf/compute.csv):
// parameters and multiply-accumulates counted from the module graphs, batch-1 latency on one
// thread, the point pipeline's cost per frame, and the paper's figures beside ours.

#include <cmath>
#include <iomanip>
#include <iostream>

#include "benchmarks/cli/command_registry.h"
#include "benchmarks/cli/perf_command.h"
#include "core/atomic_file.h"
#include "core/random_stream.h"
#include "policies/compute_table.h"
#include "sensors/point_fusion.h"
#include "sensors/point_pipeline.h"
#include "sensors/synthetic_cloud.h"

namespace unipoint::cli {
namespace {

ComputeRow point_pipeline_row(float voxel_m, int warmup, int runs) {
  PointPipelineConfig cfg;
  cfg.voxel_m = voxel_m;
  if (voxel_m < 0.075f) cfg.tokens_per_frame = 640;  // the 0.05 m network's token budget
  PointPipeline pipeline(cfg);
  const SyntheticSensorSet set = synthetic_sensor_set();
  const auto frames = set.views();
  const BoxB& torso_B = set.torso_B;
  PointCloud cloud_B;
  auto rng = make_stream(7, 0, 0, StreamPurpose::kVoxelSampling);
  std::vector<float> tokens(cfg.token_count() * 4), mask(cfg.token_count());
  ComputeRow row;
  row.representation = voxel_m < 0.075f ? "point_pipeline_0.05m_per_frame" : "point_pipeline_0.1m_per_frame";
  row.network = "point_pipeline";
  row.latency = measure_latency(
      [&] {
        cloud_B.clear();
        fuse_to_base(frames, torso_B, &cloud_B);
        pipeline.push_frame(cloud_B, rng);
        pipeline.write_tokens(tokens.data(), mask.data());
      },
      warmup, runs);
  row.note = "fusion + torso box + crop + voxel means + K sampling + frame stack; 10000 LiDAR + "
             "2 x 6144 camera points (synthetic); paper: preprocessing adds 0.2-0.5 ms";
  return row;
}

const CommandRegistrar reg(60, "perf compute", [](CLI::App& app) {
  CLI::App* sub = perf_command(app).add_subcommand(
      "compute", "Parameters, FLOPs and batch-1 latency of every network -> results/perf/compute.csv");
  struct Options {
    std::string out = "results/perf/compute.csv";
    std::string paper;
    int runs = 300, warmup = 50, threads = 1;
  };
  auto opt = std::make_shared<Options>();
  sub->add_option("--out", opt->out, "Output CSV")->capture_default_str();
  sub->add_option("--runs", opt->runs, "Timed runs per network (>= 100)")->capture_default_str();
  sub->add_option("--warmup", opt->warmup, "Untimed runs before timing")->capture_default_str();
  sub->add_option("--threads", opt->threads, "libtorch intra-op threads")->capture_default_str();
  sub->add_option("--paper", opt->paper, "The paper's compute table (default: benchmarks/reference/paper_compute.csv)");
  sub->callback([opt] {
    if (opt->runs < 100) throw std::runtime_error("--runs: expected >= 100, got " + std::to_string(opt->runs));
    ComputeTableOptions o;
    o.runs = opt->runs;
    o.warmup = opt->warmup;
    o.threads = opt->threads;
    std::vector<ComputeRow> rows = network_compute_rows(o);
    rows.push_back(point_pipeline_row(0.1f, opt->warmup, opt->runs));
    rows.push_back(point_pipeline_row(0.05f, opt->warmup, opt->runs));
    add_paper_values(opt->paper.empty() ? default_paper_compute_csv() : std::filesystem::path(opt->paper), &rows);
    write_file_atomic(opt->out, compute_table_csv(rows));
    std::cout << std::left << std::setw(32) << "representation" << std::right << std::setw(9)
              << "params_M" << std::setw(9) << "MFLOPs" << std::setw(16) << "latency_ms"
              << std::setw(9) << "p99_ms" << std::setw(9) << "min_ms" << "   paper (M, MFLOPs, ms)\n";
    const ComputeRow* unipoint = nullptr;
    const ComputeRow* depth = nullptr;
    for (const ComputeRow& r : rows) {
      if (r.network == "unipoint") unipoint = &r;
      if (r.network == "depth_cnn") depth = &r;
      std::ostringstream lat, paper;
      lat << std::fixed << std::setprecision(3) << r.latency.mean_ms << "+-" << r.latency.std_ms;
      if (r.paper_params_m)
        paper << *r.paper_params_m << ", " << *r.paper_mflops << ", " << *r.paper_latency_ms;
      std::cout << std::left << std::setw(32) << r.representation << std::right << std::fixed
                << std::setprecision(3) << std::setw(9) << (r.params_m ? *r.params_m : 0.0)
                << std::setprecision(2) << std::setw(9) << (r.mflops ? *r.mflops : 0.0)
                << std::setw(16) << lat.str() << std::setprecision(3) << std::setw(9)
                << r.latency.p99_ms << std::setw(9) << r.latency.min_ms << "   " << paper.str() << "\n";
    }
    if (unipoint && depth)
      std::cout << "latency unipoint / depth_cnn = " << std::setprecision(3)
                << unipoint->latency.mean_ms / depth->latency.mean_ms << " (paper 1.5 / 8.6 = 0.174)\n";
    std::cout << "wrote " << opt->out << "\n";
  });
});

}  // namespace
}  // namespace unipoint::cli
