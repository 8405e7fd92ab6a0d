#pragma once
// report.md (the tables side by side with the paper's, for people) and manifest.json (what
// produced a run: protocol, seeds, versions, machine, wall time), both written atomically.

#include <filesystem>
#include <string>
#include <vector>

#include "benchmarks/episode.h"
#include "benchmarks/protocol.h"
#include "core/machine_info.h"  // machine_description(), used in manifests

namespace unipoint {

// Markdown text of the report.
// `methods` says where each method's policy came from (empty when unknown, e.g. after a merge).
std::string format_report(const std::string& protocol_name, const std::string& description,
                          const std::vector<MethodSpec>& methods,
                          const std::vector<EpisodeRecord>& records);
void write_report(const std::filesystem::path& dir, const std::string& protocol_name,
                  const std::string& description, const std::vector<MethodSpec>& methods,
                  const std::vector<EpisodeRecord>& records);

// `threads` per process; `ranks` MPI processes (1 without MPI); `env_config` the environment
// YAML of bench --env-config (empty: the default environment) and its env_config_fingerprint.
void write_manifest(const std::filesystem::path& dir, const Protocol& protocol,
                    const std::string& fingerprint, int threads, double wall_s,
                    std::size_t episodes, int ranks = 1,
                    const std::filesystem::path& env_config = {},
                    const std::string& env_config_fingerprint = "");

}  // namespace unipoint
