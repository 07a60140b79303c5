// Line and step plots drawn with cairo, each written as PNG and SVG (for `aif report`).
#pragma once

#include <string>
#include <vector>

namespace aif::eval {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  std::vector<double> lo, hi;  // error bars, one per point (empty: none)
};

struct PlotSpec {
  std::string title, x_label, y_label;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  // Step histogram: x holds the n + 1 bin edges and y the n bin values.
  bool steps = false;
  int width = 800, height = 480;  // (px; SVG points)
};

// Writes `stem`.png and `stem`.svg, each under a temporary name renamed when complete.
// Throws InputError when a file cannot be written.
void write_plot(const std::string& stem, const PlotSpec& spec, const std::vector<PlotSeries>& series);

}  // namespace aif::eval
