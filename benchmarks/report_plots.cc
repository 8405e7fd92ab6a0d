#include "benchmarks/report_plots.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "benchmarks/result_tables.h"
#include "benchmarks/success_stats.h"
#include "benchmarks/svg_plot.h"
#include "core/atomic_file.h"

namespace unipoint {
namespace {

struct Count {
  std::size_t success = 0, n = 0;
  void add(const EpisodeRecord& r) {
    if (r.outcome == EpisodeEnd::kSimFault) return;  // excluded from n, as in every table
    ++n;
    if (r.outcome == EpisodeEnd::kSuccess) ++success;
  }
};

std::vector<std::string> methods_of(const std::vector<EpisodeRecord>& records) {
  std::vector<std::string> out;
  for (const auto& r : records) {
    if (std::find(out.begin(), out.end(), r.key.method) == out.end()) out.push_back(r.key.method);
  }
  return out;
}

PlotPoint point(std::size_t x, const Count& c) {
  const RateEstimate e = wilson_interval(c.success, c.n);
  return PlotPoint{x, 100.0 * e.rate, 100.0 * e.low, 100.0 * e.high};
}

std::vector<int> levels_of(const std::vector<EpisodeRecord>& records) {
  std::set<int> levels;
  for (const auto& r : records) {
    if (r.key.condition == "nominal" && r.key.level >= 0) levels.insert(r.key.level);
  }
  return {levels.begin(), levels.end()};
}

bool on_degradation_terrain(const EpisodeRecord& r) {
  return degradation_terrains().count(r.key.terrain) > 0;
}

// nominal first, then the point-loss levels by their number, then the other conditions by name
std::vector<std::string> conditions_of(const std::vector<EpisodeRecord>& records) {
  std::set<std::string> names;
  for (const auto& r : records) {
    if (on_degradation_terrain(r)) names.insert(r.key.condition);
  }
  std::vector<std::string> out(names.begin(), names.end());
  const auto key = [](const std::string& c) {
    const std::string prefix = "point_loss_";
    double loss = 0.0;
    const bool is_loss = c.rfind(prefix, 0) == 0;
    if (is_loss) {
      try {
        loss = std::stod(c.substr(prefix.size()));
      } catch (const std::exception&) {
      }
    }
    return std::make_tuple(c == "nominal" ? 0 : is_loss ? 1 : 2, loss, c);
  };
  std::sort(out.begin(), out.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
  return out;
}

}  // namespace

std::vector<ReportPlot> report_plots(const std::vector<EpisodeRecord>& records) {
  std::vector<ReportPlot> out;
  if (levels_of(records).size() >= 2) {
    out.push_back({"success_by_level.svg", "success rate by level, per terrain and method"});
  }
  if (conditions_of(records).size() >= 2) {
    out.push_back({"degradation.svg", "success rate under test-time degradation"});
  }
  return out;
}

std::string success_by_level_svg(const std::vector<EpisodeRecord>& records) {
  const std::vector<int> levels = levels_of(records);
  std::map<std::tuple<std::string, std::string, int>, Count> cells;  // [terrain, method, level]
  std::set<std::string> terrains;
  for (const auto& r : records) {
    if (r.key.condition != "nominal" || r.key.level < 0) continue;
    cells[{r.key.terrain, r.key.method, r.key.level}].add(r);
    terrains.insert(r.key.terrain);
  }
  PlotFigure f;
  f.title = "Success by level (nominal condition; bars: Wilson 95%)";
  f.x_label = "level";
  f.legend = methods_of(records);
  f.columns = 4;
  // the paper's terrain order, then any other terrain by name
  std::vector<std::string> order;
  for (const auto& t : paper_terrain_order()) {
    if (terrains.count(t)) order.push_back(t);
  }
  for (const auto& t : terrains) {
    if (std::find(order.begin(), order.end(), t) == order.end()) order.push_back(t);
  }
  for (const auto& t : order) {
    PlotPanel p;
    p.title = t;
    for (int l : levels) p.x_labels.push_back(std::to_string(l));
    for (const auto& m : f.legend) {
      PlotSeries s;
      s.name = m;
      for (std::size_t i = 0; i < levels.size(); ++i) {
        const auto it = cells.find({t, m, levels[i]});
        if (it != cells.end() && it->second.n > 0) s.points.push_back(point(i, it->second));
      }
      if (!s.points.empty()) p.series.push_back(s);
    }
    f.panels.push_back(p);
  }
  return format_svg(f);
}

std::string degradation_svg(const std::vector<EpisodeRecord>& records) {
  const std::vector<std::string> conditions = conditions_of(records);
  std::map<std::pair<std::string, std::string>, Count> cells;  // [method, condition]
  std::set<std::string> terrains;
  for (const auto& r : records) {
    if (!on_degradation_terrain(r)) continue;
    cells[{r.key.method, r.key.condition}].add(r);
    terrains.insert(r.key.terrain);
  }
  PlotFigure f;
  f.title = "Success under test-time degradation (bars: Wilson 95%)";
  f.x_label = "condition";
  f.legend = methods_of(records);
  PlotPanel p;
  for (const auto& t : terrains) p.title += (p.title.empty() ? "" : " + ") + t;
  p.title += " (pooled)";
  p.x_labels = conditions;
  for (const auto& m : f.legend) {
    PlotSeries s;
    s.name = m;
    for (std::size_t i = 0; i < conditions.size(); ++i) {
      const auto it = cells.find({m, conditions[i]});
      if (it != cells.end() && it->second.n > 0) s.points.push_back(point(i, it->second));
    }
    if (!s.points.empty()) p.series.push_back(s);
  }
  f.panels.push_back(p);
  return format_svg(f);
}

void write_report_plots(const std::filesystem::path& dir, const std::vector<EpisodeRecord>& records) {
  for (const ReportPlot& p : report_plots(records)) {
    write_file_atomic(dir / p.file, p.file == "success_by_level.svg" ? success_by_level_svg(records)
                                                                     : degradation_svg(records));
  }
}

}  // namespace unipoint
