#pragma once
// realworld.csv: the exact-value settings (level -1 episodes, e.g. the realworld and occlusion
// protocols) as the paper's real-world table: rows settings, columns methods, cells k/n, with the
// paper's counts from its physical robot beside ours. Derived only from episodes.csv records.

#include <string>
#include <vector>

#include "benchmarks/episode.h"

namespace unipoint {

// True when some record is on an exact-value setting (level -1).
bool has_exact_settings(const std::vector<EpisodeRecord>& records);

// The paper's row ("<terrain>,<setting>" of paper_real_world.csv) that our setting `name`
// reproduces, or "" when none (e.g. the occlusion settings, which the paper shows but does not
// count).
std::string paper_real_world_row(const std::string& name);

// Columns: setting, condition, paper_row, then per method `<m>` (successes/n; simulation faults
// excluded from n) followed by `<m>_paper_real_robot` when the paper has that method, then the
// paper's other methods as `<m>_paper_real_robot`. Paper cells are filled on the nominal
// condition only: the paper's counts are without degradation.
std::string realworld_csv(const std::vector<EpisodeRecord>& records);

// The same table as Markdown for report.md, preceded by the plain statement that the paper's
// counts come from a physical robot and ours from simulation.
std::string realworld_markdown(const std::vector<EpisodeRecord>& records);

}  // namespace unipoint
