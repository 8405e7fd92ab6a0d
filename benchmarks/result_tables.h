#pragma once
// The paper's tables, derived only from episodes.csv records. Rates are percentages with a Wilson
// 95% interval and n; the paper's figure stands beside ours where it has one. Simulation faults
// are excluded from n and counted in their own column; policy faults count as failures.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "benchmarks/episode.h"

namespace unipoint {

// sim_success.csv: rows methods, columns the terrains in the paper's order, at `level`
// (the hardest, 9, in the paper) and `condition` ("nominal").
std::string sim_success_csv(const std::vector<EpisodeRecord>& records, int level,
                            const std::string& condition);
// success_by_level.csv: one row per (method, condition, terrain, level).
std::string success_by_level_csv(const std::vector<EpisodeRecord>& records);
// degradation.csv: per (method, condition), pooled over stairs, beam, stones and barrier (the
// paper's four exteroception-heavy terrains) where present; a condition's row also pairs its
// episodes with their nominal twins (same method and coordinates, the same seed): successes lost
// and gained and the exact McNemar p (success_stats.h). Pairs with a simulation fault are left out.
std::string degradation_csv(const std::vector<EpisodeRecord>& records);
// ablation_metrics.csv: per (method, terrain) the mean absolute velocity error and the
// illegal-contact ratio, with the paper's quoted values beside.
std::string ablation_metrics_csv(const std::vector<EpisodeRecord>& records);

// Writes all four (atomically) into `dir`, and realworld.csv (benchmarks/realworld_table.h) when
// the run has exact-value settings.
void write_result_tables(const std::filesystem::path& dir, const std::vector<EpisodeRecord>& records);

// The terrains that degradation.csv pools over (the paper's four exteroception-heavy ones).
const std::set<std::string>& degradation_terrains();

// The terrains in the paper's column order.
const std::vector<std::string>& paper_terrain_order();

}  // namespace unipoint
