#include "benchmarks/episodes_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"

namespace unipoint {
namespace {

std::string format_number(double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

std::string sanitize(std::string s) {
  for (char& c : s) {
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = ' ';
  }
  return s;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::stringstream ss(line);
  while (std::getline(ss, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// The header before session 23 added max_progress_m: still read (that column then NaN), so that
// the committed results of earlier sessions stay comparable; never written.
const std::string& episodes_csv_header_without_max_progress() {
  static const std::string header =
      "method,condition,terrain,level,seed,env,rollout,outcome,distance_m,duration_s,"
      "mean_velocity_error_mps,illegal_contact_ratio,note";
  return header;
}

}  // namespace

const std::string& episodes_csv_header() {
  static const std::string header =
      "method,condition,terrain,level,seed,env,rollout,outcome,distance_m,duration_s,"
      "mean_velocity_error_mps,illegal_contact_ratio,max_progress_m,note";
  return header;
}

std::string format_episodes_csv(std::vector<EpisodeRecord> records) {
  std::sort(records.begin(), records.end(),
            [](const EpisodeRecord& a, const EpisodeRecord& b) { return a.key < b.key; });
  std::ostringstream out;
  out << episodes_csv_header() << "\n";
  for (const EpisodeRecord& r : records) {
    const EpisodeKey& k = r.key;
    out << k.method << "," << k.condition << "," << k.terrain << "," << k.level << "," << k.seed
        << "," << k.env << "," << k.rollout << "," << to_string(r.outcome) << ","
        << format_number(r.distance_m) << "," << format_number(r.duration_s) << ","
        << format_number(r.mean_velocity_error_mps) << "," << format_number(r.illegal_contact_ratio)
        << "," << format_number(r.max_progress_m) << "," << sanitize(r.note) << "\n";
  }
  return out.str();
}

void write_episodes_csv(const std::filesystem::path& path, std::vector<EpisodeRecord> records) {
  write_file_atomic(path, format_episodes_csv(std::move(records)));
}

std::vector<EpisodeRecord> read_episodes_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open episodes file");
  return parse_episodes_csv(in, path.string());
}

std::vector<EpisodeRecord> parse_episodes_csv(std::istream& in, const std::string& source) {
  const std::filesystem::path path(source);  // only names the source in messages
  std::string line;
  if (!std::getline(in, line) ||
      (line != episodes_csv_header() && line != episodes_csv_header_without_max_progress())) {
    throw std::runtime_error(path.string() + ":1: expected the header '" + episodes_csv_header() +
                             "' (or the one before max_progress_m, '" +
                             episodes_csv_header_without_max_progress() + "')");
  }
  const bool has_max_progress = line == episodes_csv_header();
  const std::size_t columns = has_max_progress ? 14 : 13;
  std::vector<EpisodeRecord> records;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const auto f = split(line);
    const auto where = [&](const char* column) {
      return path.string() + ":" + std::to_string(line_no) + ": column '" + column + "': ";
    };
    if (f.size() != columns) {
      throw std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": expected " +
                               std::to_string(columns) + " columns, got " +
                               std::to_string(f.size()));
    }
    const auto to_int = [&](const std::string& s, const char* column) {
      try {
        std::size_t used = 0;
        const int v = std::stoi(s, &used);
        if (used == s.size()) return v;
      } catch (const std::exception&) {
      }
      throw std::runtime_error(where(column) + "expected an integer, got '" + s + "'");
    };
    const auto to_double = [&](const std::string& s, const char* column) {
      if (s == "nan") return std::nan("");
      try {
        std::size_t used = 0;
        const double v = std::stod(s, &used);
        if (used == s.size()) return v;
      } catch (const std::exception&) {
      }
      throw std::runtime_error(where(column) + "expected a number, got '" + s + "'");
    };
    EpisodeRecord r;
    r.key = EpisodeKey{f[0], f[1], f[2], to_int(f[3], "level"), to_int(f[4], "seed"),
                       to_int(f[5], "env"), to_int(f[6], "rollout")};
    try {
      r.outcome = outcome_from_string(f[7]);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(where("outcome") + e.what());
    }
    r.distance_m = to_double(f[8], "distance_m");
    r.duration_s = to_double(f[9], "duration_s");
    r.mean_velocity_error_mps = to_double(f[10], "mean_velocity_error_mps");
    r.illegal_contact_ratio = to_double(f[11], "illegal_contact_ratio");
    r.max_progress_m = has_max_progress ? to_double(f[12], "max_progress_m") : std::nan("");
    r.note = f[columns - 1];
    records.push_back(std::move(r));
  }
  return records;
}

}  // namespace unipoint
