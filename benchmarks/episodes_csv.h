#pragma once
// episodes.csv: the one file a benchmark run produces; everything else is derived from it.
// Rows are in canonical key order, numbers in a fixed format, so the same episodes give the same
// bytes whatever the thread count, sharding or interruption history.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "benchmarks/episode.h"

namespace unipoint {

// The header line (without newline).
const std::string& episodes_csv_header();

// Formats records (sorted by key first) as the file's full text.
std::string format_episodes_csv(std::vector<EpisodeRecord> records);

// Writes atomically.
void write_episodes_csv(const std::filesystem::path& path, std::vector<EpisodeRecord> records);

// Reads a file written by write_episodes_csv; errors name the file, line and column.
std::vector<EpisodeRecord> read_episodes_csv(const std::filesystem::path& path);
// The same from a stream (e.g. a file's text sent by another MPI rank); `source` names it in
// error messages.
std::vector<EpisodeRecord> parse_episodes_csv(std::istream& in, const std::string& source);

}  // namespace unipoint
