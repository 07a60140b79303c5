// The top-down figure of `aif run`: both files exist, the PNG has the expected size, the path's
// phase colours appear between home and the object (and not without a path), a short room
// keeps the whole legend with the caption below it, and a huge room stays within a sane size.
// It reads the PNG back with cairo, which `aif run` needs anyway, so it is built without the
// renderer (AIF_BUILD_RENDER=OFF) too.
#include "aif/topdown.hpp"

#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "aif/object_belief.hpp"
#include "io/palette.hpp"
#include "io/figure_text.hpp"
#include "episode/episode_state.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aif;

// A decoded figure: 8-bit RGB, top row first.
struct Pixels {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  const uint8_t* at(int x, int y) const {
    return &rgb[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3];
  }
  bool white(int x, int y) const {
    const uint8_t* p = at(x, y);
    return p[0] > 245 && p[1] > 245 && p[2] > 245;
  }
};

cairo_status_t read_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* in = static_cast<std::istringstream*>(closure);
  return in->read(reinterpret_cast<char*>(data), length) ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_READ_ERROR;
}

Pixels decode_png(const std::string& bytes) {
  std::istringstream in(bytes);
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read_bytes, &in);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw std::runtime_error("not a PNG cairo can read");
  }
  cairo_surface_flush(s);
  Pixels img;
  img.width = cairo_image_surface_get_width(s);
  img.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  img.rgb.resize(static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 3);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      // RGB24 / ARGB32: one native-endian 32-bit word, 0xAARRGGBB.
      const auto v = *reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride + 4 * x);
      uint8_t* p = &img.rgb[(static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) * 3];
      p[0] = static_cast<uint8_t>(v >> 16);
      p[1] = static_cast<uint8_t>(v >> 8);
      p[2] = static_cast<uint8_t>(v);
    }
  cairo_surface_destroy(s);
  return img;
}

bool near_colour(const uint8_t* p, const render::palette::Rgb& c, int tol) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(static_cast<int>(p[k]) - static_cast<int>(std::lround(255.0 * c[static_cast<size_t>(k)]))) > tol)
      return false;
  return true;
}

Scene room(double width, double height) {
  Scene s = default_scene();
  s.width = width;
  s.height = height;
  s.obstacles.clear();
  return s;
}

// A fresh (never observed) map of a scene's room.
Belief blank_belief(const Scene& scene, const Config& config) {
  GridGeometry g;
  g.width = scene.width;
  g.height = scene.height;
  return make_belief(g, config.map);
}

// The <text> elements of an SVG, as the labels they were made from.
std::vector<figure::Label> svg_labels(const std::string& svg) {
  std::vector<figure::Label> out;
  const auto attr = [](const std::string& tag, const std::string& name) -> std::string {
    const size_t at = tag.find(" " + name + "=\"");
    if (at == std::string::npos) return "";
    const size_t from = at + name.size() + 3;
    return tag.substr(from, tag.find('"', from) - from);
  };
  for (size_t at = svg.find("<text "); at != std::string::npos; at = svg.find("<text ", at + 1)) {
    const size_t close = svg.find('>', at), end = svg.find("</text>", at);
    const std::string tag = svg.substr(at, close - at);
    figure::Label l;
    l.text = svg.substr(close + 1, end - close - 1);
    l.x = std::stod(attr(tag, "x"));
    l.y = std::stod(attr(tag, "y"));
    l.font.size = std::stod(attr(tag, "font-size"));
    l.font.bold = attr(tag, "font-weight") == "bold";
    const std::string anchor = attr(tag, "text-anchor");
    l.align = anchor == "middle" ? figure::Align::kMiddle : anchor == "end" ? figure::Align::kEnd : figure::Align::kStart;
    l.halo = !attr(tag, "stroke").empty();
    l.angle_deg = attr(tag, "transform").empty() ? 0.0 : -90.0;
    out.push_back(l);
  }
  return out;
}

const figure::Label* find_label(const std::vector<figure::Label>& labels, const std::string& text) {
  for (const figure::Label& l : labels)
    if (l.text == text) return &l;
  return nullptr;
}

TEST(FigureText, SvgTextIsEscapedAndGoesBeforeTheClosingTag) {
  figure::FigureText t;
  figure::Label l;
  l.text = "a < b & \"c\"";
  l.x = 10;
  l.y = 20.5;
  l.align = figure::Align::kMiddle;
  l.angle_deg = -90;
  t.add(l);
  const std::string svg = t.insert_into_svg("<svg>\n<g/>\n</svg>\n");
  EXPECT_NE(svg.find(">a &lt; b &amp; &quot;c&quot;</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find("text-anchor=\"middle\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("transform=\"rotate(-90 10 20.5)\""), std::string::npos) << svg;
  EXPECT_LT(svg.find("<g/>"), svg.find("<text"));
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  // A wider word measures wider; a box holds its text's width and a cap height.
  const figure::Font f{13.0, false};
  EXPECT_GT(t.width("pickup", f), t.width("home", f));
  const figure::Box b = t.box(figure::Label{"home", 0, 0, figure::Align::kStart, f, {}, 0, false});
  EXPECT_NEAR(b.x1 - b.x0, t.width("home", f), 1e-9);
  EXPECT_GT(-b.y0, 0.6 * 13.0);
}

TEST(Topdown, SizeFollowsTheScene) {
  const TopdownSize s = topdown_size(default_scene());
  EXPECT_EQ(s.width, 984);   // 6 m at 120 px/m, the y axis (60 px), a 28 px gap, the 176 px legend
  EXPECT_EQ(s.height, 788);  // 6 m, 16 px above, the x axis (52 px) below
  EXPECT_DOUBLE_EQ(s.pixels_per_metre, 120.0);
}

TEST(Topdown, HugeRoomsAreDrawnAtASmallerScale) {
  const TopdownSize s = topdown_size(room(300.0, 40.0));
  EXPECT_DOUBLE_EQ(s.pixels_per_metre, 2000.0 / 300.0);
  EXPECT_LE(s.width, 2000 + 60 + 28 + 176);
  EXPECT_LE(s.height, 2000);
  // And it draws: no cairo error (a 36000 px wide surface is one).
  const Scene scene = room(300.0, 40.0);
  const Config config;
  const Belief belief = blank_belief(scene, config);
  const TopdownPath path;
  const TopdownFigure f{scene, config, belief, {1, 1}, {290, 30}, path, "seed 1: step_cap, 5 steps"};
  const Pixels img = decode_png(topdown_png(f));
  EXPECT_EQ(img.width, s.width);
  EXPECT_EQ(img.height, s.height);
  EXPECT_NE(topdown_svg(f).find("<svg"), std::string::npos);
}

// A 2 m x 1.5 m room is much shorter than the legend: the figure grows to hold the legend's
// last entry (the map's "never observed") and, below it, the whole caption, even a long one.
TEST(Topdown, ShortRoomKeepsTheLegendAndTheCaptionBelowIt) {
  const Scene scene = room(2.0, 1.5);
  const Config config;
  const Belief belief = blank_belief(scene, config);
  const TopdownPath path;
  const std::string caption = "seed 18446744073709551615: step_cap, 1000000 steps";
  const TopdownFigure with{scene, config, belief, {0.5, 0.5}, {1.5, 1.0}, path, caption};
  const TopdownFigure without{scene, config, belief, {0.5, 0.5}, {1.5, 1.0}, path, ""};
  const TopdownSize size = topdown_size(scene);
  const Pixels a = decode_png(topdown_png(with)), b = decode_png(topdown_png(without));
  ASSERT_EQ(a.width, size.width);
  ASSERT_EQ(a.height, size.height);
  EXPECT_GT(size.height, 1.5 * 120 + 48) << "the figure should be taller than the room";

  // The legend is drawn down to just above the caption's area: its last row is there.
  const int legend_x = static_cast<int>(size.legend_x), top = static_cast<int>(size.caption_top);
  int last_row = 0;
  for (int y = top - 45; y < top; ++y)
    for (int x = legend_x; x < b.width; ++x) last_row += !b.white(x, y);
  EXPECT_GT(last_row, 100) << "the legend's last row is missing above the caption";

  // The caption is every pixel that differs: all below the legend, inside the figure, and
  // clear of its right and bottom edges (not cut off).
  int changed = 0, min_y = a.height, max_y = 0, min_x = a.width, max_x = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (std::memcmp(a.at(x, y), b.at(x, y), 3) != 0) {
        ++changed;
        min_y = std::min(min_y, y);
        max_y = std::max(max_y, y);
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
      }
  ASSERT_GT(changed, 200) << "no caption drawn";
  EXPECT_GE(min_y, top) << "the caption overlaps the legend";
  EXPECT_GE(min_x, legend_x);
  EXPECT_LT(max_x, a.width - 4) << "the caption runs off the right edge";
  EXPECT_LT(max_y, a.height - 4) << "the caption runs off the bottom";
}

TEST(Topdown, EpisodeFigureShowsThePathBetweenHomeAndObject) {
  const fs::path dir = fs::temp_directory_path() / ("aif_topdown_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Config config;
  const Scene scene = default_scene();
  Episode e(config, scene, 3);
  e.calibrate();
  TopdownPath path;
  while (!e.done()) path.add(e.step());
  path.finish(e);
  ASSERT_TRUE(e.success());
  ASSERT_TRUE(path.pickup.has_value());
  const EpisodeSummary s = e.summary();
  write_topdown(dir.string(), e, s, path);

  ASSERT_TRUE(fs::exists(dir / "topdown.png"));
  ASSERT_TRUE(fs::exists(dir / "topdown.svg"));
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_NE(entry.path().extension(), ".tmp") << "left behind: " << entry.path();
  std::ifstream svg(dir / "topdown.svg");
  std::stringstream text;
  text << svg.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);

  std::ifstream png_file(dir / "topdown.png", std::ios::binary);
  std::stringstream png;
  png << png_file.rdbuf();
  const Pixels img = decode_png(png.str());
  const TopdownSize size = topdown_size(scene);
  ASSERT_EQ(img.width, size.width);
  ASSERT_EQ(img.height, size.height);

  // Pixels of each phase colour inside the box spanned by home and the object (grown a
  // little), leaving out home's disc and ring: the ring's green (38,184,89) is near the return
  // path's (26,158,77). The tolerance is tight for the same reason.
  auto to_px = [&](Vec2 p) {
    return std::pair{size.room_left + p.x * size.pixels_per_metre,
                     size.room_top + (scene.height - p.y) * size.pixels_per_metre};
  };
  const auto [hx, hy] = to_px(s.home);
  const auto [ox, oy] = to_px(s.object_start);
  const double home_r = config.task.goal_radius * size.pixels_per_metre + 4.0;
  const int x0 = static_cast<int>(std::min(hx, ox)) - 30, x1 = static_cast<int>(std::max(hx, ox)) + 30;
  const int y0 = static_cast<int>(std::min(hy, oy)) - 30, y1 = static_cast<int>(std::max(hy, oy)) + 30;
  auto count = [&](const Pixels& im) {
    std::pair<int, int> n{0, 0};
    for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x) {
        if (std::hypot(x - hx, y - hy) <= home_r) continue;
        const uint8_t* p = im.at(x, y);
        n.first += near_colour(p, render::palette::kPhase[0], 10);
        n.second += near_colour(p, render::palette::kPhase[1], 10);
      }
    return n;
  };
  const auto [seek, ret] = count(img);
  EXPECT_GT(seek, 300) << "seek path pixels";
  EXPECT_GT(ret, 300) << "return path pixels";

  // The same figure without a path has (almost) none of them: the counts above are the path's.
  const TopdownPath no_path;
  const TopdownFigure bare{scene, config, e.belief(), s.home, s.object_start, no_path, "caption"};
  const auto [seek0, ret0] = count(decode_png(topdown_png(bare)));
  EXPECT_LT(seek0, 30) << "seek colour without a path";
  EXPECT_LT(ret0, 30) << "return colour without a path";
  fs::remove_all(dir);
}

// The SVG holds its words as <text> (not cairo's glyph outlines), the same words at the same
// places as the PNG: metric axes (a tick and its label every metre, "x (m)", "y (m)"), the
// legend with every phase, the markers' names, the caption.
TEST(Topdown, SvgTextIsRealTextAndMatchesThePng) {
  Config config;
  const Scene scene = default_scene();
  Episode e(config, scene, 3);
  e.calibrate();
  TopdownPath path;
  while (!e.done()) path.add(e.step());
  path.finish(e);
  const EpisodeSummary s = e.summary();
  const TopdownFigure f{scene, config, e.belief(), s.home, s.object_start, path, "seed 3: success"};
  const std::string svg = topdown_svg(f);
  EXPECT_EQ(svg.find("<symbol"), std::string::npos) << "glyph outlines in the SVG";
  EXPECT_EQ(svg.find("glyph"), std::string::npos);
  const std::vector<figure::Label> labels = svg_labels(svg);
  for (const char* word : {"x (m)", "y (m)", "path by phase", "seek", "return", "grasp", "post-pickup", "escape",
                           "home", "object", "pickup", "true obstacle", "seed 3: success"})
    EXPECT_NE(find_label(labels, word), nullptr) << word;
  const TopdownSize size = topdown_size(scene);
  for (int m = 0; m <= 6; ++m) {
    int at_x = 0, at_y = 0;  // the tick label under x = m and the one left of y = m
    for (const figure::Label& l : labels) {
      if (l.text != std::to_string(m)) continue;
      if (std::abs(l.x - (size.room_left + m * size.pixels_per_metre)) < 0.01 && l.y > size.room_top + 720) ++at_x;
      if (l.x < size.room_left && std::abs(l.y - (size.room_top + (6 - m) * size.pixels_per_metre)) < 8) ++at_y;
    }
    EXPECT_EQ(at_x, 1) << "x tick label " << m;
    EXPECT_EQ(at_y, 1) << "y tick label " << m;
  }
  // Every word of the SVG is ink in the PNG, at its place.
  const Pixels img = decode_png(topdown_png(f));
  const figure::FigureText measure;
  for (const figure::Label& l : labels) {
    if (l.angle_deg != 0.0) continue;
    const figure::Box b = measure.box(l);
    int ink = 0;
    for (int y = std::max(0, static_cast<int>(b.y0)); y < std::min(img.height, static_cast<int>(b.y1) + 1); ++y)
      for (int x = std::max(0, static_cast<int>(b.x0)); x < std::min(img.width, static_cast<int>(b.x1) + 1); ++x) {
        const uint8_t* p = img.at(x, y);
        ink += p[0] < 90 && p[1] < 90 && p[2] < 90;
      }
    EXPECT_GT(ink, 4 * static_cast<int>(l.text.size())) << "\"" << l.text << "\" not in the PNG at " << l.x << ", " << l.y;
  }
}

// Home, the object and the pickup a few centimetres apart, and an object in a corner: their
// names overlap neither one another nor the markers, and stay inside the room.
TEST(Topdown, MarkerNamesDoNotCollide) {
  const Scene scene = room(6.0, 6.0);
  const Config config;
  const Belief belief = blank_belief(scene, config);
  for (const Vec2 object : {Vec2{1.3, 1.2}, Vec2{5.9, 5.9}, Vec2{0.15, 5.85}}) {
    TopdownPath path;
    const Vec2 home{1.0, 1.0};
    for (int k = 0; k <= 20; ++k) {
      TopdownPoint p;
      p.position = {home.x + (object.x - 0.08 - home.x) * k / 20.0, home.y + (object.y - 0.05 - home.y) * k / 20.0};
      p.phase = k >= 18 ? Phase::kGrasp : Phase::kSeek;
      path.points.push_back(p);
    }
    path.pickup = path.points.back().position;
    path.end = path.pickup;
    const TopdownFigure f{scene, config, belief, home, object, path, ""};
    const std::vector<figure::Label> labels = svg_labels(topdown_svg(f));
    const TopdownSize size = topdown_size(scene);
    const figure::FigureText measure;
    std::vector<figure::Box> names;
    for (const char* word : {"home", "object", "pickup"}) {
      const figure::Label* l = find_label(labels, word);
      ASSERT_NE(l, nullptr) << word;
      EXPECT_TRUE(l->halo) << word;
      names.push_back(measure.box(*l));
      const figure::Box& b = names.back();
      EXPECT_GE(b.x0, size.room_left) << word;
      EXPECT_GE(b.y0, size.room_top) << word;
      EXPECT_LE(b.x1, size.room_left + 6.0 * size.pixels_per_metre) << word;
      EXPECT_LE(b.y1, size.room_top + 6.0 * size.pixels_per_metre) << word;
    }
    for (size_t a = 0; a < names.size(); ++a)
      for (size_t b = a + 1; b < names.size(); ++b)
        EXPECT_FALSE(names[a].overlaps(names[b])) << a << " and " << b << " at object " << object.x << ", " << object.y;
    const auto px = [&](Vec2 p) {
      return std::pair{size.room_left + p.x * size.pixels_per_metre, size.room_top + (6.0 - p.y) * size.pixels_per_metre};
    };
    for (const Vec2 m : {object, *path.pickup}) {
      const auto [x, y] = px(m);
      for (const figure::Box& b : names) EXPECT_FALSE(b.overlaps(figure::Box{x - 5, y - 5, x + 5, y + 5}));
    }
  }
}

// Pixels near the object belief's shading (kObjectBelief at some opacity over the map) in the
// room: magenta, red and blue both well above green.
int belief_pixels(const Pixels& img, const TopdownSize& size, const Scene& scene) {
  int n = 0;
  const int x0 = static_cast<int>(size.room_left) + 2, y0 = static_cast<int>(size.room_top) + 2;
  const int x1 = static_cast<int>(size.room_left + scene.width * size.pixels_per_metre) - 2;
  const int y1 = static_cast<int>(size.room_top + scene.height * size.pixels_per_metre) - 2;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const uint8_t* p = img.at(x, y);
      n += p[0] > p[1] + 40 && p[2] > p[1] + 20;
    }
  return n;
}

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The object search (task.object_known false): the path keeps the belief just before the first
// detection (the belief of the step before it, whose entropy steps.csv gives) and where the robot
// was then; the figure shades that belief in the room, marks the detection, and keys both in a
// taller legend; the caption says when the object was first seen.
TEST(Topdown, ObjectSearchFigureShowsTheBeliefBeforeTheFirstDetection) {
  Config config;
  config.task.object_known = false;
  const Scene scene = default_scene();
  Episode e(config, scene, 3);
  e.calibrate();
  TopdownPath path;
  std::vector<double> entropy;
  std::vector<Vec2> at;
  while (!e.done()) {
    const StepRecord& r = e.step();
    entropy.push_back(r.object_entropy);
    at.push_back({r.state.x, r.state.y});
    path.add(r, e);
  }
  path.finish(e);
  const EpisodeSummary s = e.summary();
  ASSERT_GT(s.detection_step, 0);
  ASSERT_EQ(path.object_belief.size(), static_cast<size_t>(e.belief().grid.size()));
  double sum = 0.0;
  for (const double p : path.object_belief) sum += p;
  EXPECT_NEAR(sum, 1.0, 1e-9);
  std::vector<double> copy = path.object_belief;
  EXPECT_NEAR(entropy_bits(copy), entropy[static_cast<size_t>(s.detection_step - 1)], 1e-9)
      << "the belief of the step before the detection";
  EXPECT_GT(entropy_bits(copy), e.state().search->belief.entropy_bits + 3.0) << "not the final, collapsed one";
  ASSERT_TRUE(path.detection.has_value());
  EXPECT_EQ(path.detection->x, at[static_cast<size_t>(s.detection_step)].x);
  EXPECT_EQ(path.detection->y, at[static_cast<size_t>(s.detection_step)].y);

  const fs::path dir = fs::temp_directory_path() / ("aif_topdown_search_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_topdown(dir.string(), e, s, path);
  const Pixels img = decode_png(file_bytes(dir / "topdown.png"));
  const TopdownSize size = topdown_size(scene, true);
  EXPECT_EQ(img.width, size.width);
  EXPECT_EQ(img.height, size.height);
  EXPECT_GT(size.caption_top, topdown_size(scene).caption_top) << "the legend's extra key";
  EXPECT_GT(belief_pixels(img, size, scene), 20000) << "the shading of the places not yet seen";
  const std::vector<figure::Label> labels = svg_labels(file_bytes(dir / "topdown.svg"));
  for (const char* word : {"object belief", "before first seen", "first detection"})
    EXPECT_NE(find_label(labels, word), nullptr) << word;
  bool caption = false;
  for (const figure::Label& l : labels)
    caption = caption || l.text.find("step " + std::to_string(s.detection_step)) != std::string::npos;
  EXPECT_TRUE(caption) << "the caption names the step of the first detection";
  // The detection marker: the belief's colour, opaque, at the robot's place then.
  const double dx = size.room_left + path.detection->x * size.pixels_per_metre;
  const double dy = size.room_top + (scene.height - path.detection->y) * size.pixels_per_metre;
  int marker = 0;
  for (int y = static_cast<int>(dy) - 4; y <= static_cast<int>(dy) + 4; ++y)
    for (int x = static_cast<int>(dx) - 3; x <= static_cast<int>(dx) + 3; ++x)
      marker += near_colour(img.at(x, y), render::palette::kObjectBelief, 12);
  EXPECT_GT(marker, 15) << "detection marker";

  // Without the belief (the same path otherwise) none of it: the shading is the belief's.
  TopdownPath bare = path;
  bare.object_belief.clear();
  bare.detection.reset();
  const TopdownFigure f{scene, config, e.belief(), s.home, s.object_start, bare, "c"};
  EXPECT_LT(belief_pixels(decode_png(topdown_png(f)), topdown_size(scene), scene), 200);
  fs::remove_all(dir);
}

// With the object's place given (the paper's task) the episode adds nothing to the path, so the
// figure is byte for byte what it was without the search.
TEST(Topdown, KnownObjectFigureIsUnchanged) {
  const Config config;
  const Scene scene = default_scene();
  Episode e(config, scene, 1);
  e.calibrate();
  TopdownPath with_episode, records_only;
  while (!e.done()) {
    const StepRecord& r = e.step();
    with_episode.add(r, e);
    records_only.add(r);
  }
  with_episode.finish(e);
  records_only.finish(e);
  EXPECT_TRUE(with_episode.object_belief.empty());
  EXPECT_FALSE(with_episode.detection.has_value());
  const EpisodeSummary s = e.summary();
  const TopdownFigure a{scene, config, e.belief(), s.home, s.object_start, with_episode, "c"};
  const TopdownFigure b{scene, config, e.belief(), s.home, s.object_start, records_only, "c"};
  EXPECT_EQ(topdown_png(a), topdown_png(b));
  // cairo numbers the SVG's surfaces and images across a process: the same figure drawn twice
  // differs in those ids alone.
  const auto without_ids = [](const std::string& svg) {
    return std::regex_replace(svg, std::regex("(image|surface|pattern)[0-9]+"), "$1");
  };
  EXPECT_EQ(without_ids(topdown_svg(a)), without_ids(topdown_svg(b)));
  EXPECT_EQ(find_label(svg_labels(topdown_svg(a)), "object belief"), nullptr);
}

}  // namespace
