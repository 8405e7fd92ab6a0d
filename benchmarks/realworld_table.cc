#include "benchmarks/realworld_table.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "benchmarks/paper_reference.h"

namespace unipoint {
namespace {

// Our setting names (benchmarks/protocols/realworld.yaml) and the paper's row each reproduces,
// in the paper's row order.
struct RowMatch {
  const char* setting;
  const char* paper_terrain;
  const char* paper_setting;
};
constexpr RowMatch kRows[] = {
    {"stairs_20cm", "stairs", "20 cm steps"},
    {"slope_20deg", "slope", "20 deg"},
    {"platform_50cm", "platform", "50 cm"},
    {"platform_70cm", "platform", "70 cm"},
    {"gap_50cm", "gap", "50 cm"},
    {"gap_100cm", "gap", "100 cm"},
    {"beam_30cm", "beam", "30 cm width"},
    {"stones_35cm_30cm", "stones", "35 cm stones / 30 cm spacing"},
    {"barrier_45cm", "barrier", "45 cm height"},
    {"backward_stairs_20cm", "backward_stairs", "same as stairs"},
};

int row_rank(const std::string& setting) {
  for (std::size_t i = 0; i < std::size(kRows); ++i) {
    if (setting == kRows[i].setting) return static_cast<int>(i);
  }
  return static_cast<int>(std::size(kRows));
}

const PaperReference::RealWorldRow* paper_row(const std::string& setting) {
  for (const RowMatch& m : kRows) {
    if (setting != m.setting) continue;
    for (const auto& row : paper_reference().real_world) {
      if (row.terrain == m.paper_terrain && row.setting == m.paper_setting) return &row;
    }
  }
  return nullptr;
}

struct Count {
  std::size_t success = 0, n = 0;
};

// One table in memory: rows (condition, setting), our methods, the paper's methods.
struct Table {
  std::vector<std::pair<std::string, std::string>> rows;
  std::vector<std::string> methods;        // ours, in record order
  std::vector<std::string> paper_methods;  // the paper's columns, in its order
  std::map<std::tuple<std::string, std::string, std::string>, Count> cells;  // [cond, set, m]

  std::vector<std::string> header() const {
    std::vector<std::string> h = {"setting", "condition", "paper_row"};
    for (const auto& m : methods) {
      h.push_back(m);
      if (std::count(paper_methods.begin(), paper_methods.end(), m)) h.push_back(m + "_paper_real_robot");
    }
    for (const auto& m : paper_methods) {
      if (!std::count(methods.begin(), methods.end(), m)) h.push_back(m + "_paper_real_robot");
    }
    return h;
  }

  std::vector<std::string> row(const std::pair<std::string, std::string>& r) const {
    const auto& [condition, setting] = r;
    const PaperReference::RealWorldRow* paper = condition == "nominal" ? paper_row(setting) : nullptr;
    const int trials = paper_reference().real_world_trials;
    const auto paper_cell = [&](const std::string& m) {
      if (!paper) return std::string();
      const auto it = paper->successes.find(m);
      return it == paper->successes.end() ? std::string()
                                          : std::to_string(it->second) + "/" + std::to_string(trials);
    };
    // the paper counted its settings without degradation only
    const RowMatch* match = nullptr;
    for (const RowMatch& k : kRows) {
      if (setting == k.setting && condition == "nominal") match = &k;
    }
    std::vector<std::string> out = {
        setting, condition,
        match ? std::string(match->paper_terrain) + ": " + match->paper_setting : std::string()};
    for (const auto& m : methods) {
      const auto it = cells.find({condition, setting, m});
      out.push_back(it == cells.end() ? std::string()
                                      : std::to_string(it->second.success) + "/" +
                                            std::to_string(it->second.n));
      if (std::count(paper_methods.begin(), paper_methods.end(), m)) out.push_back(paper_cell(m));
    }
    for (const auto& m : paper_methods) {
      if (!std::count(methods.begin(), methods.end(), m)) out.push_back(paper_cell(m));
    }
    return out;
  }
};

Table make_table(const std::vector<EpisodeRecord>& records) {
  Table t;
  t.paper_methods = paper_reference().real_world_methods;
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& r : records) {
    if (r.key.level != -1) continue;
    if (std::find(t.methods.begin(), t.methods.end(), r.key.method) == t.methods.end()) {
      t.methods.push_back(r.key.method);
    }
    const std::pair<std::string, std::string> row{r.key.condition, r.key.terrain};
    if (seen.insert(row).second) t.rows.push_back(row);
    Count& c = t.cells[{r.key.condition, r.key.terrain, r.key.method}];
    if (r.outcome == EpisodeEnd::kSimFault) continue;  // excluded from n, as in every table
    ++c.n;
    if (r.outcome == EpisodeEnd::kSuccess) ++c.success;
  }
  // nominal first, then the other conditions by name; settings in the paper's row order
  std::sort(t.rows.begin(), t.rows.end(), [](const auto& a, const auto& b) {
    const auto key = [](const std::pair<std::string, std::string>& r) {
      return std::make_tuple(r.first != "nominal", r.first, row_rank(r.second), r.second);
    };
    return key(a) < key(b);
  });
  return t;
}

}  // namespace

bool has_exact_settings(const std::vector<EpisodeRecord>& records) {
  return std::any_of(records.begin(), records.end(),
                     [](const EpisodeRecord& r) { return r.key.level == -1; });
}

std::string paper_real_world_row(const std::string& name) {
  for (const RowMatch& m : kRows) {
    if (name == m.setting) return std::string(m.paper_terrain) + "," + m.paper_setting;
  }
  return "";
}

std::string realworld_csv(const std::vector<EpisodeRecord>& records) {
  const Table t = make_table(records);
  std::ostringstream out;
  const auto line = [&](const std::vector<std::string>& f) {
    for (std::size_t i = 0; i < f.size(); ++i) out << (i ? "," : "") << f[i];
    out << "\n";
  };
  line(t.header());
  for (const auto& r : t.rows) line(t.row(r));
  return out.str();
}

std::string realworld_markdown(const std::vector<EpisodeRecord>& records) {
  const Table t = make_table(records);
  std::ostringstream md;
  md << "## Real-world settings, simulated (`realworld.csv`)\n\n"
        "The paper's counts (columns ending in `_paper_real_robot`) are from a physical robot: "
        "20 trials per setting on the DR02 humanoid. Ours are from this simulator, on "
        "tiles built at the same dimensions. They are different experiments, printed side by "
        "side for orientation only. Cells are successes / episodes.\n\n";
  const auto line = [&](const std::vector<std::string>& f) {
    md << "|";
    for (const auto& x : f) md << " " << (x.empty() ? "—" : x) << " |";
    md << "\n";
  };
  const std::vector<std::string> h = t.header();
  line(h);
  md << "|";
  for (std::size_t i = 0; i < h.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& r : t.rows) line(t.row(r));
  md << "\n";
  return md.str();
}

}  // namespace unipoint
