#include "policies/learning_curve.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/atomic_file.h"
#include "policies/training_log.h"
#include "terrains/terrain_types.h"

namespace unipoint {
namespace {

struct Panel {
  std::string column, title;
};

// The geometry of the figure, in pixels, shared by the SVG and the PNG so that both show the
// same panels: each panel's frame, its y range and its polyline (non-finite values skipped).
struct PanelLayout {
  Panel panel;
  double top = 0, height = 0, left = 0, width = 0;
  double y_min = 0, y_max = 1;
  std::vector<std::pair<double, double>> points;  // (x, y) in pixels, y down
};

struct CurveLayout {
  double width = 0, height = 0;
  double left = 0, plot_width = 0;
  double x_max = 0;  // env_steps of the last row, for the x axis label
  std::vector<PanelLayout> panels;
};

PanelLayout layout_panel(const LogTable& log, const Panel& panel, double top, double height,
                         double left, double width) {
  PanelLayout p{panel, top, height, left, width, 0, 1, {}};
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
  p.y_min = y_min;
  p.y_max = y_max;
  for (const auto& r : log.rows) {
    if (!std::isfinite(r[yi])) continue;
    p.points.emplace_back(left + width * r[xi] / x_max,
                          top + height * (1.0 - (r[yi] - y_min) / (y_max - y_min)));
  }
  return p;
}

CurveLayout layout_curve(const LogTable& log) {
  const std::vector<Panel> panels = {{"mean_episode_return", "mean episode return"},
                                     {"success_rate", "success rate (crossed the goal line)"},
                                     {"mean_level", "mean terrain level (0-9)"}};
  const double panel_h = 140, gap = 30;
  CurveLayout c;
  c.width = 640;
  c.left = 60;
  c.plot_width = 560;
  c.height = 20 + panels.size() * (panel_h + gap) + 20;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    c.panels.push_back(
        layout_panel(log, panels[i], 20 + i * (panel_h + gap), panel_h, c.left, c.plot_width));
  }
  if (!log.rows.empty()) c.x_max = log.rows.back()[log.column("env_steps")];
  return c;
}

std::string format_curve_svg(const CurveLayout& c) {
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << c.width << "' height='" << c.height
      << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  char buf[96];
  for (const PanelLayout& p : c.panels) {
    svg << "<rect x='" << p.left << "' y='" << p.top << "' width='" << p.width << "' height='"
        << p.height << "' fill='none' stroke='#999'/>\n";
    svg << "<text x='" << p.left + 4 << "' y='" << p.top + 14 << "' font-size='12'>"
        << p.panel.title << "</text>\n";
    std::snprintf(buf, sizeof buf, "%.3g", p.y_max);
    svg << "<text x='" << p.left - 4 << "' y='" << p.top + 10
        << "' font-size='10' text-anchor='end'>" << buf << "</text>\n";
    std::snprintf(buf, sizeof buf, "%.3g", p.y_min);
    svg << "<text x='" << p.left - 4 << "' y='" << p.top + p.height
        << "' font-size='10' text-anchor='end'>" << buf << "</text>\n";
    svg << "<polyline fill='none' stroke='#1f77b4' stroke-width='1.2' points='";
    for (const auto& [x, y] : p.points) {
      std::snprintf(buf, sizeof buf, "%.1f,%.1f ", x, y);
      svg << buf;
    }
    svg << "'/>\n";
  }
  std::snprintf(buf, sizeof buf, "environment steps (0 .. %.3g)", c.x_max);
  svg << "<text x='" << c.left + c.plot_width / 2 << "' y='" << c.height - 6
      << "' font-size='11' text-anchor='middle'>" << buf << "</text>\n</svg>\n";
  return svg.str();
}

// An 8-bit RGB raster, rows top to bottom.
struct Raster {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;

  Raster(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 255) {}
  void set(int x, int y, std::uint32_t colour) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    std::uint8_t* px = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    px[0] = static_cast<std::uint8_t>(colour >> 16);
    px[1] = static_cast<std::uint8_t>(colour >> 8);
    px[2] = static_cast<std::uint8_t>(colour);
  }
  // A straight segment sampled at every pixel of its longer axis; `thick` adds the pixel below
  // and to the right, about the SVG's 1.2 px stroke.
  void line(double x0, double y0, double x1, double y1, std::uint32_t colour, bool thick) {
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(std::abs(x1 - x0),
                                                                  std::abs(y1 - y0)))));
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
      const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
      set(x, y, colour);
      if (thick) set(x + 1, y, colour), set(x, y + 1, colour);
    }
  }
};

// The same panels as the SVG, without text: frames and polylines (a single point is a dot).
Raster rasterize_curve(const CurveLayout& c) {
  Raster img(static_cast<int>(c.width), static_cast<int>(c.height));
  constexpr std::uint32_t kFrame = 0x999999, kCurve = 0x1f77b4;
  for (const PanelLayout& p : c.panels) {
    const double x0 = p.left, y0 = p.top, x1 = p.left + p.width, y1 = p.top + p.height;
    img.line(x0, y0, x1, y0, kFrame, false);
    img.line(x1, y0, x1, y1, kFrame, false);
    img.line(x1, y1, x0, y1, kFrame, false);
    img.line(x0, y1, x0, y0, kFrame, false);
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      const auto& a = p.points[i];
      const auto& b = p.points[i + 1 < p.points.size() ? i + 1 : i];
      img.line(a.first, a.second, b.first, b.second, kCurve, true);
    }
  }
  return img;
}

// PNG bytes through libpng's simplified write API (no timestamps: same raster, same bytes).
std::string encode_png(const Raster& img, const std::filesystem::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(img.width);
  image.height = static_cast<png_uint_32>(img.height);
  image.format = PNG_FORMAT_RGB;
  png_alloc_size_t bytes = 0;
  if (!png_image_write_to_memory(&image, nullptr, &bytes, 0, img.rgb.data(), 0, nullptr)) {
    throw std::runtime_error(path.string() + ": libpng cannot encode the learning curve: " +
                             image.message);
  }
  std::string out(bytes, '\0');
  if (!png_image_write_to_memory(&image, out.data(), &bytes, 0, img.rgb.data(), 0, nullptr)) {
    throw std::runtime_error(path.string() + ": libpng cannot encode the learning curve: " +
                             image.message);
  }
  out.resize(bytes);
  return out;
}

}  // namespace

void write_learning_curve(const std::filesystem::path& log_csv,
                          const std::filesystem::path& svg_path) {
  const CurveLayout layout = layout_curve(read_training_log(log_csv));
  write_file_atomic(svg_path, format_curve_svg(layout));
  std::filesystem::path png_path = svg_path;
  png_path.replace_extension(".png");
  write_file_atomic(png_path, encode_png(rasterize_curve(layout), png_path));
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
  // the steps above are this run's; a warm start's source trained before it
  for (const std::string& source : c.initialized_from) md << "| weights initialized from | " << source << " |\n";
  if (!log.rows.empty()) {
    // the last (up to) 20 rows: one iteration sees few episode ends on small runs
    const std::size_t n = std::min<std::size_t>(20, log.rows.size());
    const std::size_t first = log.rows.size() - n;
    const std::size_t episodes = log.column("episodes");
    double total_episodes = 0;
    for (std::size_t i = first; i < log.rows.size(); ++i) {
      const double e = log.rows[i][episodes];
      if (std::isfinite(e) && e > 0) total_episodes += e;
    }
    // episode figures: per episode, each iteration weighted by the episodes that ended in it;
    // iterations with none are skipped
    for (const char* col : {"mean_episode_return", "mean_episode_length_s", "success_rate",
                            "fall_rate"}) {
      const std::size_t k = log.column(col);
      double sum = 0, weight = 0;
      for (std::size_t i = first; i < log.rows.size(); ++i) {
        const double e = log.rows[i][episodes], v = log.rows[i][k];
        if (std::isfinite(e) && e > 0 && std::isfinite(v)) sum += e * v, weight += e;
      }
      if (weight > 0) std::snprintf(buf, sizeof buf, "%.3f", sum / weight);
      else std::snprintf(buf, sizeof buf, "n/a (no episode ended)");
      md << "| " << col << " (episodes of the last " << n << " iterations) | " << buf << " |\n";
    }
    std::snprintf(buf, sizeof buf, "%.0f", total_episodes);
    md << "| episodes ended in the last " << n << " iterations | " << buf << " |\n";
    // per-iteration figures: plain means over the iterations
    for (const char* col : {"mean_level", "train_steps_per_s"}) {
      const std::size_t k = log.column(col);
      double sum = 0, count = 0;
      for (std::size_t i = first; i < log.rows.size(); ++i)
        if (std::isfinite(log.rows[i][k])) sum += log.rows[i][k], count += 1;
      std::snprintf(buf, sizeof buf, "%.3f", count > 0 ? sum / count : NAN);
      md << "| " << col << " (mean of the last " << n << " iterations) | " << buf << " |\n";
    }
    md << "\nEpisode figures (return, length, success and fall rate) are per episode: each "
          "iteration's value weighted by its `episodes` (the episodes that ended in it), "
          "iterations without a finished episode skipped. The success rate is weighted the same "
          "way although its own denominator is the episodes with a forward command (not logged "
          "separately). `mean_level` and `train_steps_per_s` are means over the iterations.\n";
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
  if (!c.level0_values.empty()) {
    // a reader comparing these levels with a benchmark's must know they are not the paper's
    md << "\nThese are the training grid's own levels (`curriculum.level0_values`, not the paper's): "
          "level 0 of";
    bool first = true;
    for (const DifficultyRange& r : paper_difficulty_ranges()) {
      const auto it = c.level0_values.find(r.parameter);
      if (it == c.level0_values.end()) continue;
      md << (first ? " " : ", ") << r.parameter << " " << it->second << " (the paper's " << r.easy << ")";
      first = false;
    }
    md << ", each rising uniformly to the paper's level 9; the other parameters have the paper's "
          "levels. Benchmarks use the paper's levels.\n";
  }
  if (c.terrain_weights != kEqualTerrainWeights) {
    // the rows above then hold unequal numbers of environments, unlike the paper's grid
    md << "\nThe environments are not the paper's equal grid: `curriculum.terrain_weights` gives";
    for (std::size_t t = 0; t < kAllTerrainTypes.size(); ++t)
      md << (t == 0 ? " " : ", ") << terrain_type_name(kAllTerrainTypes[t]) << " " << c.terrain_weights[t];
    md << " environments per cycle of the round robin.\n";
  }
  if (!c.sessions.empty()) {
    md << "\n## Sessions: which process trained which iterations\n\n"
          "| iterations | environment steps | wall time | steps/s | started (UTC) | began | git commit | "
          "build | machine | layout |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const TrainingSession& s : c.sessions) {
      char hours[32], rate[32];
      std::snprintf(hours, sizeof hours, "%.2f h", s.wall_time_s / 3600.0);
      if (s.wall_time_s > 0) std::snprintf(rate, sizeof rate, "%.0f", s.env_steps / s.wall_time_s);
      else std::snprintf(rate, sizeof rate, "n/a");
      auto or_unknown = [](const std::string& v) { return v.empty() ? std::string("not recorded") : v; };
      const std::string range = s.end_iteration > s.first_iteration
                                    ? std::to_string(s.first_iteration) + "-" + std::to_string(s.end_iteration - 1)
                                    : "none (at " + std::to_string(s.first_iteration) + ")";
      md << "| " << range << " | " << s.env_steps << " | " << hours
         << " | " << rate << " | " << or_unknown(s.started_utc) << " | " << s.began << " | "
         << or_unknown(s.git_commit) << " | " << or_unknown(s.build_type) << " | " << or_unknown(s.machine)
         << " | " << or_unknown(s.layout) << " |\n";
    }
  }
  md << "\nLearning curve: `learning_curve.svg` (and `learning_curve.png`: the same panels, "
        "without text); every iteration: `log.csv`.\n";
  write_file_atomic(dir / "training_card.md", md.str());
}

}  // namespace unipoint
