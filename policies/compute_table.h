#pragma once
// The compute table (the paper's Table "Compute cost of the perception representations"):
// parameters and multiply-accumulates counted from each network's module graph, and batch-1
// latency on one thread, beside the paper's figures. Torch-free.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "policies/policy.h"

namespace unipoint {

struct LatencyStats {
  int runs = 0;
  double mean_ms = 0, std_ms = 0, p99_ms = 0, min_ms = 0;
};

// Times `fn` `runs` times after `warmup` untimed calls.
LatencyStats measure_latency(const std::function<void()>& fn, int warmup, int runs);

struct ComputeRow {
  std::string representation;   // the paper's row name where it has one
  std::string network;          // NetworkKind name, or the pipeline stage
  std::optional<double> params_m;
  std::optional<double> mflops;  // millions of multiply-accumulates (the paper's convention)
  LatencyStats latency;
  std::optional<double> paper_params_m, paper_mflops, paper_latency_ms, paper_latency_std_ms;
  std::string note;
};

struct ComputeTableOptions {
  int warmup = 50;
  int runs = 300;
  int threads = 1;
  std::filesystem::path paper_csv;  // empty: benchmarks/reference/paper_compute.csv
};

// One row per built-in network, in the paper's order first.
std::vector<ComputeRow> network_compute_rows(const ComputeTableOptions& options);

// benchmarks/reference/paper_compute.csv of this source tree.
std::filesystem::path default_paper_compute_csv();

// Fills paper_* of the rows whose representation appears in the paper's CSV.
void add_paper_values(const std::filesystem::path& paper_csv, std::vector<ComputeRow>* rows);

// The CSV text (header + rows), floats with fixed decimals.
std::string compute_table_csv(const std::vector<ComputeRow>& rows);

// A full observation batch of fixed pseudo-random values (all tokens valid, depths 0.3-3 m), the
// input of every latency measurement.
Observation benchmark_observation(int batch, const PolicyInputs& in);

}  // namespace unipoint
