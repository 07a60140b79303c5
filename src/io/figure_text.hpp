// The text of the cairo figures (the top-down figure of `aif run`, the plots of `aif report`),
// kept apart from their shapes so that the SVG holds real, editable text.
//
// cairo's SVG surface writes every glyph as a path (a <symbol> per glyph, a <use> per letter):
// the words cannot be edited, searched or restyled in a paper's figure. So a figure draws its
// shapes with cairo and hands its words to a FigureText instead: each label is measured once
// with cairo's toy font API ("sans-serif", DejaVu Sans on Debian; hinted metrics off, so the
// widths are the same on every surface), laid out from those measures, then drawn as glyphs
// onto the PNG (draw) and written as <text> elements into the SVG that cairo made of the shapes
// (insert_into_svg), the same label at the same place in both. Nothing but cairo's own output
// and these elements goes into the SVG, byte for byte the same for the same figure.
#pragma once

#include <cairo.h>

#include <string>
#include <vector>

namespace aif::figure {

struct Rgb {
  double r = 0.1, g = 0.1, b = 0.1;
};

struct Font {
  double size = 12.0;  // px (SVG user units)
  bool bold = false;
};

enum class Align { kStart, kMiddle, kEnd };

struct Label {
  std::string text;
  double x = 0.0, y = 0.0;  // the anchor on the baseline (px): its start, middle or end
  Align align = Align::kStart;
  Font font;
  Rgb colour;
  double angle_deg = 0.0;  // turned about (x, y), clockwise on the page (-90: reads upwards)
  bool halo = false;       // a white outline under the letters, for text over a busy background
};

// A label's box on the page (unrotated labels): x0 < x1, y0 < y1, y down.
struct Box {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  bool overlaps(const Box& o, double gap = 0.0) const {
    return x0 - gap < o.x1 && o.x0 < x1 + gap && y0 - gap < o.y1 && o.y0 < y1 + gap;
  }
};

class FigureText {
 public:
  FigureText();
  ~FigureText();
  FigureText(const FigureText&) = delete;
  FigureText& operator=(const FigureText&) = delete;

  // The advance width of `text` in `font` (px).
  double width(const std::string& text, const Font& font) const;
  // The height of a capital letter above the baseline: a label centred on y has its baseline at
  // y + cap_height / 2.
  double cap_height(const Font& font) const;
  // The box of a label (from its baseline up by the font's ascent, down by its descent).
  Box box(const Label& label) const;

  void add(Label label);
  const std::vector<Label>& labels() const { return labels_; }

  // The labels as glyphs on `cr` (a PNG's image surface).
  void draw(cairo_t* cr) const;
  // The labels as SVG <text> elements, in one <g>.
  std::string svg() const;
  // `svg`, a document cairo's SVG surface wrote, with svg() before its closing </svg>.
  std::string insert_into_svg(const std::string& svg) const;

 private:
  void use_font(cairo_t* cr, const Font& font) const;

  cairo_surface_t* surface_ = nullptr;  // 1 x 1, to measure on
  cairo_t* cr_ = nullptr;
  std::vector<Label> labels_;
};

// The font options every figure uses, on every surface: no hinted metrics, so measured widths
// do not depend on the surface.
void set_figure_font_options(cairo_t* cr);

// `text` escaped for XML character data and attribute values.
std::string xml_escape(const std::string& text);

}  // namespace aif::figure
