// The top-down figure's markers and strokes (see topdown_markers.hpp).
#include "io/topdown_markers.hpp"

#include <cmath>

namespace aif::topdown {

namespace {

void diamond(cairo_t* cr, double x, double y, double r) {
  cairo_move_to(cr, x, y - r);
  cairo_line_to(cr, x + r, y);
  cairo_line_to(cr, x, y + r);
  cairo_line_to(cr, x - r, y);
  cairo_close_path(cr);
}

void cross(cairo_t* cr, double x, double y, double r) {
  cairo_move_to(cr, x - r, y - r);
  cairo_line_to(cr, x + r, y + r);
  cairo_move_to(cr, x - r, y + r);
  cairo_line_to(cr, x + r, y - r);
}

// A circle, on a path of its own.
void disc(cairo_t* cr, double x, double y, double r) {
  cairo_new_path(cr);
  cairo_arc(cr, x, y, r, 0, 2 * kPi);
}

// Strokes the current path in ink, `width` pixels wide: the markers' outline.
void ink_outline(const Canvas& c, double width) {
  c.ink();
  cairo_set_line_width(c.cr, width);
  cairo_stroke(c.cr);
}

}  // namespace

// The markers, each drawn the same in the room and in the legend.
void home_marker(const Canvas& c, double x, double y, double r) {
  disc(c.cr, x, y, r);
  c.rgb(kHomeColour, 0.3);
  cairo_fill_preserve(c.cr);
  c.rgb(kHomeColour);
  cairo_set_line_width(c.cr, 2.0);
  cairo_stroke(c.cr);
}
void object_marker(const Canvas& c, double x, double y, double side) {
  cairo_rectangle(c.cr, x - 0.5 * side, y - 0.5 * side, side, side);
  c.rgb(kObjectColour);
  cairo_fill_preserve(c.cr);
  ink_outline(c, 1.5);
}
// Hollow, so the grasp segment under it stays in sight.
void pickup_marker(const Canvas& c, double x, double y) {
  diamond(c.cr, x, y, 8.0);
  ink_outline(c, 2.0);
}
void start_marker(const Canvas& c, double x, double y) {
  disc(c.cr, x, y, 5);
  cairo_set_source_rgb(c.cr, 1, 1, 1);
  cairo_fill_preserve(c.cr);
  ink_outline(c, 2.0);
}
void end_marker(const Canvas& c, double x, double y) {
  disc(c.cr, x, y, 4.5);
  c.ink();
  cairo_fill(c.cr);
}
// The first detection: a triangle in the belief's colour (no other marker is one).
void detection_marker(const Canvas& c, double x, double y) {
  cairo_new_path(c.cr);
  cairo_move_to(c.cr, x, y - 7.0);
  cairo_line_to(c.cr, x + 6.5, y + 4.5);
  cairo_line_to(c.cr, x - 6.5, y + 4.5);
  cairo_close_path(c.cr);
  c.rgb(palette::kObjectBelief);
  cairo_fill_preserve(c.cr);
  ink_outline(c, 1.5);
}
// What the robot saw from there: a dotted line from the detection to the object's start.
void sight_line(const Canvas& c, double x0, double y0, double x1, double y1) {
  static const double dots[] = {1.5, 3.0};
  cairo_save(c.cr);
  cairo_set_dash(c.cr, dots, 2, 0.0);
  cairo_set_line_width(c.cr, 1.5);
  cairo_set_line_cap(c.cr, CAIRO_LINE_CAP_ROUND);
  c.rgb(palette::kObjectBelief);
  cairo_move_to(c.cr, x0, y0);
  cairo_line_to(c.cr, x1, y1);
  cairo_stroke(c.cr);
  cairo_restore(c.cr);
}
void blocked_marker(const Canvas& c, double x, double y) {
  cairo_set_line_width(c.cr, 1.6);
  cairo_set_source_rgb(c.cr, 0.05, 0.05, 0.05);
  cross(c.cr, x, y, 3.5);
  cairo_stroke(c.cr);
}

// One stroke of the path: a white casing under the colour, so crossing and overlapping runs
// stay apart and the colour reads over the map's black cells too.
void path_segment(const Canvas& c, Vec2 a, Vec2 b, Phase phase, double width) {
  cairo_move_to(c.cr, c.px(a.x), c.py(a.y));
  cairo_line_to(c.cr, c.px(b.x), c.py(b.y));
  c.rgb(palette::kPhase[static_cast<size_t>(phase)]);
  cairo_set_line_width(c.cr, width);
  cairo_stroke(c.cr);
}

// A true obstacle's outline: dashed, so it reads apart from the map's black cells and the path.
void obstacle_path(cairo_t* cr, const Canvas& c, const Obstacle& o) {
  const double a = deg_to_rad(o.yaw_deg), ca = std::cos(a), sa = std::sin(a);
  const double hx = 0.5 * o.size[0], hy = 0.5 * o.size[1];
  const double corners[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  for (int k = 0; k < 4; ++k) {
    const double x = o.center[0] + ca * corners[k][0] - sa * corners[k][1];
    const double y = o.center[1] + sa * corners[k][0] + ca * corners[k][1];
    if (k == 0)
      cairo_move_to(cr, c.px(x), c.py(y));
    else
      cairo_line_to(cr, c.px(x), c.py(y));
  }
  cairo_close_path(cr);
}

void obstacle_style(cairo_t* cr) {
  static const double dash[] = {6.0, 3.0};
  cairo_set_dash(cr, dash, 2, 0.0);
  cairo_set_line_width(cr, 1.6);
  cairo_set_source_rgb(cr, kInk, kInk, kInk);
}

}  // namespace aif::topdown
