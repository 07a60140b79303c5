#include "aif/topdown.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "io/topdown_canvas.hpp"
#include "io/topdown_labels.hpp"
#include "io/topdown_legend.hpp"
#include "io/topdown_markers.hpp"
#include "episode/episode_state.hpp"

namespace aif {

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

namespace topdown {

namespace {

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

}  // namespace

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

}  // namespace topdown

TopdownSize topdown_size(const Scene& scene, bool object_search) {
  using namespace topdown;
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

}  // namespace aif
