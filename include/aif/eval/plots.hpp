// Line and step plots drawn with cairo, each written as PNG and SVG (for `aif report`); the
// SVG's words are real <text> (src/io/figure_text.hpp).
#pragma once

#include <string>
#include <vector>

namespace aif::eval {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  std::vector<double> lo, hi;  // error bars, one per point (empty: none); a band with PlotSpec::band
};

struct PlotSpec {
  std::string title, x_label, y_label;
  std::string note;  // one line under the title ("" none): what the reader must know
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  // The y axis runs this fraction of (y_max - y_min) past each end, so a point or an interval
  // at y_max (a success rate of 1.0) is drawn whole inside the frame; ticks stay in the range.
  double y_pad = 0.04;
  double x_pad = 0.0;  // the same along x
  double dodge = 0.0;  // px between the point series at one x (0: drawn on top of one another)
  // A log10 x axis (x_min > 0), ticked at 1, 2 and 5 x 10^k; x_pad is then a fraction of the
  // range in decades.
  bool log_x = false;
  // Step histogram: x holds the n + 1 bin edges and y the n bin values.
  bool steps = false;
  // Lines over many x (a value per step): each series a line without point markers, and its
  // lo / hi a shaded band (the interval of the mean) instead of error bars.
  bool band = false;
  int width = 800, height = 480;  // (px; SVG points)
};

// The tick step for [lo, hi] with about `target` ticks: 1, 2 or 5 x 10^k.
double tick_step(double lo, double hi, int target = 6);
// The ticks in [lo, hi]: whole multiples of tick_step (0.05, 0.10, 0.15, ...).
std::vector<double> plot_ticks(double lo, double hi, int target = 6);

// The ticks of a log axis over [lo, hi] (lo > 0): 1, 2 and 5 x 10^k inside it, ascending; lo
// alone when there is none.
std::vector<double> log_plot_ticks(double lo, double hi);

// Writes `stem`.png and `stem`.svg, each under a temporary name renamed when complete.
// Throws InputError when a file cannot be written.
void write_plot(const std::string& stem, const PlotSpec& spec, const std::vector<PlotSeries>& series);

}  // namespace aif::eval
