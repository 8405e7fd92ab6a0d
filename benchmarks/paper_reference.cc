#include "benchmarks/paper_reference.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace unipoint {
namespace {

// Rows of a reference CSV without comment lines; the first row is the header.
std::vector<std::vector<std::string>> read_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the paper's reference table");
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    rows.push_back(f);
  }
  if (rows.empty()) throw std::runtime_error(path.string() + ": empty reference table");
  return rows;
}

double number(const std::string& s, const std::filesystem::path& path) {
  try {
    return std::stod(s);
  } catch (const std::exception&) {
    throw std::runtime_error(path.string() + ": expected a number, got '" + s + "'");
  }
}

PaperReference load() {
  const std::filesystem::path dir(UNIPOINT_REFERENCE_DIR);
  PaperReference ref;
  {
    const auto path = dir / "paper_sim_success.csv";
    const auto rows = read_rows(path);
    const auto& header = rows[0];  // method,group,stairs,...
    for (std::size_t r = 1; r < rows.size(); ++r) {
      for (std::size_t c = 2; c < header.size() && c < rows[r].size(); ++c) {
        ref.sim_success[rows[r][0]][header[c]] = number(rows[r][c], path);
      }
    }
  }
  {
    const auto path = dir / "paper_degradation.csv";
    const auto rows = read_rows(path);
    const auto& header = rows[0];  // point_loss_pct,unipoint,depth_cnn,height_sampling
    for (std::size_t r = 1; r < rows.size(); ++r) {
      const double pct = number(rows[r][0], path);
      for (std::size_t c = 1; c < header.size() && c < rows[r].size(); ++c) {
        ref.degradation[header[c]][pct] = number(rows[r][c], path);
      }
    }
  }
  {
    const auto path = dir / "paper_ablation_metrics.csv";
    const auto rows = read_rows(path);  // metric,terrain,full,ablated,ablation
    for (std::size_t r = 1; r < rows.size(); ++r) {
      const auto& f = rows[r];
      if (f.size() < 5) throw std::runtime_error(path.string() + ": expected 5 columns");
      ref.ablation[f[0]][f[1]]["full"] = number(f[2], path);
      ref.ablation[f[0]][f[1]][f[4]] = number(f[3], path);
    }
  }
  {
    const auto path = dir / "paper_real_world.csv";
    const auto rows = read_rows(path);  // terrain,setting,unipoint,blind,elevation_map
    const auto& header = rows[0];
    if (header.size() < 3) throw std::runtime_error(path.string() + ": expected method columns");
    ref.real_world_methods.assign(header.begin() + 2, header.end());
    for (std::size_t r = 1; r < rows.size(); ++r) {
      PaperReference::RealWorldRow row;
      row.terrain = rows[r].at(0);
      row.setting = rows[r].size() > 1 ? rows[r][1] : "";
      for (std::size_t c = 2; c < header.size() && c < rows[r].size(); ++c) {
        if (!rows[r][c].empty()) row.successes[header[c]] = static_cast<int>(number(rows[r][c], path));
      }
      ref.real_world.push_back(row);
    }
  }
  return ref;
}

}  // namespace

std::optional<double> PaperReference::success(const std::string& method,
                                              const std::string& terrain) const {
  const auto m = sim_success.find(method);
  if (m == sim_success.end()) return std::nullopt;
  const auto t = m->second.find(terrain);
  if (t == m->second.end()) return std::nullopt;
  return t->second;
}

const PaperReference& paper_reference() {
  static const PaperReference ref = load();
  return ref;
}

}  // namespace unipoint
