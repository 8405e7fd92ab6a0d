#pragma once
// A small SVG line-chart writer for the report's figures: panels with a categorical x axis and
// a 0-100 % y axis, one line per series with its 95% interval as error bars. Output bytes depend
// only on the data (fixed decimals, no timestamps), so a figure is as reproducible as its CSV.

#include <cstddef>
#include <string>
#include <vector>

namespace unipoint {

struct PlotPoint {
  std::size_t x = 0;   // index into the panel's x_labels
  double y_pct = 0.0;  // value, %
  double low_pct = 0.0, high_pct = 0.0;  // interval, %
};

struct PlotSeries {
  std::string name;  // must be in the figure's legend; gives the colour
  std::vector<PlotPoint> points;  // in x order; a gap in x breaks the line
};

struct PlotPanel {
  std::string title;
  std::vector<std::string> x_labels;
  std::vector<PlotSeries> series;
};

struct PlotFigure {
  std::string title;
  std::string x_label;
  std::string y_label = "success (%)";
  std::vector<std::string> legend;  // series names, in colour order
  int columns = 1;                  // panels per row
  std::vector<PlotPanel> panels;
};

// The figure as a standalone SVG document.
std::string format_svg(const PlotFigure& figure);

}  // namespace unipoint
