#pragma once
// The report's figures, derived only from episodes.csv records and written as SVG beside it:
// success_by_level.svg (one panel per terrain, one line per method, nominal condition) when a
// run has two or more levels, and degradation.svg (success pooled over stairs, beam, stones and
// barrier per test-time condition, as degradation.csv) when it has two or more conditions there.

#include <filesystem>
#include <string>
#include <vector>

#include "benchmarks/episode.h"

namespace unipoint {

struct ReportPlot {
  std::string file;  // name inside the run folder
  std::string alt;   // what it shows, for the Markdown image
};

// The figures the records support, in report order.
std::vector<ReportPlot> report_plots(const std::vector<EpisodeRecord>& records);

std::string success_by_level_svg(const std::vector<EpisodeRecord>& records);
std::string degradation_svg(const std::vector<EpisodeRecord>& records);

// Writes report_plots(records) into `dir`, each atomically.
void write_report_plots(const std::filesystem::path& dir, const std::vector<EpisodeRecord>& records);

}  // namespace unipoint
