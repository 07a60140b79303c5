#include "io/figure_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace aif::figure {

namespace {

constexpr const char* kFamily = "sans-serif";  // cairo's toy font: DejaVu Sans on Debian
// The SVG names the font the PNG was drawn with first, then one of the same widths, then the
// generic family.
constexpr const char* kSvgFamily = "DejaVu Sans, Verdana, sans-serif";

// A coordinate as SVG text: at most two decimals, no trailing zeros ("12", "12.5", "-3.25").
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", std::abs(v) < 0.005 ? 0.0 : v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string hex(const Rgb& c) {
  const auto byte = [](double x) { return static_cast<int>(std::lround(255.0 * std::clamp(x, 0.0, 1.0))); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

}  // namespace

void set_figure_font_options(cairo_t* cr) {
  cairo_font_options_t* o = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(cr, o);
  cairo_font_options_destroy(o);
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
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

FigureText::FigureText() {
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
  cr_ = cairo_create(surface_);
  set_figure_font_options(cr_);
}

FigureText::~FigureText() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void FigureText::use_font(cairo_t* cr, const Font& font) const {
  cairo_select_font_face(cr, kFamily, CAIRO_FONT_SLANT_NORMAL,
                         font.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font.size);
}

double FigureText::width(const std::string& text, const Font& font) const {
  use_font(cr_, font);
  cairo_text_extents_t e;
  cairo_text_extents(cr_, text.c_str(), &e);
  return e.x_advance;
}

double FigureText::cap_height(const Font& font) const {
  use_font(cr_, font);
  cairo_text_extents_t e;
  cairo_text_extents(cr_, "H", &e);
  return -e.y_bearing;
}

Box FigureText::box(const Label& l) const {
  use_font(cr_, l.font);
  cairo_font_extents_t fe;
  cairo_font_extents(cr_, &fe);
  const double w = width(l.text, l.font);
  const double x0 = l.align == Align::kStart ? l.x : l.align == Align::kMiddle ? l.x - 0.5 * w : l.x - w;
  // The ascent of the font's tallest glyphs is more than letters need: the cap height and a
  // little, so a box hugs the words it holds.
  const double up = 1.15 * cap_height(l.font);
  return Box{x0, l.y - up, x0 + w, l.y + 0.6 * fe.descent};
}

void FigureText::add(Label label) { labels_.push_back(std::move(label)); }

void FigureText::draw(cairo_t* cr) const {
  cairo_save(cr);
  set_figure_font_options(cr);
  for (const Label& l : labels_) {
    use_font(cr, l.font);
    const double w = width(l.text, l.font);
    const double dx = l.align == Align::kStart ? 0.0 : l.align == Align::kMiddle ? -0.5 * w : -w;
    cairo_save(cr);
    cairo_translate(cr, l.x, l.y);
    if (l.angle_deg != 0.0) cairo_rotate(cr, l.angle_deg * M_PI / 180.0);
    cairo_new_path(cr);
    cairo_move_to(cr, dx, 0.0);
    cairo_text_path(cr, l.text.c_str());
    if (l.halo) {
      cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
      cairo_set_line_width(cr, 3.0);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      cairo_stroke_preserve(cr);
    }
    cairo_set_source_rgb(cr, l.colour.r, l.colour.g, l.colour.b);
    cairo_fill(cr);
    cairo_restore(cr);
  }
  cairo_restore(cr);
}

std::string FigureText::svg() const {
  std::string out = "<g id=\"text\" font-family=\"" + std::string(kSvgFamily) + "\">\n";
  for (const Label& l : labels_) {
    out += "<text x=\"" + num(l.x) + "\" y=\"" + num(l.y) + "\" font-size=\"" + num(l.font.size) + "\"";
    if (l.font.bold) out += " font-weight=\"bold\"";
    if (l.align != Align::kStart) out += l.align == Align::kMiddle ? " text-anchor=\"middle\"" : " text-anchor=\"end\"";
    out += " fill=\"" + hex(l.colour) + "\"";
    if (l.halo)
      out += " stroke=\"#ffffff\" stroke-opacity=\"0.85\" stroke-width=\"3\" stroke-linejoin=\"round\""
             " paint-order=\"stroke\"";
    if (l.angle_deg != 0.0) out += " transform=\"rotate(" + num(l.angle_deg) + " " + num(l.x) + " " + num(l.y) + ")\"";
    out += '>';
    out += xml_escape(l.text);
    out += "</text>\n";
  }
  out += "</g>\n";
  return out;
}

std::string FigureText::insert_into_svg(const std::string& svg_doc) const {
  const size_t end = svg_doc.rfind("</svg>");
  if (end == std::string::npos) throw std::runtime_error("cairo wrote an SVG without </svg>");
  return svg_doc.substr(0, end) + svg() + svg_doc.substr(end);
}

}  // namespace aif::figure
