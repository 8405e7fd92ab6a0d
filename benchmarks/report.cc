#include "benchmarks/report.h"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "benchmarks/number_format.h"
#include "benchmarks/paper_reference.h"
#include "benchmarks/realworld_table.h"
#include "benchmarks/report_plots.h"
#include "benchmarks/result_tables.h"
#include "benchmarks/success_stats.h"
#include "core/atomic_file.h"
#include "core/utc_time.h"
#include "core/version.h"
#include "policies/network_kind.h"
#include "terrains/difficulty_table.h"

namespace unipoint {
std::string format_report(const std::string& protocol_name, const std::string& description,
                          const std::vector<MethodSpec>& methods,
                          const std::vector<EpisodeRecord>& records) {
  std::ostringstream md;
  md << "# UniPoint Bench: protocol `" << protocol_name << "`\n\n";
  if (!description.empty()) md << description << "\n\n";
  md << "Every number below is derived from `episodes.csv` in this folder (" << records.size()
     << " episodes). Success = crossing the goal line within the terrain's time limit without a "
        "fall; falls, timeouts and policy faults are failures; simulation faults are excluded "
        "and counted apart. Intervals are Wilson 95%. The paper's figures (its Table of "
        "simulation success, n = 5,000 per cell, policies trained ~40 h on two RTX 5090s) stand "
        "beside ours for comparison only; how each of ours was made is listed under Policies.\n\n";

  if (!methods.empty()) {
    md << "## Policies\n\n";
    for (const MethodSpec& m : methods) {
      md << "- `" << m.name << "`: `" << m.spec << "`";
      if (is_network_kind_name(m.spec)) {
        md << " — **untrained**: a built-in network with freshly initialized weights (seed = "
              "training seed + 1). Its numbers test the harness, not the method.";
      } else {
        md << " — see `manifest.json` and the checkpoint's training card for how it was trained.";
      }
      md << "\n";
    }
    md << "\n";
  }

  // success per method and terrain at each method's hardest level, nominal condition
  std::map<std::string, std::map<std::string, std::pair<std::size_t, std::size_t>>> cells;
  std::map<std::string, int> hardest;
  for (const auto& r : records) hardest[r.key.method] = std::max(hardest[r.key.method], r.key.level);
  for (const auto& r : records) {
    if (r.key.condition != "nominal" || r.key.level != hardest[r.key.method]) continue;
    if (r.outcome == EpisodeEnd::kSimFault) continue;
    auto& c = cells[r.key.method][r.key.terrain];
    c.second += 1;
    if (r.outcome == EpisodeEnd::kSuccess) c.first += 1;
  }
  // runs of exact-value settings only (level -1) have no level to tabulate here
  if (!cells.empty()) {
    md << "## Success rate (%) at the hardest level evaluated: ours [95% CI] (paper)\n\n| method |";
    for (const auto& t : paper_terrain_order()) md << " " << t << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < paper_terrain_order().size(); ++i) md << "---|";
    md << "\n";
    const PaperReference& paper = paper_reference();
    for (const auto& [method, terrains] : cells) {
      md << "| " << method << " (level " << hardest[method] << ") |";
      for (const auto& t : paper_terrain_order()) {
        const auto it = terrains.find(t);
        const auto ref = paper.success(method, t);
        if (it == terrains.end()) {
          md << " — |";
          continue;
        }
        const RateEstimate e = wilson_interval(it->second.first, it->second.second);
        md << " " << format_pct(e.rate) << " [" << format_pct(e.low) << ", " << format_pct(e.high) << "] n=" << e.n;
        if (ref) {
          char buf[32];
          std::snprintf(buf, sizeof buf, " (%.1f)", *ref);
          md << buf;
        }
        md << " |";
      }
      md << "\n";
    }
  }
  md << "\nPer-level rates: `success_by_level.csv`; degradation: `degradation.csv`; ablation "
        "metrics: `ablation_metrics.csv`; how this run was made: `manifest.json`.\n";
  // figures and the real-world table only where the run has what they show, so earlier reports
  // keep their bytes
  const std::vector<ReportPlot> plots = report_plots(records);
  if (!plots.empty()) {
    md << "\n## Figures\n\n";
    for (const ReportPlot& p : plots) md << "![" << p.alt << "](" << p.file << ")\n\n";
  }
  if (has_exact_settings(records)) md << "\n" << realworld_markdown(records);
  return md.str();
}

void write_report(const std::filesystem::path& dir, const std::string& protocol_name,
                  const std::string& description, const std::vector<MethodSpec>& methods,
                  const std::vector<EpisodeRecord>& records) {
  write_report_plots(dir, records);
  write_file_atomic(dir / "report.md", format_report(protocol_name, description, methods, records));
}

void write_manifest(const std::filesystem::path& dir, const Protocol& protocol,
                    const std::string& fingerprint, int threads, double wall_s,
                    std::size_t episodes, int ranks, const std::filesystem::path& env_config,
                    const std::string& env_config_fingerprint) {
  const BuildInfo b = build_info();
  nlohmann::json methods = nlohmann::json::array();
  for (const auto& m : protocol.methods) methods.push_back({{"name", m.name}, {"policy", m.spec}});
  std::vector<std::string> conditions;
  for (const auto& c : protocol.conditions) conditions.push_back(c.name);
  nlohmann::json settings = nlohmann::json::array();
  for (const ExactSetting& s : protocol.settings) {
    nlohmann::json values = nlohmann::json::object();
    const auto ranges = difficulty_ranges(s.type);
    for (std::size_t i = 0; i < ranges.size() && i < s.values.size(); ++i) {
      values[std::string(ranges[i].parameter)] = s.values[i];
    }
    settings.push_back({{"name", s.name}, {"terrain", terrain_type_name(s.type)},
                        {"values", values}, {"exact_parameters", true},
                        {"direction", s.backward ? "backward" : "forward"}});
  }
  const std::string when = utc_now_iso8601();
  nlohmann::json m = {
      {"protocol", {{"name", protocol.name}, {"file", protocol_file_for_manifest(protocol.source)},
                    {"fingerprint", fingerprint}, {"run_seed", protocol.run_seed},
                    {"terrains", protocol.terrains}, {"levels", protocol.levels},
                    {"conditions", conditions}, {"training_seeds", protocol.training_seeds},
                    {"envs", protocol.envs}, {"rollouts", protocol.rollouts},
                    {"command_vx_mps", protocol.command_vx_mps}}},
      {"methods", methods},
      // null: the paper's default environment (engine/env_config.h)
      {"env_config", env_config.empty() ? nlohmann::json(nullptr)
                                        : nlohmann::json({{"file", env_config.string()},
                                                          {"fingerprint", env_config_fingerprint}})},
      {"episodes", episodes},
      {"threads", threads},
      {"mpi_ranks", ranks},
      {"wall_time_s", wall_s},
      {"finished_utc", when},
      {"machine", machine_description()},
      {"build", {{"version", b.version}, {"git_commit", b.git_commit},
                 {"build_type", b.build_type}, {"compiler", b.compiler},
                 {"bullet", b.bullet_version + " (" + b.bullet_precision + ")"},
                 {"embree", b.embree_version}}},
  };
  if (!settings.empty()) m["protocol"]["settings"] = settings;
  write_file_atomic(dir / "manifest.json", m.dump(2) + "\n");
}

}  // namespace unipoint
