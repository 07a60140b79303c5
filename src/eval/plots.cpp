// Plots for `aif report` with cairo: one drawing routine for the shapes, rendered on an image
// surface (PNG) and an SVG surface; the words through io/figure_text (glyphs in the PNG, real
// <text> in the SVG, at the same places).
#include "aif/eval/plots.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "aif/error.hpp"
#include "aif/outputs.hpp"
#include "io/figure_text.hpp"

namespace aif::eval {

namespace {

using figure::Align;
using figure::FigureText;
using figure::Font;
using figure::Label;

struct Rgb {
  double r, g, b;
};
// A colour-blind-friendly palette (Okabe-Ito), then greys.
const Rgb kPalette[] = {{0.0, 0.447, 0.698}, {0.835, 0.369, 0.0}, {0.0, 0.620, 0.451},
                        {0.800, 0.475, 0.655}, {0.337, 0.706, 0.914}, {0.902, 0.624, 0.0},
                        {0.941, 0.894, 0.259}, {0.0, 0.0, 0.0},      {0.5, 0.5, 0.5}};

const Font kTitleFont{16.0, false};
const Font kNoteFont{12.0, false};
const Font kTickFont{12.0, false};
const Font kAxisFont{13.0, false};
const Font kLegendFont{12.0, false};
constexpr double kLegendWidth = 200.0;  // the legend's text, right of the plot

}  // namespace

double tick_step(double lo, double hi, int target) {
  if (!(hi > lo)) return 1.0;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw * (1.0 - 1e-9)) return m * mag;
  return 10.0 * mag;
}

std::vector<double> plot_ticks(double lo, double hi, int target) {
  std::vector<double> out;
  if (!(hi > lo)) return {lo};
  const double step = tick_step(lo, hi, target);
  // Whole multiples of the step: 0.05, 0.10, ... exactly as printed, not 0.15000000000000002.
  for (long long k = static_cast<long long>(std::ceil(lo / step - 1e-9));; ++k) {
    const double t = static_cast<double>(k) * step;
    if (t > hi + 1e-9 * step) break;
    out.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return out;
}

std::vector<double> log_plot_ticks(double lo, double hi) {
  std::vector<double> out;
  if (!(lo > 0.0) || !(hi >= lo)) return {lo};
  for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi))); ++e)
    for (const double m : {1.0, 2.0, 5.0}) {
      // pow(10, e) is the double nearest 10^e, so 0.02 and 200 print as themselves.
      const double t = m * std::pow(10.0, e);
      if (t >= lo * (1.0 - 1e-12) && t <= hi * (1.0 + 1e-12)) out.push_back(t);
    }
  if (out.empty()) out.push_back(lo);
  return out;
}

namespace {

std::string tick_text(double v, double step) {
  char buf[32];
  const int digits = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", std::min(digits, 4), v);
  return buf;
}

Label text_at(const FigureText& t, const std::string& s, double x, double y_middle, Align align, const Font& font,
              figure::Rgb colour = {0.0, 0.0, 0.0}) {
  Label l;
  l.text = s;
  l.x = x;
  l.y = y_middle + 0.5 * t.cap_height(font);
  l.align = align;
  l.font = font;
  l.colour = colour;
  return l;
}

// `label` cut to `width` at `font` ("..." at the end) when it is wider.
std::string fit(const FigureText& t, const std::string& label, const Font& font, double width) {
  if (t.width(label, font) <= width) return label;
  std::string s = label;
  while (!s.empty() && t.width(s + "...", font) > width) s.pop_back();
  return s + "...";
}

void draw(cairo_t* cr, const PlotSpec& spec, const std::vector<PlotSeries>& series, FigureText& text) {
  const double W = spec.width, H = spec.height;
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  const double left = 72, right = W - kLegendWidth - 40, top = spec.note.empty() ? 44 : 62, bottom = H - 56;
  // The axes run a little past the data's range (x_pad, y_pad of it at each end), so a point,
  // an interval or a histogram's edge at the range's end (a success rate of 1.0, SPL 1.0) sits
  // inside the frame, not on it.
  const double y_span = spec.y_max - spec.y_min;
  const double y0 = spec.y_min - spec.y_pad * y_span, y1 = spec.y_max + spec.y_pad * y_span;
  const auto x_axis = [&](double x) { return spec.log_x ? std::log10(x) : x; };
  const double x_span = x_axis(spec.x_max) - x_axis(spec.x_min);
  const double x0 = x_axis(spec.x_min) - spec.x_pad * x_span, x1 = x_axis(spec.x_max) + spec.x_pad * x_span;
  const auto px = [&](double x) { return left + (x_axis(x) - x0) / (x1 - x0) * (right - left); };
  const auto py = [&](double y) { return bottom - (y - y0) / (y1 - y0) * (bottom - top); };

  text.add(text_at(text, spec.title, 0.5 * (left + right), 22, Align::kMiddle, kTitleFont));
  if (!spec.note.empty())
    text.add(text_at(text, spec.note, 0.5 * (left + right), 42, Align::kMiddle, kNoteFont, {0.3, 0.3, 0.3}));

  // Grid, ticks and labels: ticks at whole multiples of 1, 2 or 5 x 10^k inside the data range.
  cairo_set_line_width(cr, 1.0);
  const auto xt = spec.log_x ? log_plot_ticks(spec.x_min, spec.x_max) : plot_ticks(spec.x_min, spec.x_max);
  const auto yt = plot_ticks(spec.y_min, spec.y_max);
  const double ys = tick_step(spec.y_min, spec.y_max);
  for (const double t : xt) {
    // A log axis's tick prints with the decimals of its own decade (0.02, 0.5, 10, 200).
    const double xs = spec.log_x ? std::pow(10.0, std::floor(std::log10(t) + 1e-9)) : tick_step(spec.x_min, spec.x_max);
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, px(t), top);
    cairo_line_to(cr, px(t), bottom);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, px(t), bottom);
    cairo_line_to(cr, px(t), bottom + 5);
    cairo_stroke(cr);
    text.add(text_at(text, tick_text(t, xs), px(t), bottom + 16, Align::kMiddle, kTickFont));
  }
  for (const double t : yt) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, left, py(t));
    cairo_line_to(cr, right, py(t));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, left, py(t));
    cairo_line_to(cr, left - 5, py(t));
    cairo_stroke(cr);
    text.add(text_at(text, tick_text(t, ys), left - 9, py(t), Align::kEnd, kTickFont));
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);
  text.add(text_at(text, spec.x_label, 0.5 * (left + right), H - 18, Align::kMiddle, kAxisFont));
  Label yl = text_at(text, spec.y_label, 0, 0, Align::kMiddle, kAxisFont);
  yl.x = 22;
  yl.y = 0.5 * (top + bottom);
  yl.angle_deg = -90.0;
  text.add(yl);

  // Series, clipped to the frame. Point series are drawn side by side, `dodge` px apart, so
  // intervals at the same x stay apart.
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
    if (spec.band) {
      if (s.lo.size() == s.x.size() && s.hi.size() == s.x.size() && !s.x.empty()) {
        for (size_t i = 0; i < s.x.size(); ++i) cairo_line_to(cr, px(s.x[i]), py(s.hi[i]));
        for (size_t i = s.x.size(); i-- > 0;) cairo_line_to(cr, px(s.x[i]), py(s.lo[i]));
        cairo_close_path(cr);
        cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.2);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
      }
      for (size_t i = 0; i < s.x.size(); ++i) cairo_line_to(cr, px(s.x[i]), py(s.y[i]));
      cairo_stroke(cr);
      continue;
    }
    const double shift = spec.dodge * (static_cast<double>(k) - 0.5 * static_cast<double>(series.size() - 1));
    const auto sx = [&](double x) { return px(x) + shift; };
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (i == 0) cairo_move_to(cr, sx(s.x[i]), py(s.y[i]));
      else cairo_line_to(cr, sx(s.x[i]), py(s.y[i]));
    }
    cairo_stroke(cr);
    cairo_set_line_width(cr, 1.2);
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (i < s.lo.size() && i < s.hi.size()) {
        const double x = sx(s.x[i]);
        cairo_move_to(cr, x, py(s.lo[i]));
        cairo_line_to(cr, x, py(s.hi[i]));
        cairo_move_to(cr, x - 4, py(s.lo[i]));
        cairo_line_to(cr, x + 4, py(s.lo[i]));
        cairo_move_to(cr, x - 4, py(s.hi[i]));
        cairo_line_to(cr, x + 4, py(s.hi[i]));
        cairo_stroke(cr);
      }
      cairo_arc(cr, sx(s.x[i]), py(s.y[i]), 3.5, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);

  // Legend, right of the plot.
  for (size_t k = 0; k < series.size(); ++k) {
    const Rgb c = kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
    const double y = top + 10 + 20.0 * static_cast<double>(k);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 3.0);
    cairo_move_to(cr, right + 14, y);
    cairo_line_to(cr, right + 36, y);
    cairo_stroke(cr);
    if (!spec.steps && !spec.band) {
      cairo_arc(cr, right + 25, y, 3.5, 0, 2 * M_PI);
      cairo_fill(cr);
    }
    text.add(text_at(text, fit(text, series[k].label, kLegendFont, W - right - 42 - 6), right + 42, y, Align::kStart,
                     kLegendFont));
  }
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Through a temporary file renamed when complete.
void put(const std::string& path, const std::string& bytes) {
  AtomicFile f(path);
  f.write(bytes);
  f.commit();
}

}  // namespace

void write_plot(const std::string& stem, const PlotSpec& spec, const std::vector<PlotSeries>& series) {
  {
    const std::string path = stem + ".png";
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, spec.width, spec.height);
    cairo_t* cr = cairo_create(surface);
    FigureText text;
    draw(cr, spec, series, text);
    text.draw(cr);
    cairo_destroy(cr);
    std::string bytes;
    const cairo_status_t status = cairo_surface_write_to_png_stream(surface, append, &bytes);
    cairo_surface_destroy(surface);
    if (status != CAIRO_STATUS_SUCCESS) throw InputError(path + ": cannot write: " + cairo_status_to_string(status));
    put(path, bytes);
  }
  {
    const std::string path = stem + ".svg";
    std::string bytes;
    cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append, &bytes, spec.width, spec.height);
    cairo_t* cr = cairo_create(surface);
    FigureText text;
    draw(cr, spec, series, text);  // the shapes; the words are written as <text> below
    cairo_destroy(cr);
    cairo_surface_finish(surface);
    const cairo_status_t status = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    if (status != CAIRO_STATUS_SUCCESS) throw InputError(path + ": cannot write: " + cairo_status_to_string(status));
    put(path, text.insert_into_svg(bytes));
  }
}

}  // namespace aif::eval
