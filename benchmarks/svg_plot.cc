#include "benchmarks/svg_plot.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace unipoint {
namespace {

// panel geometry (px): the plot area sits inside margins for the axis labels and the title
constexpr double kPanelW = 300, kPanelH = 210;
constexpr double kLeft = 46, kRight = 12, kTop = 26, kBottom = 44;
constexpr double kHeader = 34;  // figure title
constexpr double kLegendRow = 18;

// colour-blind-safe palette (Okabe-Ito), cycled
constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                    "#E69F00", "#56B4E9", "#F0E442", "#000000"};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

const char* colour_of(const PlotFigure& f, const std::string& name) {
  const auto it = std::find(f.legend.begin(), f.legend.end(), name);
  const std::size_t i = it == f.legend.end() ? 0 : static_cast<std::size_t>(it - f.legend.begin());
  return kColours[i % std::size(kColours)];
}

void panel(std::ostringstream& s, const PlotFigure& f, const PlotPanel& p, double ox, double oy) {
  const double w = kPanelW - kLeft - kRight, h = kPanelH - kTop - kBottom;
  const double x0 = ox + kLeft, y0 = oy + kTop;
  const std::size_t nx = std::max<std::size_t>(p.x_labels.size(), 1);
  const auto px = [&](std::size_t i) { return x0 + w * (static_cast<double>(i) + 0.5) / nx; };
  const auto py = [&](double pct) { return y0 + h * (1.0 - std::clamp(pct, 0.0, 100.0) / 100.0); };

  s << "<g>\n<text x=\"" << num(x0 + w / 2) << "\" y=\"" << num(oy + 16)
    << "\" text-anchor=\"middle\" font-size=\"12\" font-weight=\"bold\">" << escape(p.title)
    << "</text>\n";
  // y grid and labels every 25 %
  for (int g = 0; g <= 100; g += 25) {
    s << "<line x1=\"" << num(x0) << "\" y1=\"" << num(py(g)) << "\" x2=\"" << num(x0 + w)
      << "\" y2=\"" << num(py(g)) << "\" stroke=\"#dddddd\"/>\n";
    s << "<text x=\"" << num(x0 - 4) << "\" y=\"" << num(py(g) + 3)
      << "\" text-anchor=\"end\" font-size=\"9\">" << g << "</text>\n";
  }
  s << "<rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\"" << num(w)
    << "\" height=\"" << num(h) << "\" fill=\"none\" stroke=\"#888888\"/>\n";
  // x labels, rotated when there are many or long ones
  std::size_t longest = 0;
  for (const auto& l : p.x_labels) longest = std::max(longest, l.size());
  const bool rotate = longest * nx > 40;
  for (std::size_t i = 0; i < p.x_labels.size(); ++i) {
    const double x = px(i), y = y0 + h + 12;
    s << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" font-size=\"9\" text-anchor=\""
      << (rotate ? "end" : "middle") << "\"";
    if (rotate) s << " transform=\"rotate(-35 " << num(x) << " " << num(y) << ")\"";
    s << ">" << escape(p.x_labels[i]) << "</text>\n";
  }
  s << "<text x=\"" << num(x0 + w / 2) << "\" y=\"" << num(oy + kPanelH - 4)
    << "\" text-anchor=\"middle\" font-size=\"10\">" << escape(f.x_label) << "</text>\n";
  s << "<text x=\"" << num(ox + 11) << "\" y=\"" << num(y0 + h / 2)
    << "\" text-anchor=\"middle\" font-size=\"10\" transform=\"rotate(-90 " << num(ox + 11) << " "
    << num(y0 + h / 2) << ")\">" << escape(f.y_label) << "</text>\n";

  for (const PlotSeries& ser : p.series) {
    const char* c = colour_of(f, ser.name);
    // the line, broken where an x is missing
    std::string path;
    for (std::size_t i = 0; i < ser.points.size(); ++i) {
      const PlotPoint& q = ser.points[i];
      const bool joined = i > 0 && ser.points[i - 1].x + 1 == q.x;
      path += (joined ? " L" : " M") + num(px(q.x)) + " " + num(py(q.y_pct));
    }
    if (!path.empty()) {
      s << "<path d=\"" << path.substr(1) << "\" fill=\"none\" stroke=\"" << c
        << "\" stroke-width=\"1.5\"/>\n";
    }
    for (const PlotPoint& q : ser.points) {
      s << "<line x1=\"" << num(px(q.x)) << "\" y1=\"" << num(py(q.low_pct)) << "\" x2=\""
        << num(px(q.x)) << "\" y2=\"" << num(py(q.high_pct)) << "\" stroke=\"" << c
        << "\" stroke-opacity=\"0.6\"/>\n";
      s << "<circle cx=\"" << num(px(q.x)) << "\" cy=\"" << num(py(q.y_pct)) << "\" r=\"2.5\" fill=\""
        << c << "\"><title>" << escape(ser.name) << ": " << num(q.y_pct) << "% [" << num(q.low_pct)
        << ", " << num(q.high_pct) << "]</title></circle>\n";
    }
  }
  s << "</g>\n";
}

}  // namespace

std::string format_svg(const PlotFigure& f) {
  const int cols = std::max(1, f.columns);
  const int rows = static_cast<int>((f.panels.size() + static_cast<std::size_t>(cols) - 1) /
                                    static_cast<std::size_t>(cols));
  const double legend_h = kLegendRow * static_cast<double>((f.legend.size() + 3) / 4);
  const double width = kPanelW * cols, height = kHeader + legend_h + kPanelH * std::max(rows, 1);
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
    << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
    << "\" font-family=\"sans-serif\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << num(width / 2) << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">"
    << escape(f.title) << "</text>\n";
  // legend: four entries a row under the title
  for (std::size_t i = 0; i < f.legend.size(); ++i) {
    const double x = 16 + (width - 32) / 4 * static_cast<double>(i % 4);
    const double y = kHeader + kLegendRow * static_cast<double>(i / 4) + 8;
    s << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + 18) << "\" y2=\""
      << num(y) << "\" stroke=\"" << kColours[i % std::size(kColours)] << "\" stroke-width=\"3\"/>\n";
    s << "<text x=\"" << num(x + 22) << "\" y=\"" << num(y + 4) << "\" font-size=\"11\">"
      << escape(f.legend[i]) << "</text>\n";
  }
  for (std::size_t i = 0; i < f.panels.size(); ++i) {
    const double ox = kPanelW * static_cast<double>(static_cast<int>(i) % cols);
    const double oy = kHeader + legend_h + kPanelH * static_cast<double>(static_cast<int>(i) / cols);
    panel(s, f, f.panels[i], ox, oy);
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace unipoint
