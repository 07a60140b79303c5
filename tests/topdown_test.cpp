// The top-down figure of `aif run`: both files exist, the PNG has the expected size, and the
// path's phase colours appear between home and the object.
#include "aif/topdown.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aif/render/image_io.hpp"
#include "aif/render/palette.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aif;

bool near_colour(const uint8_t* p, const render::palette::Rgb& c, int tol) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(static_cast<int>(p[k]) - static_cast<int>(std::lround(255.0 * c[static_cast<size_t>(k)]))) > tol)
      return false;
  return true;
}

TEST(Topdown, SizeFollowsTheScene) {
  const TopdownSize s = topdown_size(default_scene());
  EXPECT_EQ(s.width, 948);   // 6 m at 120 px/m, 24 px margins, 180 px legend
  EXPECT_EQ(s.height, 768);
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

  const render::Image img = render::read_png((dir / "topdown.png").string());
  const TopdownSize size = topdown_size(scene);
  ASSERT_EQ(img.width, size.width);
  ASSERT_EQ(img.height, size.height);

  // Pixels of each phase colour inside the box spanned by home and the object (grown a little).
  auto to_px = [&](Vec2 p) {
    return std::pair{size.margin + p.x * size.pixels_per_metre,
                     size.margin + (scene.height - p.y) * size.pixels_per_metre};
  };
  const auto [hx, hy] = to_px(s.home);
  const auto [ox, oy] = to_px(s.object_start);
  const int x0 = static_cast<int>(std::min(hx, ox)) - 30, x1 = static_cast<int>(std::max(hx, ox)) + 30;
  const int y0 = static_cast<int>(std::min(hy, oy)) - 30, y1 = static_cast<int>(std::max(hy, oy)) + 30;
  int seek = 0, ret = 0;
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) {
      const uint8_t* p = img.at(x, y);
      seek += near_colour(p, render::palette::kPhase[0], 30);
      ret += near_colour(p, render::palette::kPhase[1], 30);
    }
  EXPECT_GT(seek, 300) << "seek path pixels";
  EXPECT_GT(ret, 300) << "return path pixels";
  fs::remove_all(dir);
}

}  // namespace
