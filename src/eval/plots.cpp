// Plots for `aif report` with cairo: one drawing routine, rendered on an image surface (PNG) and
// an SVG surface.
#include "aif/eval/plots.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "aif/error.hpp"

namespace aif::eval {

namespace {

struct Rgb {
  double r, g, b;
};
// A colour-blind-friendly palette (Okabe-Ito), then greys.
const Rgb kPalette[] = {{0.0, 0.447, 0.698}, {0.835, 0.369, 0.0}, {0.0, 0.620, 0.451},
                        {0.800, 0.475, 0.655}, {0.337, 0.706, 0.914}, {0.902, 0.624, 0.0},
                        {0.941, 0.894, 0.259}, {0.0, 0.0, 0.0},      {0.5, 0.5, 0.5}};

// About `target` round tick values covering [lo, hi].
std::vector<double> ticks(double lo, double hi, int target = 6) {
  std::vector<double> out;
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    out.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return out;
}

std::string tick_text(double v, double step) {
  char buf[32];
  const int digits = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", std::min(digits, 4), v);
  return buf;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double ax, double ay) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - ax * e.width - e.x_bearing, y + ay * e.height - (e.height + e.y_bearing));
  cairo_show_text(cr, s.c_str());
}

void draw(cairo_t* cr, const PlotSpec& spec, const std::vector<PlotSeries>& series) {
  const double W = spec.width, H = spec.height;
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  const double left = 72, right = W - 230, top = 44, bottom = H - 56;
  auto px = [&](double x) { return left + (x - spec.x_min) / (spec.x_max - spec.x_min) * (right - left); };
  auto py = [&](double y) { return bottom - (y - spec.y_min) / (spec.y_max - spec.y_min) * (bottom - top); };

  // Title.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 16);
  text(cr, 0.5 * (left + right), 24, spec.title, 0.5, 0.5);

  // Grid, ticks and labels.
  cairo_set_font_size(cr, 12);
  cairo_set_line_width(cr, 1.0);
  const auto xt = ticks(spec.x_min, spec.x_max), yt = ticks(spec.y_min, spec.y_max);
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.0, ys = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double t : xt) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, px(t), top);
    cairo_line_to(cr, px(t), bottom);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, px(t), bottom + 14, tick_text(t, xs), 0.5, 0.5);
  }
  for (double t : yt) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, left, py(t));
    cairo_line_to(cr, right, py(t));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, left - 8, py(t), tick_text(t, ys), 1.0, 0.5);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 13);
  text(cr, 0.5 * (left + right), H - 16, spec.x_label, 0.5, 0.5);
  cairo_save(cr);
  cairo_translate(cr, 18, 0.5 * (top + bottom));
  cairo_rotate(cr, -0.5 * M_PI);
  text(cr, 0, 0, spec.y_label, 0.5, 0.5);
  cairo_restore(cr);

  // Series, clipped to the plot area.
  cairo_save(cr);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_clip(cr);
  for (size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    const Rgb c = kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 2.0);
    if (spec.steps) {
      for (size_t i = 0; i < s.y.size() && i + 1 < s.x.size(); ++i) {
        const double y = py(s.y[i]);
        if (i == 0) cairo_move_to(cr, px(s.x[0]), py(spec.y_min));
        cairo_line_to(cr, px(s.x[i]), y);
        cairo_line_to(cr, px(s.x[i + 1]), y);
      }
      if (!s.y.empty()) cairo_line_to(cr, px(s.x[s.y.size()]), py(spec.y_min));
      cairo_stroke(cr);
      continue;
    }
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (i == 0) cairo_move_to(cr, px(s.x[i]), py(s.y[i]));
      else cairo_line_to(cr, px(s.x[i]), py(s.y[i]));
    }
    cairo_stroke(cr);
    cairo_set_line_width(cr, 1.2);
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (i < s.lo.size() && i < s.hi.size()) {
        const double x = px(s.x[i]);
        cairo_move_to(cr, x, py(s.lo[i]));
        cairo_line_to(cr, x, py(s.hi[i]));
        cairo_move_to(cr, x - 4, py(s.lo[i]));
        cairo_line_to(cr, x + 4, py(s.lo[i]));
        cairo_move_to(cr, x - 4, py(s.hi[i]));
        cairo_line_to(cr, x + 4, py(s.hi[i]));
        cairo_stroke(cr);
      }
      cairo_arc(cr, px(s.x[i]), py(s.y[i]), 3.5, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);

  // Legend, right of the plot.
  cairo_set_font_size(cr, 12);
  for (size_t k = 0; k < series.size(); ++k) {
    const Rgb c = kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
    const double y = top + 10 + 20.0 * static_cast<double>(k);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 3.0);
    cairo_move_to(cr, right + 14, y);
    cairo_line_to(cr, right + 36, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    std::string label = series[k].label;
    if (label.size() > 30) label = label.substr(0, 29) + "~";
    text(cr, right + 42, y, label, 0.0, 0.5);
  }
}

void finish(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write");
  }
}

}  // namespace

void write_plot(const std::string& stem, const PlotSpec& spec, const std::vector<PlotSeries>& series) {
  {
    const std::string path = stem + ".png", tmp = path + ".tmp";
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, spec.width, spec.height);
    cairo_t* cr = cairo_create(surface);
    draw(cr, spec, series);
    cairo_destroy(cr);
    const cairo_status_t status = cairo_surface_write_to_png(surface, tmp.c_str());
    cairo_surface_destroy(surface);
    if (status != CAIRO_STATUS_SUCCESS) {
      std::remove(tmp.c_str());
      throw InputError(path + ": cannot write: " + cairo_status_to_string(status));
    }
    finish(tmp, path);
  }
  {
    const std::string path = stem + ".svg", tmp = path + ".tmp";
    cairo_surface_t* surface = cairo_svg_surface_create(tmp.c_str(), spec.width, spec.height);
    cairo_t* cr = cairo_create(surface);
    draw(cr, spec, series);
    cairo_destroy(cr);
    cairo_surface_finish(surface);
    const cairo_status_t status = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    if (status != CAIRO_STATUS_SUCCESS) {
      std::remove(tmp.c_str());
      throw InputError(path + ": cannot write: " + cairo_status_to_string(status));
    }
    finish(tmp, path);
  }
}

}  // namespace aif::eval
