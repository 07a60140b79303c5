// The renderer headless (EGL, Mesa's llvmpipe here): 30 frames of an episode, one control step
// each, are not blank, and the robot's and the object's colours appear where their positions
// project, and (almost) nowhere else; each overlay and the panel draw something of their own,
// also behind ghosted furniture.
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
#include "io/palette.hpp"
#include "aif/render/panel.hpp"
#include "aif/render/playback.hpp"
#include "aif/render/renderer.hpp"
#include "episode/episode_state.hpp"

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
// tests' tolerances keep the trail's blue (Okabe-Ito, 0 114 178) and the furniture's wood out.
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

// Bytes (of the 3D viewport, or of the columns right of it) that differ by more than `tol`.
size_t changed(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int x0, int x1, int tol = 0) {
  size_t n = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = x0; x < x1; ++x) {
      const Rgb8 p = pixel(a, x, y), q = pixel(b, x, y);
      n += std::abs(p.r - q.r) > tol || std::abs(p.g - q.g) > tol || std::abs(p.b - q.b) > tol;
    }
  return n;
}

// Pixels of the viewport within `tol` of a palette colour.
int count_colour(const std::vector<uint8_t>& img, int x1, const palette::Rgb& c, int tol) {
  int n = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < x1; ++x) {
      const Rgb8 p = pixel(img, x, y);
      n += std::abs(p.r - static_cast<int>(std::lround(255 * c[0]))) <= tol &&
           std::abs(p.g - static_cast<int>(std::lround(255 * c[1]))) <= tol &&
           std::abs(p.b - static_cast<int>(std::lround(255 * c[2]))) <= tol;
    }
  return n;
}

// An episode some way in, just after a planned step (so there are rollouts to draw).
void advance_to_planned_step(Playback& play, int at_least) {
  for (int k = 0; k < at_least; ++k) ASSERT_TRUE(play.step());
  for (int k = 0; k < 200 && !(play.history().last() && play.history().last()->planned); ++k)
    ASSERT_TRUE(play.step());
  ASSERT_TRUE(play.history().last()->planned) << "no planned step";
}

// Each overlay alone against none, the camera and everything else the same, so each one has
// to draw something of its own; then the panel against no panel.
TEST_F(RenderFrames, EachOverlayAndThePanelDraw) {
  Config config;
  const Scene scene = default_scene();
  Framebuffer fb(kW, kH, 0);
  Renderer renderer(config, scene);
  OffscreenImGui imgui;
  Playback play(config, scene, 5);
  advance_to_planned_step(play, 40);
  CameraRig rig(scene.width, scene.height);
  rig.mode = CameraMode::kOrbit;
  const Viewport vp = scene_viewport(kW, kH, true);
  ASSERT_LT(vp.width, kW);
  auto frame = [&](const Overlays& ov, bool panel) {
    std::vector<uint8_t> img;
    fb.bind();
    renderer.draw(play.frame(), ov, rig.matrices(vp), vp);
    if (panel) {
      imgui.new_frame(kW, kH, 1.0 / 30.0);
      draw_panel({play.episode(), play.history(), play.seed()}, kW, kH, nullptr);
      imgui.render();
    }
    fb.read_rgb(img);
    return img;
  };
  Overlays none;
  none.rays = none.rollouts = none.trail = false;
  const std::vector<uint8_t> base = frame(none, false);

  struct Case {
    const char* name;
    Overlays overlays;
    size_t min_changed;  // viewport pixels that must change
  };
  std::vector<Case> cases;
  for (const FloorMap m : {FloorMap::kOccupancy, FloorMap::kUncertainty, FloorMap::kVisits}) {
    Overlays o = none;
    o.map = m;
    cases.push_back({to_string(m), o, m == FloorMap::kVisits ? 300u : 5000u});
  }
  Overlays rays = none, rollouts = none, trail = none;
  rays.rays = true;
  rollouts.rollouts = true;
  trail.trail = true;
  cases.push_back({"rays", rays, 300});
  cases.push_back({"rollouts", rollouts, 30});
  cases.push_back({"trail", trail, 200});
  for (const Case& c : cases) {
    const std::vector<uint8_t> img = frame(c.overlays, false);
    const size_t n = changed(base, img, 0, vp.width);
    EXPECT_GT(n, c.min_changed) << c.name << " changes " << n << " pixels; frame saved as " << save(img, 100);
  }
  // Their own colours: the hit points (unlit, opaque) and the chosen rollout (opaque yellow).
  EXPECT_GT(count_colour(frame(rays, false), vp.width, palette::kRayHit, 6), 20) << "no ray hit points";
  EXPECT_EQ(count_colour(base, vp.width, palette::kRayHit, 6), 0);
  EXPECT_GT(count_colour(frame(rollouts, false), vp.width, palette::kChosen, 6), 10) << "no chosen rollout";
  EXPECT_EQ(count_colour(base, vp.width, palette::kChosen, 6), 0);

  // The panel (right of the 3D viewport) is drawn, with text and charts.
  const std::vector<uint8_t> with_panel = frame(none, true);
  EXPECT_GT(changed(base, with_panel, vp.width, kW), static_cast<size_t>(kH * (kW - vp.width) / 4))
      << "panel missing";
  std::set<uint32_t> panel_colours;
  for (int y = 0; y < kH; ++y)
    for (int x = vp.width; x < kW; ++x) {
      const Rgb8 p = pixel(with_panel, x, y);
      panel_colours.insert((uint32_t(p.r) << 16) | (uint32_t(p.g) << 8) | uint32_t(p.b));
    }
  EXPECT_GT(panel_colours.size(), 10u) << "panel looks empty";
}

// The panel's text stays inside the panel at the sizes `aif render` and `aif view` use (960x540,
// the default, among them): with the longest seed, through a whole episode (planning, routines,
// escapes, the final SUCCESS), nothing reaches past its right edge or its bottom (at 640x360 the
// last parameter plots give way whole).
TEST_F(RenderFrames, PanelTextStaysInsideThePanel) {
  Config config;
  config.task.max_steps = 600;
  const Scene scene = default_scene();
  OffscreenImGui imgui;
  for (const auto& [w, h] : {std::pair{960, 540}, {1280, 720}, {854, 480}, {640, 360}}) {
    Framebuffer fb(w, h, 0);
    Playback play(config, scene, 18446744073709551615ull);
    int frames = 0;
    for (bool more = true; more; ++frames) {
      for (int k = 0; k < 3 && more; ++k) more = play.step();
      fb.bind();
      imgui.new_frame(w, h, 1.0 / 30.0);
      const PanelExtent extent = draw_panel({play.episode(), play.history(), play.seed()}, w, h, nullptr);
      imgui.render();
      ASSERT_TRUE(extent.fits()) << w << "x" << h << " at step " << play.episode().steps_taken() << ": items reach "
                                 << extent.used_right << ", " << extent.used_bottom << " in a panel to "
                                 << extent.right << ", " << extent.bottom;
    }
    EXPECT_GT(frames, 20) << w << "x" << h;
  }
}

// The object search's floor map (task.object_known false): the belief over the object's place
// in its magenta, most where the robot has not looked, and the panel's lines (entropy in bits,
// steps_to_detection) fit; with the place given the map draws nothing at all.
TEST_F(RenderFrames, ObjectBeliefMapAndPanelLines) {
  Config config;
  config.task.object_known = false;
  const Scene scene = default_scene();
  Framebuffer fb(kW, kH, 0);
  Renderer renderer(config, scene);
  OffscreenImGui imgui;
  Playback play(config, scene, 3);
  advance_to_planned_step(play, 30);
  CameraRig rig(scene.width, scene.height);
  rig.mode = CameraMode::kTop;
  const Viewport vp{0, 0, kW, kH};
  Overlays none, object;
  none.rays = none.rollouts = none.trail = false;
  object = none;
  object.map = FloorMap::kObject;
  auto frame = [&](const Overlays& ov) {
    std::vector<uint8_t> img;
    fb.bind();
    renderer.draw(play.frame(), ov, rig.matrices(vp), vp);
    fb.read_rgb(img);
    return img;
  };
  const std::vector<uint8_t> base = frame(none), shown = frame(object);
  // Magenta-ish floor: red and blue well above green (the floor's grey has them equal).
  auto magenta = [](const std::vector<uint8_t>& img) {
    int n = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const Rgb8 p = pixel(img, x, y);
        n += p.r > p.g + 60 && p.b > p.g + 30;
      }
    return n;
  };
  EXPECT_GT(magenta(shown), 20000) << "object belief map; frame saved as " << save(shown, 300);
  EXPECT_LT(magenta(base), 200);
  // The least likely cell near the robot (clear of its body, which covers the floor from
  // above), seen empty more than once: its floor is not shaded, a cell of the prior's is.
  const ObjectBelief& belief = play.episode().state().search->belief;
  const GridGeometry& g = belief.grid;
  const Pose2 robot = play.episode().plant_state().pose();
  int low = -1;
  double pmax = 0.0;
  for (int k = 0; k < g.size(); ++k) {
    const auto ku = static_cast<size_t>(k);
    pmax = std::max(pmax, belief.probability[ku]);
    const double d = std::hypot(g.center_x(k % g.nx) - robot.x, g.center_y(k / g.nx) - robot.y);
    if (d > 0.4 && d < 1.5 && (low < 0 || belief.probability[ku] < belief.probability[static_cast<size_t>(low)])) low = k;
  }
  ASSERT_GE(low, 0);
  ASSERT_LT(belief.probability[static_cast<size_t>(low)], 0.05 * pmax) << "no cell near the robot seen empty";
  double lx = 0, ly = 0;
  ASSERT_TRUE(project_to_pixel(rig.matrices(vp), vp, kH,
                               {static_cast<float>(g.center_x(low % g.nx)), static_cast<float>(g.center_y(low / g.nx)), 0.0f},
                               lx, ly));
  const Rgb8 seen = pixel(shown, static_cast<int>(lx), static_cast<int>(ly));
  EXPECT_FALSE(seen.r > seen.g + 60 && seen.b > seen.g + 30)
      << "a cell seen empty is shaded; frame saved as " << save(shown, 301);

  // The panel's lines fit at the sizes of aif render and aif view.
  for (const auto& [w, h] : {std::pair{960, 540}, {640, 360}}) {
    Framebuffer pfb(w, h, 0);
    pfb.bind();
    imgui.new_frame(w, h, 1.0 / 30.0);
    const PanelExtent extent = draw_panel({play.episode(), play.history(), play.seed()}, w, h, nullptr);
    imgui.render();
    EXPECT_TRUE(extent.fits()) << w << "x" << h;
  }

  // The paper's task: no belief over the object's place, so the map adds nothing.
  Config known;
  Renderer known_renderer(known, scene);
  Playback known_play(known, scene, 3);
  advance_to_planned_step(known_play, 30);
  std::vector<uint8_t> a, b;
  fb.bind();
  known_renderer.draw(known_play.frame(), none, rig.matrices(vp), vp);
  fb.read_rgb(a);
  fb.bind();
  known_renderer.draw(known_play.frame(), object, rig.matrices(vp), vp);
  fb.read_rgb(b);
  EXPECT_EQ(changed(a, b, 0, kW), 0u);
}

// A tall box between the camera and the robot is drawn see-through (ghosted); the overlays
// behind it must still show through it, as much as with no box there at all.
TEST_F(RenderFrames, OverlaysShowThroughGhostedFurniture) {
  Config config;
  const Scene scene = default_scene();
  Framebuffer fb(kW, kH, 0);
  Playback play(config, scene, 5);
  advance_to_planned_step(play, 40);
  const Pose2 robot = play.episode().plant_state().pose();
  CameraRig rig(scene.width, scene.height);
  rig.mode = CameraMode::kOrbit;
  rig.orbit_target = {static_cast<float>(robot.x), static_cast<float>(robot.y), 0.0f};
  rig.orbit_pitch = 0.6;
  rig.orbit_distance = 4.0;
  // Look from the room's centre side, so the box stands inside the room's walls.
  rig.orbit_yaw = std::atan2(0.5 * scene.height - robot.y, 0.5 * scene.width - robot.x);
  // The renderer's scene alone gets the box (the episode's world has none), 1 m from the robot
  // towards the camera, across the line of sight: wide and tall enough to cover the overlays.
  Scene boxed = scene;
  Obstacle wall;
  wall.center = {robot.x + 1.0 * std::cos(rig.orbit_yaw), robot.y + 1.0 * std::sin(rig.orbit_yaw)};
  wall.size = {0.2, 4.0};
  wall.height = 2.5;
  wall.yaw_deg = rad_to_deg(rig.orbit_yaw);
  boxed.obstacles = {wall};
  const Viewport vp{0, 0, kW, kH};
  Overlays none, all;
  none.rays = none.rollouts = none.trail = false;
  auto overlay_pixels = [&](const Scene& s) {
    Renderer renderer(config, s);
    std::vector<uint8_t> a, b;
    fb.bind();
    renderer.draw(play.frame(), none, rig.matrices(vp), vp);
    fb.read_rgb(a);
    fb.bind();
    renderer.draw(play.frame(), all, rig.matrices(vp), vp);
    fb.read_rgb(b);
    return std::pair{changed(a, b, 0, kW, 8), b};
  };
  const auto [open, open_img] = overlay_pixels(scene);
  const auto [behind, behind_img] = overlay_pixels(boxed);
  ASSERT_GT(open, 1000u) << "overlays barely visible even without the box; saved as " << save(open_img, 200);
  EXPECT_GT(behind, 0.7 * open) << "overlays hidden behind the ghosted box (" << behind << " vs " << open
                                << " pixels); frame saved as " << save(behind_img, 201);
}

// A framebuffer the driver cannot make throws (its GL names freed on the way out) and the
// context stays usable.
TEST_F(RenderFrames, ImpossibleFramebufferThrows) {
  EXPECT_THROW(Framebuffer(1 << 20, 8, 0), std::runtime_error);
  Framebuffer ok(64, 64, 0);
  std::vector<uint8_t> rgb;
  ok.read_rgb(rgb);
  EXPECT_EQ(rgb.size(), 64u * 64u * 3u);
}

}  // namespace
