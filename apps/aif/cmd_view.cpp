// aif view: the episode loop live in a GLFW window, with the renderer and the Dear ImGui panel.
// Keys: space pause, n single step, -/+ speed, f as fast as possible, r restart with a new
// seed, 1/2/3 (or c) camera follow/orbit/top, l rays, p rollouts, t trail, o/u/v/b floor maps,
// q or Esc quit. Orbit camera: left drag rotates, right drag pans, wheel zooms.
//
// With --drive a person chooses each step's primitive on a 3x3 grid of keys (drive_keys): the
// episode waits for a key, steps once when one is pressed and again at the control rate while
// it is held; the routines still take over when they trigger. The planner observes every
// choice, and the panel shows its q for the step just taken beside the choice made. The
// run is written as a run folder (--out) when the episode ends or the window closes, for
// `aif fit` to replay.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "aif/error.hpp"
#include "aif/recorded_episode.hpp"
#include "aif/render/camera.hpp"
#include "aif/render/image_io.hpp"
#include "aif/render/offscreen.hpp"
#include "aif/render/panel.hpp"
#include "aif/render/playback.hpp"
#include "aif/render/renderer.hpp"
#include "commands.hpp"
#include "common.hpp"

namespace aif::cli {

namespace {

struct ViewOptions {
  CommonOptions common;
  bool drive = false;
  std::string out = "out/drive";
  std::string screenshot;
  int frames = 90;
  int width = 1280;
  int height = 720;
  std::string camera = "follow";
  std::string map = "none";
  bool no_calibrate = false;
};

// The keys of --drive: rows by speed (arcs, gentle turns, pivots), columns by side.
struct DriveKey {
  int key;
  const char* label;
  const char* primitive;
};
constexpr DriveKey kDriveKeys[] = {
    {GLFW_KEY_Q, "Q", "left_arc"},    {GLFW_KEY_W, "W", "forward"},      {GLFW_KEY_E, "E", "right_arc"},
    {GLFW_KEY_A, "A", "gentle_left"}, {GLFW_KEY_S, "S", "slow_forward"}, {GLFW_KEY_D, "D", "gentle_right"},
    {GLFW_KEY_Z, "Z", "pivot_left"},  {GLFW_KEY_X, "X", "reverse"},      {GLFW_KEY_C, "C", "pivot_right"},
    {GLFW_KEY_UP, "Up", "forward"},   {GLFW_KEY_DOWN, "Down", "reverse"},
    {GLFW_KEY_LEFT, "Left", "gentle_left"}, {GLFW_KEY_RIGHT, "Right", "gentle_right"},
};
// A held key steps again after this long, then once a control step of wall time.
constexpr double kDriveRepeatDelay = 0.3;

const DriveKey* drive_key(int key) {
  for (const DriveKey& k : kDriveKeys)
    if (k.key == key) return &k;
  return nullptr;
}

// What the person at the keys has asked for and not yet had.
struct DriveInput {
  std::vector<const char*> pending;  // presses, in order, one step each
  const DriveKey* held = nullptr;    // the key down now (the last one pressed)
  double held_since = 0.0, last_step = 0.0;
};

// State the GLFW callbacks change.
struct ViewState {
  bool drive = false;
  DriveInput input;
  render::PanelControls controls;
  render::CameraMode camera = render::CameraMode::kFollow;
  render::Overlays overlays;
  render::CameraRig* rig = nullptr;
  bool object_search = false;  // task.object_known false: the `b` map has a belief to show
  double scroll = 0.0;
  int last_speed = render::kSpeedRealTime;
};

// The precision of the q the panel shows while driving, unless planner.precision is set: the
// recovery study's, where q's entropy is 0.5-1.5 nats (docs/fitting.md).
constexpr double kDrivePrecision = 3.0;

void toggle_map(render::Overlays& o, render::FloorMap m) {
  o.map = o.map == m ? render::FloorMap::kNone : m;
}

// --drive: a primitive key queues a step and is held; Esc closes; the other keys that change
// the episode's pace (pause, step, speed, restart) and q and c, which steer here, do nothing
// else.
bool on_drive_key(GLFWwindow* window, ViewState* s, int key, int action) {
  DriveInput& in = s->input;
  if (const DriveKey* k = drive_key(key)) {
    if (action == GLFW_PRESS) {
      in.pending.push_back(k->primitive);
      in.held = k;
      in.held_since = glfwGetTime();
    } else if (action == GLFW_RELEASE && in.held == k) {
      in.held = nullptr;
    }
    return true;
  }
  if (action == GLFW_RELEASE) return true;
  switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window, GLFW_TRUE); return true;
    case GLFW_KEY_SPACE: case GLFW_KEY_N: case GLFW_KEY_PERIOD: case GLFW_KEY_R: case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: case GLFW_KEY_F:
      return true;
    default: return false;
  }
}

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard) return;
  auto* s = static_cast<ViewState*>(glfwGetWindowUserPointer(window));
  if (s->drive && on_drive_key(window, s, key, action)) return;
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  render::PanelControls& c = s->controls;
  switch (key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: glfwSetWindowShouldClose(window, GLFW_TRUE); break;
    case GLFW_KEY_SPACE: c.paused = !c.paused; break;
    case GLFW_KEY_N:
    case GLFW_KEY_PERIOD: c.step_once = true; break;
    case GLFW_KEY_R: c.restart = true; break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: c.speed = render::slower_speed(c.speed); break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: c.speed = render::faster_speed(c.speed); break;
    case GLFW_KEY_F:
      if (c.speed == render::kSpeedCount - 1) {
        c.speed = s->last_speed;
      } else {
        s->last_speed = c.speed;
        c.speed = render::kSpeedCount - 1;
      }
      break;
    case GLFW_KEY_1: s->camera = render::CameraMode::kFollow; break;
    case GLFW_KEY_2: s->camera = render::CameraMode::kOrbit; break;
    case GLFW_KEY_3: s->camera = render::CameraMode::kTop; break;
    case GLFW_KEY_C: s->camera = static_cast<render::CameraMode>((static_cast<int>(s->camera) + 1) % 3); break;
    case GLFW_KEY_L: s->overlays.rays = !s->overlays.rays; break;
    case GLFW_KEY_P: s->overlays.rollouts = !s->overlays.rollouts; break;
    case GLFW_KEY_T: s->overlays.trail = !s->overlays.trail; break;
    case GLFW_KEY_O: toggle_map(s->overlays, render::FloorMap::kOccupancy); break;
    case GLFW_KEY_U: toggle_map(s->overlays, render::FloorMap::kUncertainty); break;
    case GLFW_KEY_V: toggle_map(s->overlays, render::FloorMap::kVisits); break;
    case GLFW_KEY_B:
      if (s->object_search) toggle_map(s->overlays, render::FloorMap::kObject);
      break;
    default: break;
  }
  (void)mods;
}

void on_scroll(GLFWwindow* window, double, double dy) {
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse) return;
  static_cast<ViewState*>(glfwGetWindowUserPointer(window))->scroll += dy;
}

std::string& last_glfw_error() {
  static std::string e;
  return e;
}

void on_glfw_error(int code, const char* what) {
  last_glfw_error() = "GLFW " + std::to_string(code) + ": " + (what ? what : "?");
}

// --drive: the key grid and the drive's state, at the top left of the 3D view.
void draw_drive_help(const Episode& e, const std::string& out, bool written) {
  ImGui::SetNextWindowPos(ImVec2(8, 8));
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("drive", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs);
  ImGui::TextUnformatted("you drive: one key, one step (held: repeats)");
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      const DriveKey& k = kDriveKeys[row * 3 + col];
      if (col > 0) ImGui::SameLine(0.0f, 12.0f);
      ImGui::Text("%s %-12s", k.label, k.primitive);
    }
  }
  ImGui::TextDisabled("arrows: forward, reverse, gentle turns; Esc: save and quit");
  if (written) ImGui::Text("saved to %s", printable(out).c_str());
  else if (e.done()) ImGui::TextUnformatted("episode over");
  ImGui::End();
}

struct GlfwSession {
  GlfwSession() {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit())
      throw std::runtime_error("no display to open a window on (" + last_glfw_error() +
                               "); is DISPLAY set? without one: xvfb-run, or aif render");
  }
  ~GlfwSession() { glfwTerminate(); }
};

int view(const ViewOptions& o) {
  // Everything the command line can get wrong is checked before the window opens.
  if (!o.screenshot.empty()) check_output_name(o.screenshot, "--screenshot", ".png", "PNG");
  const auto camera_mode = render::parse_camera_mode(o.camera);
  if (!camera_mode) throw InputError("--camera " + o.camera + ": expected follow, orbit or top");
  const auto map = render::parse_floor_map(o.map);
  if (!map) throw InputError("--map " + o.map + ": expected " + render::kFloorMapChoices);
  Config config = resolve_config(o.common);
  if (o.no_calibrate) config.calibration.enabled = false;
  const Scene scene = resolve_scene(o.common, config);
  if (*map == render::FloorMap::kObject && config.task.object_known)
    throw InputError("--map object: the belief over the object's place is kept only with task.object_known: false (--set task.object_known=false)");
  const bool shot = !o.screenshot.empty();
  if (shot) ensure_parent_folder(o.screenshot, "--screenshot");
  if (o.drive) {
    if (shot) throw InputError("--drive: the episode waits for keys, so it cannot also take --screenshot");
    RecordedEpisode::check_output_folder(o.out, "--out");
    // The panel's q needs a precision; the choice never depends on it.
    if (!config.planner.precision) config.planner.precision = kDrivePrecision;
  }

  try {
    GlfwSession glfw;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    GLFWwindow* window = glfwCreateWindow(o.width, o.height, "aif view", nullptr, nullptr);
    if (!window) throw std::runtime_error("cannot open an OpenGL 3.3 core window (" + last_glfw_error() + ")");
    struct WindowCloser {
      GLFWwindow* w;
      ~WindowCloser() { glfwDestroyWindow(w); }
    } closer{window};
    glfwMakeContextCurrent(window);
    glfwSwapInterval(shot ? 0 : 1);

    ViewState state;
    state.drive = o.drive;
    state.camera = *camera_mode;
    state.overlays.map = *map;
    state.object_search = !config.task.object_known;
    state.controls.camera = &state.camera;
    state.controls.overlays = &state.overlays;
    state.controls.next_seed = o.common.seed + 1;
    glfwSetWindowUserPointer(window, &state);
    // Ours first: the ImGui backend chains to callbacks installed before it.
    glfwSetKeyCallback(window, on_key);
    glfwSetScrollCallback(window, on_scroll);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    render::apply_panel_style();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    struct ImGuiCloser {
      ~ImGuiCloser() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
      }
    } imgui_closer;

    // Declared after the window and ImGui, so it is destroyed first, while the context is current.
    render::Renderer renderer(config, scene);
    render::Playback play(config, scene, o.common.seed, render::PlaybackOptions{o.drive, o.drive});
    bool written = false;
    const auto write_drive = [&] {
      if (written) return;
      written = true;
      play.write(o.out);
      std::printf("wrote %s (%d steps: %s)\n", printable(o.out).c_str(), play.episode().steps_taken(),
                  play.episode().done() ? play.episode().reason().c_str() : "stopped at the keys");
      std::fflush(stdout);
    };
    render::CameraRig rig(scene.width, scene.height);
    state.rig = &rig;
    rig.reset_follow(play.episode().plant_state().pose());

    const double dt = config.world.dt;
    double acc = 0.0, last = glfwGetTime(), fps = 0.0, mouse_x = 0, mouse_y = 0;
    glfwGetCursorPos(window, &mouse_x, &mouse_y);
    int frame = 0;
    while (!glfwWindowShouldClose(window)) {
      glfwPollEvents();
      int win_w = 0, win_h = 0, fb_w = 0, fb_h = 0;
      glfwGetWindowSize(window, &win_w, &win_h);
      glfwGetFramebufferSize(window, &fb_w, &fb_h);
      if (fb_w <= 0 || fb_h <= 0 || win_w <= 0) {
        // Minimised: nothing to draw, so sleep until the window changes instead of spinning
        // (the episode waits too), and do not count the time away as one long frame.
        glfwWaitEvents();
        last = glfwGetTime();
        continue;
      }
      const double now = glfwGetTime();
      const double wall_dt = std::clamp(now - last, 0.0, 0.25);
      last = now;
      if (wall_dt > 0) fps = fps == 0.0 ? 1.0 / wall_dt : 0.95 * fps + 0.05 / wall_dt;
      render::PanelControls& c = state.controls;
      c.render_fps = fps;

      if (c.restart) {
        c.restart = false;
        play.restart(c.next_seed);
        c.next_seed = play.seed() + 1;
        acc = 0.0;
        rig.reset_follow(play.episode().plant_state().pose());
      }
      // Advance the episode: one step per frame for screenshots (deterministic), else with
      // the wall clock times the speed, or as many steps as fit in ~12 ms.
      double f = 1.0;
      if (o.drive) {
        // One step per press, in order; a held key again after the delay, at the control rate.
        DriveInput& in = state.input;
        const char* next = nullptr;
        if (!in.pending.empty()) {
          next = in.pending.front();
          in.pending.erase(in.pending.begin());
        } else if (in.held && now - in.held_since >= kDriveRepeatDelay && now - in.last_step >= dt) {
          next = in.held->primitive;
        }
        if (next && !play.episode().done()) {
          play.step_primitive(next);
          in.last_step = now;
        }
        if (play.episode().done()) write_drive();
      } else if (shot) {
        if (frame > 0) play.step();
      } else if (c.step_once) {
        c.step_once = false;
        c.paused = true;
        play.step();
        acc = 0.0;
      } else if (!c.paused && !play.episode().done()) {
        const double speed = render::kSpeeds[c.speed];
        if (speed <= 0.0) {
          const double until = glfwGetTime() + 0.012;
          do play.step();
          while (glfwGetTime() < until && !play.episode().done());
          acc = 0.0;
        } else {
          acc += wall_dt * speed;
          int n = 0;
          while (acc >= dt && n < 64 && !play.episode().done()) {
            play.step();
            acc -= dt;
            ++n;
          }
          if (n == 64) acc = 0.0;
          f = play.episode().done() ? 1.0 : std::clamp(acc / dt, 0.0, 1.0);
        }
      }

      // Camera input (orbit) and smoothing.
      rig.mode = state.camera;
      double mx = 0, my = 0;
      glfwGetCursorPos(window, &mx, &my);
      const bool ui_mouse = ImGui::GetIO().WantCaptureMouse;
      if (!ui_mouse && rig.mode == render::CameraMode::kOrbit) {
        if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) rig.orbit_drag(mx - mouse_x, my - mouse_y);
        if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) rig.orbit_pan(mx - mouse_x, my - mouse_y);
      }
      if (rig.mode == render::CameraMode::kOrbit && state.scroll != 0.0) rig.orbit_zoom(state.scroll);
      state.scroll = 0.0;
      mouse_x = mx;
      mouse_y = my;
      const render::BodyState bodies = play.bodies(f);
      rig.update(bodies.robot, shot ? dt : wall_dt);

      const render::Viewport panel_vp = render::scene_viewport(win_w, win_h, true);
      const double scale = static_cast<double>(fb_w) / win_w;
      const render::Viewport vp{0, 0, static_cast<int>(panel_vp.width * scale), fb_h};
      renderer.draw(render::FrameInput{play.episode(), play.history(), bodies}, state.overlays,
                     rig.matrices(vp), vp);

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      render::draw_panel({play.episode(), play.history(), play.seed()}, win_w, win_h, o.drive ? nullptr : &c);
      if (o.drive) draw_drive_help(play.episode(), o.out, written);
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      ++frame;

      if (shot && frame >= o.frames) {
        std::vector<uint8_t> rgba;
        render::read_pixels_rgba(fb_w, fb_h, rgba);
        render::Image img{fb_w, fb_h, 3, {}};
        render::rgba_to_rgb(rgba, img.pixels);
        render::write_png_atomic(o.screenshot, img);
        std::printf("wrote %s (%dx%d, %d frames, step %d)\n", printable(o.screenshot).c_str(), fb_w, fb_h, frame,
                    play.episode().steps_taken());
        break;
      }
      glfwSwapBuffers(window);
    }
    if (o.drive) write_drive();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aif: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

Action register_view(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "watch an episode live in a window (3D view + panel); keys: space n r -/+ f 1 2 3 l p t o u v q");
  add_config_options(*cmd, o->common);
  add_scene_options(*cmd, o->common);
  cmd->add_option("--screenshot", o->screenshot,
                  "render --frames frames (one control step each), save the last as PNG and exit");
  cmd->add_option("--frames", o->frames, "frames before the screenshot")
      ->capture_default_str()
      ->check(integer_in(1, std::numeric_limits<int>::max()));
  cmd->add_option("--width", o->width, "window width")->capture_default_str()->check(integer_in(320, 7680));
  cmd->add_option("--height", o->height, "window height")->capture_default_str()->check(integer_in(240, 4320));
  cmd->add_option("--camera", o->camera, "follow | orbit | top")->capture_default_str();
  cmd->add_option("--map", o->map, "belief map on the floor: none | occupancy | uncertainty | visits | object (the object search's belief)")
      ->capture_default_str();
  cmd->add_flag("--no-calibrate", o->no_calibrate, "skip the calibration phase (sec 7.2)");
  cmd->add_flag("--drive", o->drive,
                "drive it yourself: keys Q W E / A S D / Z X C (and the arrows) choose each step's primitive; "
                "the panel shows the planner's q; the run is written to --out for aif fit");
  cmd->add_option("--out", o->out, "run folder of a --drive run")->capture_default_str();
  return [o] { return view(*o); };
}

}  // namespace aif::cli
