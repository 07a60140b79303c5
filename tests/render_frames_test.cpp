// The renderer headless (EGL, Mesa's llvmpipe here): 30 frames of an episode, one control step
// each, are not blank, and the robot's and the object's colours appear where their positions
// project, and (almost) nowhere else.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>
#include <vector>

#include "aif/render/camera.hpp"
#include "aif/render/image_io.hpp"
#include "aif/render/offscreen.hpp"
#include "aif/render/palette.hpp"
#include "aif/render/panel.hpp"
#include "aif/render/playback.hpp"
#include "aif/render/renderer.hpp"

namespace {

using namespace aif;
using namespace aif::render;

constexpr int kW = 640, kH = 480;

std::unique_ptr<EglContext> make_context(std::string& why) {
  try {
    return std::make_unique<EglContext>();
  } catch (const std::exception& e) {
    why = e.what();
    return nullptr;
  }
}

struct Rgb8 {
  int r, g, b;
};
Rgb8 pixel(const std::vector<uint8_t>& img, int x, int y) {
  const size_t i = (static_cast<size_t>(y) * kW + static_cast<size_t>(x)) * 3;
  return {img[i], img[i + 1], img[i + 2]};
}
// The lit body colour (0.16, 0.36, 0.86) and the object's orange (0.96, 0.50, 0.06); the
// tests' tolerances keep the trail's sky blue and the furniture's wood out.
bool is_robot_blue(Rgb8 c) { return c.b > 150 && c.g < 125 && c.r < 90 && c.b > c.g + 70; }
bool is_object_orange(Rgb8 c) { return c.r > 170 && c.g > 60 && c.g < 180 && c.b < 90 && c.r > c.g + 50; }

// Pixels matching `pred` within `radius` of (px, py), and in the whole image.
std::pair<int, int> count_near(const std::vector<uint8_t>& img, double px, double py, double radius,
                               bool (*pred)(Rgb8)) {
  int near = 0, all = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (pred(pixel(img, x, y))) {
        ++all;
        if (std::hypot(x - px, y - py) <= radius) ++near;
      }
  return {near, all};
}

size_t distinct_colours(const std::vector<uint8_t>& img) {
  std::set<uint32_t> seen;
  for (size_t i = 0; i + 2 < img.size(); i += 3 * 7)  // a sample is plenty
    seen.insert((uint32_t{img[i]} << 16) | (uint32_t{img[i + 1]} << 8) | img[i + 2]);
  return seen.size();
}

// Keeps a failing frame for a look.
std::string save(const std::vector<uint8_t>& rgb, int frame) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("aif_render_frame_" + std::to_string(frame) + ".png")).string();
  write_png(path, Image{kW, kH, 3, rgb});
  return path;
}

class RenderFrames : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    egl_ = make_context(why);
    if (!egl_) GTEST_SKIP() << "no offscreen OpenGL (EGL) here: " << why;
  }
  std::unique_ptr<EglContext> egl_;
};

TEST_F(RenderFrames, ThirtyFramesShowRobotAndObjectWhereTheyProject) {
  Config config;
  const Scene scene = default_scene();
  Framebuffer fb(kW, kH, 0);
  Renderer renderer(config, scene);
  Playback play(config, scene, 3);
  CameraRig top(scene.width, scene.height);
  top.mode = CameraMode::kTop;
  CameraRig follow(scene.width, scene.height);
  follow.reset_follow(play.episode().plant_state().pose());
  const Viewport vp{0, 0, kW, kH};
  Overlays plain;  // no overlays: the colour checks look at the bodies alone
  plain.rays = plain.rollouts = plain.trail = false;
  std::vector<uint8_t> img;

  for (int frame = 0; frame < 30; ++frame) {
    if (frame > 0) ASSERT_TRUE(play.step());
    follow.update(play.episode().plant_state().pose(), 1.0 / 30.0);
    const bool use_top = frame % 2 == 0;
    const CameraMatrices cam = (use_top ? top : follow).matrices(vp);
    fb.bind();
    renderer.draw(play.frame(), plain, cam, vp);
    fb.read_rgb(img);
    ASSERT_EQ(img.size(), static_cast<size_t>(kW) * kH * 3);
    EXPECT_GT(distinct_colours(img), 20u) << "frame " << frame << " looks blank";

    const BodyState b = play.bodies();
    double rx = 0, ry = 0;
    ASSERT_TRUE(project_to_pixel(cam, vp, kH, {static_cast<float>(b.robot.x), static_cast<float>(b.robot.y),
                                               static_cast<float>(config.robot.height)},
                                 rx, ry));
    // The body's radius in pixels at that point, from a projected point on its rim.
    double ex = 0, ey = 0;
    project_to_pixel(cam, vp, kH,
                     {static_cast<float>(b.robot.x + config.robot.radius * std::cos(b.robot.theta + 1.57)),
                      static_cast<float>(b.robot.y + config.robot.radius * std::sin(b.robot.theta + 1.57)),
                      static_cast<float>(config.robot.height)},
                     ex, ey);
    const double radius_px = std::max(6.0, std::hypot(ex - rx, ey - ry));
    const auto [robot_near, robot_all] = count_near(img, rx, ry, 1.6 * radius_px, is_robot_blue);
    EXPECT_GT(robot_near, 20) << "frame " << frame << ": robot colour not at (" << rx << ", " << ry
                              << "), frame saved as " << save(img, frame);
    EXPECT_GE(robot_near, 0.9 * robot_all) << "frame " << frame << ": robot colour elsewhere";

    if (use_top) {  // from above nothing hides the object
      double ox = 0, oy = 0;
      ASSERT_TRUE(project_to_pixel(cam, vp, kH,
                                   {static_cast<float>(b.object.x), static_cast<float>(b.object.y),
                                    static_cast<float>(b.object.z + 0.5 * config.object.size)},
                                   ox, oy));
      const auto [obj_near, obj_all] = count_near(img, ox, oy, 10.0, is_object_orange);
      EXPECT_GT(obj_near, 6) << "frame " << frame << ": object colour not at (" << ox << ", " << oy << ")";
      EXPECT_GE(obj_near, 0.9 * obj_all) << "frame " << frame << ": object colour elsewhere";
    }
  }
}

TEST_F(RenderFrames, OverlaysMapsAndPanelDraw) {
  Config config;
  const Scene scene = default_scene();
  Framebuffer fb(kW, kH, 0);
  Renderer renderer(config, scene);
  OffscreenImGui imgui;
  Playback play(config, scene, 5);
  for (int k = 0; k < 40; ++k) play.step();
  CameraRig rig(scene.width, scene.height);
  rig.mode = CameraMode::kOrbit;
  const Viewport vp = scene_viewport(kW, kH, true);
  ASSERT_LT(vp.width, kW);
  std::vector<uint8_t> without, with;
  Overlays none;
  none.rays = none.rollouts = none.trail = false;
  for (const FloorMap m : {FloorMap::kOccupancy, FloorMap::kUncertainty, FloorMap::kVisits}) {
    Overlays all;
    all.map = m;
    fb.bind();
    renderer.draw(play.frame(), none, rig.matrices(vp), vp);
    fb.read_rgb(without);
    fb.bind();
    renderer.draw(play.frame(), all, rig.matrices(vp), vp);
    imgui.new_frame(kW, kH, 1.0 / 30.0);
    draw_panel({play.episode(), play.history(), play.seed()}, kW, kH, nullptr);
    imgui.render();
    fb.read_rgb(with);
    size_t changed = 0;
    for (size_t i = 0; i < with.size(); ++i) changed += with[i] != without[i];
    EXPECT_GT(changed, with.size() / 400) << "map " << to_string(m) << " and overlays change little";
    // The panel (right of the 3D viewport) is drawn, with text and charts.
    std::set<uint32_t> panel_colours;
    for (int y = 0; y < kH; ++y)
      for (int x = vp.width; x < kW; ++x) {
        const size_t i = (static_cast<size_t>(y) * kW + static_cast<size_t>(x)) * 3;
        panel_colours.insert((uint32_t{with[i]} << 16) | (uint32_t{with[i + 1]} << 8) | with[i + 2]);
      }
    EXPECT_GT(panel_colours.size(), 10u) << "panel looks empty";
  }
}

}  // namespace
