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
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "aif/palette.hpp"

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

TEST(Topdown, SizeFollowsTheScene) {
  const TopdownSize s = topdown_size(default_scene());
  EXPECT_EQ(s.width, 948);   // 6 m at 120 px/m, 24 px margins, 180 px legend
  EXPECT_EQ(s.height, 768);
  EXPECT_DOUBLE_EQ(s.pixels_per_metre, 120.0);
}

TEST(Topdown, HugeRoomsAreDrawnAtASmallerScale) {
  const TopdownSize s = topdown_size(room(300.0, 40.0));
  EXPECT_DOUBLE_EQ(s.pixels_per_metre, 2000.0 / 300.0);
  EXPECT_LE(s.width, 2000 + 48 + 180);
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
// last entry (the scale bar) and, below it, the whole caption, even a long one.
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

  // The legend is drawn down to just above the caption's area: its scale bar is there.
  const int legend_x = static_cast<int>(size.legend_x), top = static_cast<int>(size.caption_top);
  int bar = 0;
  for (int y = top - 30; y < top; ++y)
    for (int x = legend_x; x < b.width; ++x) bar += !b.white(x, y);
  EXPECT_GT(bar, 100) << "the scale bar is missing above the caption";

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
    return std::pair{size.margin + p.x * size.pixels_per_metre,
                     size.margin + (scene.height - p.y) * size.pixels_per_metre};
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

}  // namespace
