#include "policies/compute_table.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "policies/network_policy.h"
#include "policies/torch_runtime.h"

namespace unipoint {

LatencyStats measure_latency(const std::function<void()>& fn, int warmup, int runs) {
  if (runs < 1) throw std::runtime_error("measure_latency: runs must be >= 1");
  for (int i = 0; i < warmup; ++i) fn();
  std::vector<double> ms(static_cast<std::size_t>(runs));
  for (double& t : ms) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  LatencyStats s;
  s.runs = runs;
  double sum = 0;
  for (const double t : ms) sum += t;
  s.mean_ms = sum / runs;
  double var = 0;
  for (const double t : ms) var += (t - s.mean_ms) * (t - s.mean_ms);
  s.std_ms = runs > 1 ? std::sqrt(var / (runs - 1)) : 0.0;
  std::sort(ms.begin(), ms.end());
  // nearest-rank p99
  s.p99_ms = ms[static_cast<std::size_t>(std::ceil(0.99 * runs)) - 1];
  s.min_ms = ms.front();
  return s;
}

Observation benchmark_observation(int batch, const PolicyInputs& in) {
  Observation obs;
  obs.allocate(batch, kAllObsFields, in.num_tokens);
  RandomEngine rng = make_stream(1, 0, 0, StreamPurpose::kGeneric);
  for (int i = 0; i < kNumObsFields; ++i)
    for (float& v : obs.field(static_cast<ObsField>(i)).data) v = static_cast<float>(uniform(rng, -1, 1));
  std::fill(obs.token_mask.data.begin(), obs.token_mask.data.end(), 1.0f);
  for (float& v : obs.depth.data) v = static_cast<float>(uniform(rng, 0.3, 3.0));
  return obs;
}

namespace {

// A representative batch-1 observation: every field filled, every token valid.

struct RowSpec {
  const char* representation;
  NetworkKind kind;
  const char* note;
};

const RowSpec kRows[] = {
    {"unipoint_voxel_0.1m", NetworkKind::kUniPoint, ""},
    {"unipoint_voxel_0.05m", NetworkKind::kUniPointVoxel005,
     "3200 tokens (K=640 per frame): 8x the occupied voxels of 0.1 m"},
    {"unipoint_standard_attention", NetworkKind::kUniPointSoftmax,
     "softmax self-attention, 400 tokens"},
    {"depth_cnn", NetworkKind::kDepthCnn, "two 64x88 depth images, separate DPL-style encoders"},
    {"unipoint_voxel_0.2m", NetworkKind::kUniPointVoxel02, "400 tokens, fewer of them valid"},
    {"blind", NetworkKind::kBlind, ""},
    {"height_sampling", NetworkKind::kHeightSampling, "17x11 height map"},
    {"concat", NetworkKind::kConcat, "point features -> 8 per token -> flattened MLP"},
};

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) out.push_back(cell);
  return out;
}

std::string fmt(const std::optional<double>& v, int decimals) {
  if (!v) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, *v);
  return buf;
}

}  // namespace

std::vector<ComputeRow> network_compute_rows(const ComputeTableOptions& options) {
  configure_torch_for_latency(options.threads);
  std::vector<ComputeRow> rows;
  for (const RowSpec& spec : kRows) {
    NetworkConfig config;
    config.kind = spec.kind;
    NetworkPolicy policy(config, 1);
    const NetworkStats stats = policy.stats();
    const Observation obs = benchmark_observation(1, policy.inputs());
    ActionBatch out;
    ComputeRow row;
    row.representation = spec.representation;
    row.network = std::string(network_kind_info(spec.kind).name);
    row.params_m = static_cast<double>(stats.actor_params) / 1e6;
    row.mflops = stats.actor_macs / 1e6;
    row.latency = measure_latency([&] { policy.act_mean(obs, &out); }, options.warmup, options.runs);
    row.note = spec.note;
    rows.push_back(row);
  }
  return rows;
}

std::filesystem::path default_paper_compute_csv() { return UNIPOINT_PAPER_COMPUTE_CSV; }

void add_paper_values(const std::filesystem::path& paper_csv, std::vector<ComputeRow>* rows) {
  std::ifstream in(paper_csv);
  if (!in) throw std::runtime_error("paper compute table '" + paper_csv.string() + "': cannot be read");
  std::string line;
  std::vector<std::string> header;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const auto cells = split_csv(line);
    if (header.empty()) {
      header = cells;
      const std::vector<std::string> want = {"representation", "params_m", "mflops", "latency_ms",
                                             "latency_std_ms"};
      if (header != want)
        throw std::runtime_error("paper compute table '" + paper_csv.string() + "': line " +
                                 std::to_string(line_no) +
                                 ": expected header representation,params_m,mflops,latency_ms,latency_std_ms");
      continue;
    }
    if (cells.size() != 5)
      throw std::runtime_error("paper compute table '" + paper_csv.string() + "': line " +
                               std::to_string(line_no) + ": expected 5 fields");
    for (ComputeRow& row : *rows) {
      if (row.representation != cells[0]) continue;
      try {
        row.paper_params_m = std::stod(cells[1]);
        row.paper_mflops = std::stod(cells[2]);
        row.paper_latency_ms = std::stod(cells[3]);
        row.paper_latency_std_ms = std::stod(cells[4]);
      } catch (const std::exception&) {
        throw std::runtime_error("paper compute table '" + paper_csv.string() + "': line " +
                                 std::to_string(line_no) + ": expected numbers");
      }
    }
  }
}

std::string compute_table_csv(const std::vector<ComputeRow>& rows) {
  std::ostringstream out;
  out << "representation,network,params_m,mflops,latency_ms,latency_std_ms,latency_p99_ms,latency_min_ms,runs,"
         "paper_params_m,paper_mflops,paper_latency_ms,paper_latency_std_ms,note\n";
  for (const ComputeRow& r : rows) {
    out << r.representation << ',' << r.network << ',' << fmt(r.params_m, 3) << ','
        << fmt(r.mflops, 2) << ',' << fmt(r.latency.mean_ms, 4) << ',' << fmt(r.latency.std_ms, 4)
        << ',' << fmt(r.latency.p99_ms, 4) << ',' << fmt(r.latency.min_ms, 4) << ','
        << r.latency.runs << ','
        << fmt(r.paper_params_m, 2) << ',' << fmt(r.paper_mflops, 1) << ','
        << fmt(r.paper_latency_ms, 2) << ',' << fmt(r.paper_latency_std_ms, 2) << ',' << r.note
        << '\n';
  }
  return out.str();
}

}  // namespace unipoint
