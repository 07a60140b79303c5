// The Dear ImGui side panel shared by the live viewer and the video: phase, step, time, goal
// distance and bearing, the chosen primitive and its commitment, the escape and grasp state, a
// stacked bar chart of the five voices' weighted scores for each of the nine candidates, and
// the learned model's five parameters against the plant's over time. In the viewer it also
// carries the controls (pause, step, speed, restart, camera, overlays).
#pragma once

#include <cstdint>
#include <string>

#include "aif/render/camera.hpp"
#include "aif/render/history.hpp"
#include "aif/render/renderer.hpp"

namespace aif::render {

// Width of the panel at the right edge of an image `image_width` pixels wide; the 3D view gets
// the rest.
int panel_width(int image_width);
// The 3D view's viewport next to the panel (or the whole image without it).
Viewport scene_viewport(int width, int height, bool with_panel);

// Playback speeds of the viewer, the last entry meaning "as fast as possible".
inline constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 0.0};
inline constexpr int kSpeedCount = 7;
inline constexpr int kSpeedRealTime = 2;
std::string speed_label(int index);
// The next slower / faster entry of kSpeeds ('-' and '+'): one step at a time, so '-' from
// "as fast as possible" gives the fastest finite speed, 8x.
int slower_speed(int index);
int faster_speed(int index);

// What the live viewer lets the user change from the panel (the video has none).
struct PanelControls {
  bool paused = false;
  bool step_once = false;    // set by the panel: advance one control step
  bool restart = false;      // set by the panel: restart with `next_seed`
  uint64_t next_seed = 0;
  int speed = kSpeedRealTime;  // index into kSpeeds
  CameraMode* camera = nullptr;
  Overlays* overlays = nullptr;
  double render_fps = 0.0;   // shown as information
};

struct PanelInput {
  const Episode& episode;
  const History& history;
  uint64_t seed = 0;
};

// How far the panel's items reach against its content area (screen pixels): what it drew fits
// when used_right <= right and used_bottom <= bottom (no text cut off at an edge).
struct PanelExtent {
  float used_right = 0.0f, used_bottom = 0.0f;
  float right = 0.0f, bottom = 0.0f;
  bool fits() const { return used_right <= right + 0.5f && used_bottom <= bottom + 0.5f; }
};

// Draws the panel as one ImGui window at the right edge of a `width` x `height` image; call
// between ImGui::NewFrame() and ImGui::Render(). `controls` may be null. Its status lines flow
// (a value that does not fit beside the one before it goes to the next line), and the parameter
// plots take the height that is left.
PanelExtent draw_panel(const PanelInput& in, int width, int height, PanelControls* controls);

// ImGui for frames drawn offscreen (no window, no input): its own context and the OpenGL3
// backend in the current GL context.
class OffscreenImGui {
 public:
  OffscreenImGui();
  ~OffscreenImGui();
  OffscreenImGui(const OffscreenImGui&) = delete;
  OffscreenImGui& operator=(const OffscreenImGui&) = delete;
  void new_frame(int width, int height, double dt);
  void render();  // into the currently bound framebuffer
};

// The panel's style (compact spacing, dark theme); called once per ImGui context.
void apply_panel_style();

}  // namespace aif::render
