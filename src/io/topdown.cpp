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

void TopdownPath::finish(const Episode& episode) {
  end = Vec2{episode.plant_state().x, episode.plant_state().y};
  if (!pickup && episode.has_object()) pickup = end;
}

namespace {

constexpr double kPixelsPerMetre = 120.0;  // for rooms up to kMaxRoomPixels / 120 m (16.7 m)
// The room's longest side in pixels at most: a 300 m room at 120 px/m would pass cairo's
// 32767 px limit and allocate hundreds of MB; a smaller scale keeps the figure readable.
constexpr double kMaxRoomPixels = 2000.0;
constexpr double kMargin = 24.0;
constexpr double kLegendWidth = 180.0;
constexpr double kLegendGap = 22.0;  // room edge to legend column

// The legend's layout (px): draw_legend steps through these, and topdown_size reserves their
// sum, so a short room still has a figure tall enough for the whole key and the caption.
constexpr double kLegendTop = 8.0;    // below the margin
constexpr double kHeadingStep = 22.0; // a bold section heading
constexpr double kRowStep = 21.0;     // one key row
constexpr double kGroupGap = 6.0;     // phases | markers
constexpr double kSectionGap = 8.0;   // path key | map key
constexpr double kScaleGap = 12.0;    // map key | scale bar
constexpr double kScaleTick = 6.0;    // half height of the scale bar's end ticks
constexpr int kMarkerRows = 7;        // blocked, start, end, pickup, object, home, obstacle
constexpr int kMapRows = 3;           // free, occupied, never observed
constexpr double kLegendHeight = kLegendTop + kHeadingStep + kPhaseCount * kRowStep + kGroupGap +
                                 kMarkerRows * kRowStep + kSectionGap + kHeadingStep +
                                 kMapRows * kRowStep + kScaleGap + kScaleTick;
// The caption below the legend: up to kCaptionLines lines, wrapped to the column's width.
constexpr double kCaptionGap = 18.0;
constexpr double kCaptionFont = 12.0;
constexpr double kCaptionLineStep = 15.0;
constexpr int kCaptionLines = 3;
constexpr double kCaptionWidth = kLegendWidth - kLegendGap - 8.0;

// The scale bar's (and the grid's) step: the smallest of 1, 2, 5, 10, 20, ... m that is at
// least 40 px long, so a large room drawn at a small scale still has a legible bar.
double scale_step_metres(double pixels_per_metre) {
  for (double decade = 1.0;; decade *= 10.0)
    for (const double m : {1.0, 2.0, 5.0})
      if (m * decade * pixels_per_metre >= 40.0 || decade > 1e6) return m * decade;
}

struct Canvas {
  cairo_t* cr;
  const TopdownFigure& f;
  TopdownSize size;

  // Room metres -> figure pixels (y up in the room, down in the image).
  double px(double x) const { return size.margin + x * size.pixels_per_metre; }
  double py(double y) const { return size.margin + (f.scene.height - y) * size.pixels_per_metre; }
  void rgb(const palette::Rgb& c, double a = 1.0) const { cairo_set_source_rgba(cr, c[0], c[1], c[2], a); }
};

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

void draw_grid_and_room(const Canvas& c) {
  cairo_t* cr = c.cr;
  cairo_set_line_width(cr, 1.0);
  cairo_set_source_rgba(cr, 0.35, 0.45, 0.6, 0.25);
  const double step = scale_step_metres(c.size.pixels_per_metre);  // the scale bar's length
  for (double x = step; x < c.f.scene.width; x += step) {
    cairo_move_to(cr, c.px(x), c.py(0));
    cairo_line_to(cr, c.px(x), c.py(c.f.scene.height));
  }
  for (double y = step; y < c.f.scene.height; y += step) {
    cairo_move_to(cr, c.px(0), c.py(y));
    cairo_line_to(cr, c.px(c.f.scene.width), c.py(y));
  }
  cairo_stroke(cr);
  // True obstacle outlines (the map should agree with them), then the room's walls.
  cairo_set_line_width(cr, 2.0);
  for (const Obstacle& o : c.f.scene.obstacles) {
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
    cairo_set_source_rgba(cr, 0.80, 0.15, 0.10, 0.9);
    cairo_stroke(cr);
  }
  cairo_set_line_width(cr, 3.0);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_rectangle(cr, c.px(0), c.py(c.f.scene.height), c.f.scene.width * c.size.pixels_per_metre,
                  c.f.scene.height * c.size.pixels_per_metre);
  cairo_stroke(cr);
}

void label(cairo_t* cr, double x, double y, const char* text) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 13.0);
  cairo_new_path(cr);
  cairo_move_to(cr, x, y);
  cairo_text_path(cr, text);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_set_line_width(cr, 3.0);
  cairo_stroke_preserve(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_fill(cr);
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

void draw_task(const Canvas& c) {
  cairo_t* cr = c.cr;
  const double ppm = c.size.pixels_per_metre;
  // Home: the goal radius.
  const double hr = c.f.config.task.goal_radius * ppm;
  cairo_arc(cr, c.px(c.f.home.x), c.py(c.f.home.y), hr, 0, 2 * kPi);
  c.rgb(palette::kHome, 0.25);
  cairo_fill_preserve(cr);
  c.rgb(palette::kHome, 1.0);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
  label(cr, c.px(c.f.home.x) - 18, c.py(c.f.home.y) + hr + 15, "home");
  // The path, coloured by phase.
  const auto& pts = c.f.path.points;
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_width(cr, 3.0);
  for (size_t k = 0; k < pts.size(); ++k) {
    const Vec2 a = pts[k].position;
    const std::optional<Vec2> b = k + 1 < pts.size() ? std::optional<Vec2>(pts[k + 1].position) : c.f.path.end;
    if (!b) break;
    cairo_move_to(cr, c.px(a.x), c.py(a.y));
    cairo_line_to(cr, c.px(b->x), c.py(b->y));
    c.rgb(palette::kPhase[static_cast<size_t>(pts[k].phase)]);
    cairo_stroke(cr);
  }
  // Blocked steps.
  cairo_set_line_width(cr, 1.6);
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
  for (const TopdownPoint& p : pts)
    if (p.blocked) cross(cr, c.px(p.position.x), c.py(p.position.y), 3.5);
  cairo_stroke(cr);
  // Start (a circle) and end (a filled dot).
  if (!pts.empty()) {
    cairo_arc(cr, c.px(pts.front().position.x), c.py(pts.front().position.y), 5, 0, 2 * kPi);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_set_line_width(cr, 2.0);
    cairo_stroke(cr);
  }
  if (c.f.path.end) {
    cairo_arc(cr, c.px(c.f.path.end->x), c.py(c.f.path.end->y), 4.5, 0, 2 * kPi);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_fill(cr);
  }
  // The object's start: its footprint, at least a few pixels across.
  const double os = std::max(c.f.config.object.size * ppm, 9.0);
  cairo_rectangle(cr, c.px(c.f.object_start.x) - 0.5 * os, c.py(c.f.object_start.y) - 0.5 * os, os, os);
  c.rgb(palette::kObject);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  label(cr, c.px(c.f.object_start.x) + 9, c.py(c.f.object_start.y) - 8, "object");
  // Pickup point.
  if (c.f.path.pickup) {
    diamond(cr, c.px(c.f.path.pickup->x), c.py(c.f.path.pickup->y), 7.0);
    c.rgb(palette::kChosen);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    label(cr, c.px(c.f.path.pickup->x) - 50, c.py(c.f.path.pickup->y) + 20, "pickup");
  }
}

// Words of `text` in lines no wider than `width` at the current font (a word wider than that
// gets a line of its own); at most `max_lines`, the rest joined onto the last.
std::vector<std::string> wrap(cairo_t* cr, const std::string& text, double width, int max_lines) {
  std::vector<std::string> lines;
  std::string line, word;
  auto fits = [&](const std::string& t) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, t.c_str(), &e);
    return e.x_advance <= width;
  };
  std::istringstream words(text);
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (line.empty() || fits(longer) || static_cast<int>(lines.size()) + 1 >= max_lines) {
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
void draw_caption(const Canvas& c) {
  if (c.f.caption.empty()) return;
  cairo_t* cr = c.cr;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, kCaptionFont);
  const std::vector<std::string> lines = wrap(cr, c.f.caption, kCaptionWidth, kCaptionLines);
  double widest = 0.0;
  for (const std::string& l : lines) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, l.c_str(), &e);
    widest = std::max(widest, e.x_advance);
  }
  if (widest > kCaptionWidth) cairo_set_font_size(cr, kCaptionFont * kCaptionWidth / widest);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  double y = c.size.caption_top + kCaptionFont;
  for (const std::string& l : lines) {
    cairo_move_to(cr, c.size.legend_x, y);
    cairo_show_text(cr, l.c_str());
    y += kCaptionLineStep;
  }
  cairo_new_path(cr);
}

void draw_legend(const Canvas& c) {
  cairo_t* cr = c.cr;
  const double x0 = c.size.legend_x;
  double y = c.size.margin + kLegendTop;
  // A section heading in bold, then the entries' font.
  auto heading = [&](const char* s) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 14.0);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, x0, y + 4);
    cairo_show_text(cr, s);
    y += kHeadingStep;
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 13.0);
  };
  heading("path by phase");
  auto text = [&](const char* s) {
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, x0 + 30, y + 4);
    cairo_show_text(cr, s);
    cairo_new_path(cr);  // no current point: the next arc starts fresh
    y += kRowStep;
  };
  for (size_t k = 0; k < palette::kPhase.size(); ++k) {
    cairo_set_line_width(cr, 4.0);
    c.rgb(palette::kPhase[k]);
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x0 + 22, y);
    cairo_stroke(cr);
    text(kPhaseNames[k]);
  }
  y += kGroupGap;
  cairo_set_line_width(cr, 1.6);
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
  cross(cr, x0 + 11, y, 3.5);
  cairo_stroke(cr);
  text("blocked step");
  cairo_arc(cr, x0 + 11, y, 5, 0, 2 * kPi);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
  text("start");
  cairo_arc(cr, x0 + 11, y, 4.5, 0, 2 * kPi);
  cairo_fill(cr);
  text("end");
  diamond(cr, x0 + 11, y, 7);
  c.rgb(palette::kChosen);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  text("pickup");
  cairo_rectangle(cr, x0 + 6.5, y - 4.5, 9, 9);
  c.rgb(palette::kObject);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_stroke(cr);
  text("object start");
  cairo_arc(cr, x0 + 11, y, 8, 0, 2 * kPi);
  c.rgb(palette::kHome, 0.25);
  cairo_fill_preserve(cr);
  c.rgb(palette::kHome);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
  text("home (goal radius)");
  cairo_set_line_width(cr, 2.0);
  cairo_set_source_rgba(cr, 0.80, 0.15, 0.10, 0.9);
  cairo_rectangle(cr, x0 + 2, y - 6, 18, 12);
  cairo_stroke(cr);
  text("true obstacle");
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
    text(names[k]);
  }
  // Scale bar: the grid's step.
  y += kScaleGap;
  const double metres = scale_step_metres(c.size.pixels_per_metre);
  const double bar = metres * c.size.pixels_per_metre;
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 3.0);
  cairo_move_to(cr, x0, y);
  cairo_line_to(cr, x0 + bar, y);
  cairo_move_to(cr, x0, y - kScaleTick);
  cairo_line_to(cr, x0, y + kScaleTick);
  cairo_move_to(cr, x0 + bar, y - kScaleTick);
  cairo_line_to(cr, x0 + bar, y + kScaleTick);
  cairo_stroke(cr);
  char scale[32];
  std::snprintf(scale, sizeof scale, "%g m", metres);
  cairo_move_to(cr, x0 + 0.5 * bar - 10, y - 10);
  cairo_show_text(cr, scale);
  draw_caption(c);
}

void draw(cairo_t* cr, const TopdownFigure& f) {
  const Canvas c{cr, f, topdown_size(f.scene)};
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  draw_map(c);
  draw_grid_and_room(c);
  draw_task(c);
  draw_legend(c);
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

TopdownSize topdown_size(const Scene& scene) {
  TopdownSize s;
  const double longest = std::max(scene.width, scene.height);
  s.pixels_per_metre = std::min(kPixelsPerMetre, kMaxRoomPixels / longest);
  s.margin = kMargin;
  const double room_w = scene.width * s.pixels_per_metre, room_h = scene.height * s.pixels_per_metre;
  s.legend_x = kMargin + room_w + kLegendGap;
  s.caption_top = kMargin + kLegendHeight + kCaptionGap;
  const double legend_h = s.caption_top + kCaptionLines * kCaptionLineStep + kMargin;
  s.width = static_cast<int>(std::lround(room_w + 2 * kMargin + kLegendWidth));
  s.height = static_cast<int>(std::ceil(std::max(room_h + 2 * kMargin, legend_h)));
  return s;
}

std::string topdown_png(const TopdownFigure& f) {
  const TopdownSize s = topdown_size(f.scene);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, s.width, s.height);
  cairo_t* cr = cairo_create(surface);
  draw(cr, f);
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
  const TopdownSize s = topdown_size(f.scene);
  std::string out;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append, &out, s.width, s.height);
  cairo_t* cr = cairo_create(surface);
  draw(cr, f);
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("topdown.svg: cairo: ") + cairo_status_to_string(st));
  return out;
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
  char caption[96];
  std::snprintf(caption, sizeof caption, "seed %llu: %s, %d steps",
                static_cast<unsigned long long>(s.seed), s.success ? "success" : s.reason.c_str(), s.steps);
  const TopdownFigure f{e.scene(), e.config(), e.belief(), s.home, s.object_start, path, caption};
  write_topdown(dir, f);
}

}  // namespace aif
