// The top-down figure's legend column (see topdown_legend.hpp).
#include "io/topdown_legend.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "io/topdown_markers.hpp"

namespace aif::topdown {

namespace {

std::string phase_label(size_t k) {
  std::string s = kPhaseNames[k];
  std::replace(s.begin(), s.end(), '_', '-');
  return s;
}

// Words of `text` in lines no wider than `width` in `font` (a word wider than that gets a line
// of its own); at most `max_lines`, the rest joined onto the last.
std::vector<std::string> wrap(const FigureText& t, const std::string& text, const Font& font, double width,
                              int max_lines) {
  std::vector<std::string> lines;
  std::string line, word;
  std::istringstream words(text);
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (line.empty() || t.width(longer, font) <= width || static_cast<int>(lines.size()) + 1 >= max_lines) {
      line = longer;
    } else {
      lines.push_back(line);
      line = word;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// The caption below the legend, wrapped to the legend column, the font shrunk where one line
// (a 20-digit seed, say) would still be wider than the column.
void draw_caption(const Canvas& c, FigureText& text) {
  if (c.f.caption.empty()) return;
  Font font{kCaptionFont, false};
  const std::vector<std::string> lines = wrap(text, c.f.caption, font, kCaptionWidth, kCaptionLines);
  double widest = 0.0;
  for (const std::string& l : lines) widest = std::max(widest, text.width(l, font));
  if (widest > kCaptionWidth) font.size = kCaptionFont * kCaptionWidth / widest;
  double y = c.size.caption_top + kCaptionFont;
  for (const std::string& l : lines) {
    Label label;
    label.text = l;
    label.x = c.size.legend_x;
    label.y = y;
    label.font = font;
    label.colour = ink_rgb();
    text.add(label);
    y += kCaptionLineStep;
  }
}

}  // namespace

void draw_legend(const Canvas& c, FigureText& text) {
  cairo_t* cr = c.cr;
  const double x0 = c.size.legend_x;
  double y = c.size.room_top + 4.0;
  // A section heading in bold; a row: its swatch (drawn by the caller at y), then its words.
  auto heading = [&](const char* s) {
    Label l;
    l.text = s;
    l.x = x0;
    l.y = y + 4.0;
    l.font = kHeadingFont;
    l.colour = ink_rgb();
    text.add(l);
    y += kHeadingStep;
  };
  auto row = [&](const std::string& s) {
    text.add(centred(text, s, x0 + 30, y, Align::kStart, kKeyFont));
    cairo_new_path(cr);
    y += kRowStep;
  };
  heading("path by phase");
  for (size_t k = 0; k < palette::kPhase.size(); ++k) {
    const bool grasp = static_cast<Phase>(k) == Phase::kGrasp;
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    if (grasp) {
      cairo_move_to(cr, x0 + 3, y);
      cairo_line_to(cr, x0 + 19, y);
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_set_line_width(cr, kGraspWidth + 2.5);
      cairo_stroke(cr);
    }
    cairo_move_to(cr, x0 + 3, y);
    cairo_line_to(cr, x0 + 19, y);
    c.rgb(palette::kPhase[k]);
    cairo_set_line_width(cr, grasp ? kGraspWidth : kPathWidth + 0.5);
    cairo_stroke(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    row(phase_label(k));
  }
  y += kGroupGap;
  blocked_marker(c, x0 + 11, y);
  row("blocked step");
  start_marker(c, x0 + 11, y);
  row("start");
  end_marker(c, x0 + 11, y);
  row("end");
  pickup_marker(c, x0 + 11, y);
  row("pickup");
  object_marker(c, x0 + 11, y, 10.0);
  row("object start");
  home_marker(c, x0 + 11, y, 8.0);
  row("home (goal radius)");
  cairo_save(cr);
  obstacle_style(cr);
  cairo_rectangle(cr, x0 + 2, y - 6, 18, 12);
  cairo_stroke(cr);
  cairo_restore(cr);
  row("true obstacle");
  y += kSectionGap;
  // Map key.
  heading("occupancy map");
  const double swatches[kMapRows][3] = {{1, 1, 1}, {0, 0, 0}, {214 / 255.0, 219 / 255.0, 228 / 255.0}};
  const char* names[kMapRows] = {"free (P = 0)", "occupied (P = 1)", "never observed"};
  for (int k = 0; k < kMapRows; ++k) {
    cairo_rectangle(cr, x0 + 4, y - 7, 14, 14);
    cairo_set_source_rgb(cr, swatches[k][0], swatches[k][1], swatches[k][2]);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    row(names[k]);
  }
  if (!c.f.path.object_belief.empty()) {
    y += kSectionGap;
    heading("object belief");
    // The shading from its largest (left) to a tenth of it, as drawn in the room.
    for (int k = 0; k < 14; ++k) {
      const double a = kBeliefOpacity * std::sqrt(1.0 - 0.9 * k / 13.0);
      cairo_rectangle(cr, x0 + 4 + k, y - 7, 1, 14);
      c.rgb(palette::kObjectBelief, a);
      cairo_fill(cr);
    }
    cairo_rectangle(cr, x0 + 4, y - 7, 14, 14);
    cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    row("before first seen");
    detection_marker(c, x0 + 11, y);
    row("first detection");
  }
  draw_caption(c, text);
}

}  // namespace aif::topdown
