// A small line-chart writer for the bench report: series of (x, y) points on linear or
// logarithmic axes, a legend, optional horizontal reference lines; standalone SVG 1.1 text.
#pragma once

#include <string>
#include <vector>

namespace catoptric::bench {

struct ChartSeries {
  std::string name;
  std::vector<double> x, y;         // points in order; non-finite or (log axis) <= 0 are skipped
  std::vector<std::string> labels;  // optional, one per point, drawn beside it
  bool dashed = false;
  std::string colour;  // "" : chart_colour(index of the series)
};

struct ChartLine {  // a horizontal reference line, e.g. the accuracy bar
  double y;
  std::string label;
};

struct Chart {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  int width = 720, height = 440;
  std::vector<ChartSeries> series;
  std::vector<ChartLine> lines;
};

// The chart as an SVG document. Empty charts (no drawable point) get a "no data" note.
std::string svg_chart(const Chart& chart);

// The colour given to series number i (a fixed palette, so a method keeps its colour).
const char* chart_colour(size_t i);

}  // namespace catoptric::bench
