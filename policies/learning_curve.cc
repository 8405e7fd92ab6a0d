#include "policies/learning_curve.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "policies/training_log.h"
#include "terrains/terrain_types.h"

namespace unipoint {
namespace {

struct Panel {
  std::string column, title;
};

// One panel: a polyline of column(y) over env_steps(x), with min/max labels.
void draw_panel(std::ostringstream& svg, const LogTable& log, const Panel& panel, double top,
                double height, double left, double width) {
  const std::size_t xi = log.column("env_steps"), yi = log.column(panel.column);
  double x_max = 1, y_min = INFINITY, y_max = -INFINITY;
  for (const auto& r : log.rows) {
    x_max = std::max(x_max, r[xi]);
    if (std::isfinite(r[yi])) {
      y_min = std::min(y_min, r[yi]);
      y_max = std::max(y_max, r[yi]);
    }
  }
  if (!std::isfinite(y_min)) y_min = 0, y_max = 1;
  if (y_max - y_min < 1e-9) y_max = y_min + 1;
  svg << "<rect x='" << left << "' y='" << top << "' width='" << width << "' height='" << height
      << "' fill='none' stroke='#999'/>\n";
  svg << "<text x='" << left + 4 << "' y='" << top + 14 << "' font-size='12'>" << panel.title
      << "</text>\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", y_max);
  svg << "<text x='" << left - 4 << "' y='" << top + 10 << "' font-size='10' text-anchor='end'>" << buf << "</text>\n";
  std::snprintf(buf, sizeof buf, "%.3g", y_min);
  svg << "<text x='" << left - 4 << "' y='" << top + height << "' font-size='10' text-anchor='end'>" << buf << "</text>\n";
  svg << "<polyline fill='none' stroke='#1f77b4' stroke-width='1.2' points='";
  for (const auto& r : log.rows) {
    if (!std::isfinite(r[yi])) continue;
    const double px = left + width * r[xi] / x_max;
    const double py = top + height * (1.0 - (r[yi] - y_min) / (y_max - y_min));
    std::snprintf(buf, sizeof buf, "%.1f,%.1f ", px, py);
    svg << buf;
  }
  svg << "'/>\n";
}

}  // namespace

void write_learning_curve(const std::filesystem::path& log_csv, const std::filesystem::path& svg_path) {
  const LogTable log = read_training_log(log_csv);
  const std::vector<Panel> panels = {{"mean_episode_return", "mean episode return"},
                                     {"success_rate", "success rate (crossed the goal line)"},
                                     {"mean_level", "mean terrain level (0-9)"}};
  const double W = 640, left = 60, width = 560, panel_h = 140, gap = 30;
  const double H = 20 + panels.size() * (panel_h + gap) + 20;
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
      << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  for (std::size_t i = 0; i < panels.size(); ++i)
    draw_panel(svg, log, panels[i], 20 + i * (panel_h + gap), panel_h, left, width);
  double x_max = 0;
  if (!log.rows.empty()) x_max = log.rows.back()[log.column("env_steps")];
  char buf[96];
  std::snprintf(buf, sizeof buf, "environment steps (0 .. %.3g)", x_max);
  svg << "<text x='" << left + width / 2 << "' y='" << H - 6
      << "' font-size='11' text-anchor='middle'>" << buf << "</text>\n</svg>\n";
  write_file_atomic(svg_path, svg.str());
}

void write_training_card(const std::filesystem::path& dir, const TrainingCard& c) {
  const LogTable log = read_training_log(dir / "log.csv");
  std::ostringstream md;
  md << "# Training card: `" << c.policy << "`\n\n"
     << "| | |\n|---|---|\n"
     << "| iterations | " << c.iterations << " |\n"
     << "| environment steps | " << c.env_steps << " |\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f h", c.wall_time_s / 3600.0);
  md << "| wall time | " << buf << " |\n"
     << "| machine | " << c.machine << " |\n"
     << "| seed | " << c.seed << " |\n"
     << "| environments | " << c.num_envs << " (" << c.threads << " simulation threads per rank) |\n"
     << "| git commit | " << c.git_commit << " |\n";
  if (!log.rows.empty()) {
    // the mean of the last (up to) 20 rows: one iteration sees few episode ends on small runs
    const std::size_t n = std::min<std::size_t>(20, log.rows.size());
    for (const char* col : {"mean_episode_return", "mean_episode_length_s", "success_rate",
                            "fall_rate", "mean_level", "train_steps_per_s"}) {
      const std::size_t k = log.column(col);
      double sum = 0, count = 0;
      for (std::size_t i = log.rows.size() - n; i < log.rows.size(); ++i)
        if (std::isfinite(log.rows[i][k])) sum += log.rows[i][k], count += 1;
      std::snprintf(buf, sizeof buf, "%.3f", count > 0 ? sum / count : NAN);
      md << "| " << col << " (last " << n << " iterations) | " << buf << " |\n";
    }
  }
  md << "\n## Curriculum: environments per level at the last checkpoint\n\n| terrain |";
  for (int l = 0; l < kNumLevels; ++l) md << " " << l << " |";
  md << "\n|---|";
  for (int l = 0; l < kNumLevels; ++l) md << "---|";
  md << "\n";
  for (std::size_t t = 0; t < c.level_histograms.size() && t < kAllTerrainTypes.size(); ++t) {
    md << "| " << terrain_type_name(kAllTerrainTypes[t]) << " |";
    for (int n : c.level_histograms[t]) md << " " << n << " |";
    md << "\n";
  }
  md << "\nLearning curve: `learning_curve.svg`; every iteration: `log.csv`.\n";
  write_file_atomic(dir / "training_card.md", md.str());
}

}  // namespace unipoint
