#include "aif/topdown.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "aif/outputs.hpp"
#include "aif/palette.hpp"
#include "io/figure_text.hpp"

namespace aif {

namespace palette = render::palette;

void TopdownPath::add(const StepRecord& r) {
  TopdownPoint p;
  p.position = {r.state.x, r.state.y};
  p.phase = r.phase;
  p.blocked = r.blocked;
  // The first step that starts holding the object: the robot is where it captured it.
  if (!pickup && r.has_object) pickup = p.position;
  points.push_back(p);
}

void TopdownPath::add(const StepRecord& r, const Episode& episode) {
  add(r);
  const EpisodeState& s = episode.state();
  if (!s.search) return;
  const int seen = s.summary.detection_step;
  if (seen < 0) {
    object_belief = s.search->belief.probability;  // the same size each step: copied in place
  } else if (seen == r.step && !detection) {
    detection = Vec2{r.state.x, r.state.y};  // the detector looks from the step's start
    // Seen in the first step: the belief before it was the prior.
    if (object_belief.empty())
      object_belief = s.search->belief.prior.empty()
                          ? make_object_belief(s.search->belief.grid).probability
                          : s.search->belief.prior;
  }
}

void TopdownPath::finish(const Episode& episode) {
  end = Vec2{episode.plant_state().x, episode.plant_state().y};
  if (!pickup && episode.has_object()) pickup = end;
}

namespace {

using figure::Align;
using figure::Box;
using figure::FigureText;
using figure::Font;
using figure::Label;

constexpr double kPixelsPerMetre = 120.0;  // for rooms up to kMaxRoomPixels / 120 m (16.7 m)
// The room's longest side in pixels at most: a 300 m room at 120 px/m would pass cairo's
// 32767 px limit and allocate hundreds of MB; a smaller scale keeps the figure readable.
constexpr double kMaxRoomPixels = 2000.0;
// Around the room: the y axis (tick labels and "y (m)") on the left, the x axis below.
constexpr double kRoomLeft = 60.0;
constexpr double kRoomTop = 16.0;
constexpr double kBelowRoom = 52.0;
constexpr double kTickLength = 5.0;
constexpr double kLegendGap = 28.0;    // room edge to legend column
constexpr double kLegendWidth = 176.0; // the column, with the right margin
constexpr double kRightMargin = 8.0;

// The legend's layout (px): draw_legend steps through these, and topdown_size reserves their
// sum, so a short room still has a figure tall enough for the whole key and the caption.
constexpr double kHeadingStep = 22.0; // a bold section heading
constexpr double kRowStep = 21.0;     // one key row
constexpr double kGroupGap = 6.0;     // phases | markers
constexpr double kSectionGap = 8.0;   // path key | map key
constexpr int kMarkerRows = 7;        // blocked, start, end, pickup, object, home, obstacle
constexpr int kMapRows = 3;           // free, occupied, never observed
constexpr double kLegendHeight = 4.0 + kHeadingStep + kPhaseCount * kRowStep + kGroupGap +
                                 kMarkerRows * kRowStep + kSectionGap + kHeadingStep + kMapRows * kRowStep;
// The object search's key below the map's: the belief's shading and the first detection.
constexpr int kSearchRows = 2;
constexpr double kSearchLegendHeight = kSectionGap + kHeadingStep + kSearchRows * kRowStep;
// The belief's shading: this opacity where it is largest, falling with the square root of the
// probability relative to that (cells seen once without a detection, at the miss probability
// 0.1, still show at a third of it; cells seen often fade out).
constexpr double kBeliefOpacity = 0.7;
// The caption below the legend: up to kCaptionLines lines, wrapped to the column's width.
constexpr double kCaptionGap = 14.0;
constexpr double kCaptionFont = 12.0;
constexpr double kCaptionLineStep = 15.0;
constexpr int kCaptionLines = 3;
constexpr double kCaptionWidth = kLegendWidth - kRightMargin;

const Font kTickFont{12.0, false};
const Font kAxisFont{13.0, false};
const Font kHeadingFont{14.0, true};
const Font kKeyFont{13.0, false};
const Font kMarkerFont{13.0, true};

// The figure's own colours beside the phases' (palette::kPhase, Okabe-Ito): the markers take
// the two Okabe-Ito colours the phases leave (sky blue, yellow) and black, so no marker shares
// a hue with a phase.
constexpr palette::Rgb kHomeColour{0.337f, 0.706f, 0.914f};   // sky blue
constexpr palette::Rgb kObjectColour{0.941f, 0.894f, 0.259f}; // yellow
constexpr double kInk = 0.1;                                   // text and marker outlines
constexpr double kGraspWidth = 5.0;                            // the grasp segment, over the rest
constexpr double kPathWidth = 3.0;

// The axes' (and the grid's) step: the smallest of 0.1, 0.2, 0.5, 1, 2, 5, 10, ... m that is at
// least 80 px long, so the ticks are neither crowded nor sparse at any scale.
double tick_step_metres(double pixels_per_metre) {
  for (double decade = 0.1;; decade *= 10.0)
    for (const double m : {1.0, 2.0, 5.0})
      if (m * decade * pixels_per_metre >= 80.0 || decade > 1e6) return m * decade;
}

std::string tick_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-9 ? 0.0 : v);
  return buf;
}

std::string phase_label(size_t k) {
  std::string s = kPhaseNames[k];
  std::replace(s.begin(), s.end(), '_', '-');
  return s;
}

struct Canvas {
  cairo_t* cr;
  const TopdownFigure& f;
  TopdownSize size;

  // Room metres -> figure pixels (y up in the room, down in the image).
  double px(double x) const { return size.room_left + x * size.pixels_per_metre; }
  double py(double y) const { return size.room_top + (f.scene.height - y) * size.pixels_per_metre; }
  double room_right() const { return px(f.scene.width); }
  double room_bottom() const { return py(0.0); }
  void rgb(const palette::Rgb& c, double a = 1.0) const { cairo_set_source_rgba(cr, c[0], c[1], c[2], a); }
  void ink() const { cairo_set_source_rgb(cr, kInk, kInk, kInk); }
};

figure::Rgb ink_rgb() { return {kInk, kInk, kInk}; }

// A label whose middle (vertically) is at y.
Label centred(const FigureText& t, std::string text, double x, double y, Align align, Font font) {
  Label l;
  l.text = std::move(text);
  l.x = x;
  l.y = y + 0.5 * t.cap_height(font);
  l.align = align;
  l.font = font;
  l.colour = ink_rgb();
  return l;
}

// Paints img, one pixel per cell of g (row 0 at the bottom), over the room and frees it.
void paint_grid_image(const Canvas& c, cairo_surface_t* img, const GridGeometry& g) {
  cairo_surface_mark_dirty(img);
  cairo_save(c.cr);
  cairo_translate(c.cr, c.px(0), c.py(c.f.scene.height));
  cairo_scale(c.cr, c.f.scene.width * c.size.pixels_per_metre / g.nx,
              c.f.scene.height * c.size.pixels_per_metre / g.ny);
  cairo_set_source_surface(c.cr, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(c.cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(c.cr, 0, 0, g.nx, g.ny);
  cairo_fill(c.cr);
  cairo_restore(c.cr);
  cairo_surface_destroy(img);
}

void draw_map(const Canvas& c) {
  const Belief& b = c.f.belief;
  const GridGeometry& g = b.grid;
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, g.nx, g.ny);
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const auto k = static_cast<size_t>(g.index(i, j));
      // Never observed (uncertainty still 1): pale blue-grey; else white = free, black = occupied.
      uint32_t r, gg, bl;
      if (b.uncertainty[k] >= 1.0) {
        r = 214, gg = 219, bl = 228;
      } else {
        const auto v = static_cast<uint32_t>(std::lround(255.0 * (1.0 - b.occupancy[k])));
        r = gg = bl = v;
      }
      auto* px = reinterpret_cast<uint32_t*>(data + static_cast<size_t>(g.ny - 1 - j) * static_cast<size_t>(stride)) + i;
      *px = (r << 16) | (gg << 8) | bl;
    }
  paint_grid_image(c, img, g);
}

// The object search's belief (TopdownPath::object_belief) over the map, in kObjectBelief.
void draw_object_belief(const Canvas& c) {
  const std::vector<double>& p = c.f.path.object_belief;
  const GridGeometry& g = c.f.belief.grid;
  if (p.size() != static_cast<size_t>(g.size())) return;
  const double peak = *std::max_element(p.begin(), p.end());
  if (!(peak > 0.0)) return;
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, g.nx, g.ny);
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  const palette::Rgb& colour = palette::kObjectBelief;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double a = kBeliefOpacity * std::sqrt(std::max(0.0, p[static_cast<size_t>(g.index(i, j))]) / peak);
      // ARGB32 is premultiplied by alpha.
      const auto channel = [&](double v) { return static_cast<uint32_t>(std::lround(255.0 * v * a)); };
      auto* px = reinterpret_cast<uint32_t*>(data + static_cast<size_t>(g.ny - 1 - j) * static_cast<size_t>(stride)) + i;
      *px = (static_cast<uint32_t>(std::lround(255.0 * a)) << 24) | (channel(colour[0]) << 16) |
            (channel(colour[1]) << 8) | channel(colour[2]);
    }
  paint_grid_image(c, img, g);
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

// The grid, the true obstacles, the room's walls as the axes' frame, the ticks (outwards) and
// their labels in metres, and the axis titles.
void draw_room_and_axes(const Canvas& c, FigureText& text) {
  cairo_t* cr = c.cr;
  const double step = tick_step_metres(c.size.pixels_per_metre);
  const double W = c.f.scene.width, H = c.f.scene.height;
  const auto ticks = [&](double length) {
    std::vector<double> out;
    for (int k = 0;; ++k) {
      const double v = k * step;
      if (v > length + 1e-9 * step) break;
      out.push_back(v);
    }
    return out;
  };
  cairo_set_line_width(cr, 1.0);
  cairo_set_source_rgba(cr, 0.35, 0.45, 0.6, 0.25);
  for (const double x : ticks(W)) {
    if (x <= 0.0 || x >= W) continue;
    cairo_move_to(cr, c.px(x), c.py(0));
    cairo_line_to(cr, c.px(x), c.py(H));
  }
  for (const double y : ticks(H)) {
    if (y <= 0.0 || y >= H) continue;
    cairo_move_to(cr, c.px(0), c.py(y));
    cairo_line_to(cr, c.px(W), c.py(y));
  }
  cairo_stroke(cr);
  cairo_save(cr);
  obstacle_style(cr);
  for (const Obstacle& o : c.f.scene.obstacles) {
    obstacle_path(cr, c, o);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  cairo_set_line_width(cr, 2.5);
  c.ink();
  cairo_rectangle(cr, c.px(0), c.py(H), W * c.size.pixels_per_metre, H * c.size.pixels_per_metre);
  cairo_stroke(cr);
  cairo_set_line_width(cr, 1.2);
  for (const double x : ticks(W)) {
    cairo_move_to(cr, c.px(x), c.room_bottom() + 1.25);
    cairo_line_to(cr, c.px(x), c.room_bottom() + 1.25 + kTickLength);
    Label l;
    l.text = tick_text(x);
    l.x = c.px(x);
    l.y = c.room_bottom() + kTickLength + 5.0 + text.cap_height(kTickFont);
    l.align = Align::kMiddle;
    l.font = kTickFont;
    l.colour = ink_rgb();
    text.add(l);
  }
  for (const double y : ticks(H)) {
    cairo_move_to(cr, c.px(0) - 1.25, c.py(y));
    cairo_line_to(cr, c.px(0) - 1.25 - kTickLength, c.py(y));
    text.add(centred(text, tick_text(y), c.px(0) - kTickLength - 6.0, c.py(y), Align::kEnd, kTickFont));
  }
  cairo_stroke(cr);
  Label xl;
  xl.text = "x (m)";
  xl.x = 0.5 * (c.px(0) + c.room_right());
  xl.y = c.room_bottom() + kBelowRoom - 10.0;
  xl.align = Align::kMiddle;
  xl.font = kAxisFont;
  xl.colour = ink_rgb();
  text.add(xl);
  Label yl = xl;
  yl.text = "y (m)";
  yl.x = c.size.room_left - 42.0;
  yl.y = 0.5 * (c.py(H) + c.room_bottom());
  yl.angle_deg = -90.0;
  text.add(yl);
}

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

// Places the markers' names (home, object, pickup), each at one of 16 spots around its marker
// (8 directions, near and a little farther), all three chosen together: the placement that
// overlaps least, first the room's walls, then the other names and the markers, then the home
// disc, then the path points under the names; near spots and the right-hand side win ties.
class LabelPlacer {
 public:
  LabelPlacer(const Canvas& c, FigureText& text) : cr_(c.cr), text_(text) {
    room_ = Box{c.px(0) + 3, c.py(c.f.scene.height) + 3, c.room_right() - 3, c.room_bottom() - 3};
    for (const TopdownPoint& p : c.f.path.points) path_.push_back({c.px(p.position.x), c.py(p.position.y)});
  }
  // Markers no name may cover; `soft`: a name may, at a cost (home's disc, under which the
  // object may lie).
  void block(double x, double y, double r, bool soft = false) {
    (soft ? soft_ : hard_).push_back(Box{x - r, y - r, x + r, y + r});
  }
  void add(const std::string& name, double x, double y, double r) { names_.push_back({name, x, y, r}); }

  void place() {
    std::vector<std::vector<std::pair<Label, double>>> options;  // per name: spots and their costs
    for (const Name& n : names_) options.push_back(spots(n));
    std::vector<size_t> pick(names_.size(), 0), best = pick;
    double best_cost = 1e300;
    // At most 16^3 = 4096 placements.
    for (;;) {
      double cost = 0.0;
      for (size_t i = 0; i < pick.size(); ++i) {
        cost += options[i][pick[i]].second;
        for (size_t j = 0; j < i; ++j)
          if (text_.box(options[i][pick[i]].first).overlaps(text_.box(options[j][pick[j]].first), 2.0)) cost += 1e4;
      }
      if (cost < best_cost) best_cost = cost, best = pick;
      size_t i = 0;
      while (i < pick.size() && ++pick[i] == options[i].size()) pick[i++] = 0;
      if (i == pick.size()) break;
    }
    for (size_t i = 0; i < best.size(); ++i) {
      const Label& l = options[i][best[i]].first;
      // A name at a far spot gets a thin leader from its marker, so it is not read as the
      // name of a nearer one.
      if (best[i] >= 8) leader(names_[i], text_.box(l));
      text_.add(l);
    }
  }

 private:
  struct Name {
    std::string text;
    double x, y, r;
  };

  // From the marker's edge to 2 px short of the box's nearest point.
  void leader(const Name& n, const Box& b) const {
    const double tx = std::clamp(n.x, b.x0, b.x1), ty = std::clamp(n.y, b.y0, b.y1);
    const double dx = tx - n.x, dy = ty - n.y, d = std::hypot(dx, dy);
    if (d < n.r + 4.0) return;
    cairo_move_to(cr_, n.x + dx / d * (n.r + 1.0), n.y + dy / d * (n.r + 1.0));
    cairo_line_to(cr_, tx - dx / d * 2.0, ty - dy / d * 2.0);
    cairo_set_source_rgb(cr_, kInk, kInk, kInk);
    cairo_set_line_width(cr_, 0.9);
    cairo_stroke(cr_);
  }

  std::vector<std::pair<Label, double>> spots(const Name& n) const {
    static constexpr double kDirections[8][2] = {{1, 0},  {0, 1},   {-1, 0}, {0, -1},
                                                 {1, -1}, {-1, -1}, {1, 1},  {-1, 1}};
    std::vector<std::pair<Label, double>> out;
    for (const double extra : {4.0, 14.0})
      for (int k = 0; k < 8; ++k) {
        const double dx = kDirections[k][0], dy = kDirections[k][1];
        const double gap = n.r + extra, diag = dx != 0 && dy != 0 ? 0.7071 : 1.0;
        Label l = centred(text_, n.text, n.x + dx * gap * diag, n.y + dy * gap * diag,
                          dx > 0 ? Align::kStart : dx < 0 ? Align::kEnd : Align::kMiddle, kMarkerFont);
        // Above or below: the whole box clears the spot.
        const Box b0 = text_.box(l);
        if (dy != 0) l.y += dy * 0.5 * (b0.y1 - b0.y0);
        l.halo = true;
        const Box b = text_.box(l);
        double cost = k * 0.01 + (extra > 5.0 ? 0.5 : 0.0);
        if (b.x0 < room_.x0 || b.y0 < room_.y0 || b.x1 > room_.x1 || b.y1 > room_.y1) cost += 1e6;
        for (const Box& m : hard_)
          if (b.overlaps(m, 1.0)) cost += 1e4;
        for (const Box& m : soft_)
          if (b.overlaps(m)) cost += 20.0;
        for (const auto& [px, py] : path_)
          if (px > b.x0 - 2 && px < b.x1 + 2 && py > b.y0 - 2 && py < b.y1 + 2) cost += 1.0;
        out.emplace_back(l, cost);
      }
    return out;
  }

  cairo_t* cr_;
  FigureText& text_;
  Box room_;
  std::vector<Box> hard_, soft_;
  std::vector<Name> names_;
  std::vector<std::pair<double, double>> path_;
};

void draw_task(const Canvas& c, FigureText& text) {
  cairo_t* cr = c.cr;
  const double ppm = c.size.pixels_per_metre;
  LabelPlacer labels(c, text);
  // Home: the goal radius.
  const double hr = c.f.config.task.goal_radius * ppm;
  const double hx = c.px(c.f.home.x), hy = c.py(c.f.home.y);
  home_marker(c, hx, hy, hr);
  // The path, coloured by phase; the grasp segments again at the end, wider and on top of the
  // markers (the grasp is a few centimetres, at the object).
  const auto& pts = c.f.path.points;
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const auto segment_end = [&](size_t k) -> std::optional<Vec2> {
    return k + 1 < pts.size() ? std::optional<Vec2>(pts[k + 1].position) : c.f.path.end;
  };
  for (size_t k = 0; k < pts.size(); ++k) {
    const std::optional<Vec2> b = segment_end(k);
    if (!b) break;
    cairo_move_to(cr, c.px(pts[k].position.x), c.py(pts[k].position.y));
    cairo_line_to(cr, c.px(b->x), c.py(b->y));
  }
  cairo_set_source_rgba(cr, 1, 1, 1, 0.75);
  cairo_set_line_width(cr, kPathWidth + 2.0);
  cairo_stroke(cr);
  for (size_t k = 0; k < pts.size(); ++k) {
    const std::optional<Vec2> b = segment_end(k);
    if (!b) break;
    if (pts[k].phase != Phase::kGrasp) path_segment(c, pts[k].position, *b, pts[k].phase, kPathWidth);
  }
  for (const TopdownPoint& p : pts)
    if (p.blocked) blocked_marker(c, c.px(p.position.x), c.py(p.position.y));
  // The object's start: its footprint, at least a few pixels across.
  const double os = std::max(c.f.config.object.size * ppm, 10.0);
  const double ox = c.px(c.f.object_start.x), oy = c.py(c.f.object_start.y);
  const std::optional<Vec2>& seen = c.f.path.detection;
  if (seen) sight_line(c, c.px(seen->x), c.py(seen->y), ox, oy);
  object_marker(c, ox, oy, os);
  if (seen) detection_marker(c, c.px(seen->x), c.py(seen->y));
  if (!pts.empty()) start_marker(c, c.px(pts.front().position.x), c.py(pts.front().position.y));
  if (c.f.path.end) end_marker(c, c.px(c.f.path.end->x), c.py(c.f.path.end->y));
  if (c.f.path.pickup) pickup_marker(c, c.px(c.f.path.pickup->x), c.py(c.f.path.pickup->y));
  bool casing = false;
  for (size_t k = 0; k < pts.size(); ++k) {
    const std::optional<Vec2> b = segment_end(k);
    if (!b || pts[k].phase != Phase::kGrasp) continue;
    cairo_move_to(cr, c.px(pts[k].position.x), c.py(pts[k].position.y));
    cairo_line_to(cr, c.px(b->x), c.py(b->y));
    casing = true;
  }
  if (casing) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, kGraspWidth + 2.5);
    cairo_stroke(cr);
    for (size_t k = 0; k < pts.size(); ++k) {
      const std::optional<Vec2> b = segment_end(k);
      if (b && pts[k].phase == Phase::kGrasp) path_segment(c, pts[k].position, *b, Phase::kGrasp, kGraspWidth);
    }
  }
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  // The names, clear of the markers and of one another.
  labels.block(ox, oy, 0.5 * os + 1.0);
  if (c.f.path.pickup) labels.block(c.px(c.f.path.pickup->x), c.py(c.f.path.pickup->y), 9.0);
  if (!pts.empty()) labels.block(c.px(pts.front().position.x), c.py(pts.front().position.y), 6.0);
  if (c.f.path.end) labels.block(c.px(c.f.path.end->x), c.py(c.f.path.end->y), 5.5);
  if (seen) labels.block(c.px(seen->x), c.py(seen->y), 7.0);
  labels.block(hx, hy, hr, true);
  labels.add("home", hx, hy, hr);
  labels.add("object", ox, oy, 0.5 * os);
  if (c.f.path.pickup) labels.add("pickup", c.px(c.f.path.pickup->x), c.py(c.f.path.pickup->y), 8.0);
  labels.place();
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

// The figure's shapes on `cr`, its words into `text` (drawn or written by the caller).
void draw(cairo_t* cr, const TopdownFigure& f, FigureText& text) {
  const Canvas c{cr, f, topdown_size(f.scene, !f.path.object_belief.empty())};
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  draw_map(c);
  if (!f.path.object_belief.empty()) draw_object_belief(c);
  draw_room_and_axes(c, text);
  draw_task(c, text);
  draw_legend(c, text);
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

TopdownSize topdown_size(const Scene& scene, bool object_search) {
  TopdownSize s;
  const double longest = std::max(scene.width, scene.height);
  s.pixels_per_metre = std::min(kPixelsPerMetre, kMaxRoomPixels / longest);
  s.room_left = kRoomLeft;
  s.room_top = kRoomTop;
  const double room_w = scene.width * s.pixels_per_metre, room_h = scene.height * s.pixels_per_metre;
  s.legend_x = kRoomLeft + room_w + kLegendGap;
  s.caption_top = kRoomTop + kLegendHeight + (object_search ? kSearchLegendHeight : 0.0) + kCaptionGap;
  const double legend_h = s.caption_top + kCaptionLines * kCaptionLineStep + 8.0;
  s.width = static_cast<int>(std::lround(s.legend_x + kLegendWidth));
  s.height = static_cast<int>(std::ceil(std::max(kRoomTop + room_h + kBelowRoom, legend_h)));
  return s;
}

std::string topdown_png(const TopdownFigure& f) {
  const TopdownSize s = topdown_size(f.scene, !f.path.object_belief.empty());
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, s.width, s.height);
  cairo_t* cr = cairo_create(surface);
  FigureText text;
  draw(cr, f, text);
  text.draw(cr);
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  std::string out;
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_write_to_png_stream(surface, append, &out);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("topdown.png (" + std::to_string(s.width) + " x " + std::to_string(s.height) +
                             " px): cairo: " + cairo_status_to_string(st));
  return out;
}

std::string topdown_svg(const TopdownFigure& f) {
  const TopdownSize s = topdown_size(f.scene, !f.path.object_belief.empty());
  std::string out;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append, &out, s.width, s.height);
  cairo_t* cr = cairo_create(surface);
  FigureText text;
  draw(cr, f, text);  // the shapes; the words are written as <text> below
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("topdown.svg: cairo: ") + cairo_status_to_string(st));
  return text.insert_into_svg(out);
}

void write_topdown(const std::string& dir, const TopdownFigure& f) {
  namespace fs = std::filesystem;
  for (const char* name : {"topdown.png", "topdown.svg"}) {
    const std::string bytes = std::strcmp(name, "topdown.png") == 0 ? topdown_png(f) : topdown_svg(f);
    AtomicFile file((fs::path(dir) / name).string());
    file.write(bytes);
    file.commit();
  }
}

void write_topdown(const std::string& dir, const Episode& e, const EpisodeSummary& s,
                   const TopdownPath& path) {
  char head[96];
  std::snprintf(head, sizeof head, "seed %llu: %s, %d steps",
                static_cast<unsigned long long>(s.seed), s.reason().c_str(), s.steps);
  std::string caption = head;
  if (path.detection) caption += "; first seen in step " + std::to_string(s.detection_step);
  const TopdownFigure f{e.scene(), e.config(), e.belief(), s.home, s.object_start, path, caption};
  write_topdown(dir, f);
}

}  // namespace aif
