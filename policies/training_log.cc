#include "policies/training_log.h"

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"

namespace unipoint {
namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

std::string join(const std::vector<std::string>& cells) {
  std::string s;
  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on const char* + std::string
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) s += ',';
    s += cells[i];
  }
  return s;
}

// Columns a later build added whose value was 0 in every run before them: reward terms (their
// weighted value) and the symmetry loss (no such loss was applied).
bool zero_before_it_existed(const std::string& column) {
  return column.rfind("reward_", 0) == 0 || column == "symmetry_loss";
}

// For a log written before such columns were added: where each of this build's columns sits in
// the old header (-1: a column the old build did not have, whose value was 0). Empty when the
// old header is not this build's columns less some of those, in order.
std::vector<int> added_column_migration(const std::vector<std::string>& old_columns,
                                        const std::vector<std::string>& columns) {
  std::vector<int> from;
  std::size_t next = 0;
  for (const std::string& c : columns) {
    if (next < old_columns.size() && old_columns[next] == c) {
      from.push_back(static_cast<int>(next++));
    } else if (zero_before_it_existed(c)) {
      from.push_back(-1);
    } else {
      return {};
    }
  }
  return next == old_columns.size() ? from : std::vector<int>{};
}

}  // namespace

std::string format_log_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

TrainingLog::TrainingLog(std::filesystem::path path, std::vector<std::string> columns,
                         long first_new_iteration)
    : path_(std::move(path)), columns_(std::move(columns)) {
  const std::string header = join(columns_);
  if (std::filesystem::exists(path_)) {
    std::istringstream in(read_file(path_));
    std::string first;
    std::getline(in, first);
    const std::vector<std::string> old_columns = split_csv_line(first);
    std::vector<int> from;
    if (first != header) {
      from = added_column_migration(old_columns, columns_);
      if (from.empty())
        throw std::runtime_error("training log '" + path_.string() +
                                 "': its header differs from this build's columns by more than "
                                 "added reward terms and the symmetry loss (a log of another version); move it away or "
                                 "start a new run folder");
    }
    std::string kept = header + "\n";
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      const long iteration = std::strtol(line.c_str(), nullptr, 10);
      std::vector<std::string> cells = split_csv_line(line);
      // a torn last line (crash mid-write) has fewer cells: drop it with the later rows
      if (iteration >= first_new_iteration || cells.size() != old_columns.size())
        continue;
      if (!from.empty()) {
        // the added terms did not exist in that run: their weighted value was 0
        std::vector<std::string> migrated;
        for (const int i : from) migrated.push_back(i < 0 ? "0" : cells[static_cast<std::size_t>(i)]);
        cells = std::move(migrated);
      }
      kept += join(cells) + "\n";
    }
    write_file_atomic(path_, kept);
  } else {
    write_file_atomic(path_, header + "\n");
  }
  file_ = std::fopen(path_.c_str(), "a");
  if (!file_)
    throw std::runtime_error("training log '" + path_.string() + "': cannot open for appending (" +
                             std::strerror(errno) + ")");
}

TrainingLog::~TrainingLog() {
  if (file_) std::fclose(file_);
}

void TrainingLog::append(const LogRow& row) {
  if (row.size() != columns_.size())
    throw std::logic_error("training log: row has " + std::to_string(row.size()) + " cells, " +
                           std::to_string(columns_.size()) + " columns");
  std::string line;
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (row[i].first != columns_[i])
      throw std::logic_error("training log: cell " + std::to_string(i) + " is '" + row[i].first +
                             "', column '" + columns_[i] + "'");
    if (i) line += ',';
    line += format_log_number(row[i].second);
  }
  line += "\n";
  if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0)
    throw std::runtime_error("training log '" + path_.string() + "': write failed (" +
                             std::strerror(errno) + ")");
}

std::size_t LogTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw std::runtime_error("training log '" + source + "': no column '" + name + "'");
}

LogTable read_training_log(const std::filesystem::path& path) {
  LogTable t;
  t.source = path.string();
  std::istringstream in(read_file(path));
  std::string line;
  if (!std::getline(in, line))
    throw std::runtime_error("training log '" + path.string() + "': empty, expected a header");
  t.columns = split_csv_line(line);
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_csv_line(line);
    if (cells.size() != t.columns.size())
      throw std::runtime_error("training log '" + path.string() + "': line " + std::to_string(n) +
                               " has " + std::to_string(cells.size()) + " cells, expected " +
                               std::to_string(t.columns.size()));
    std::vector<double> row;
    for (const std::string& c : cells) row.push_back(std::strtod(c.c_str(), nullptr));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace unipoint
