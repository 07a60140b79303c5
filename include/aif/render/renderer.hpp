// The one OpenGL 3.3 core renderer behind `aif view` (GLFW window) and `aif render` (EGL,
// offscreen): the room (floor with a metre grid, walls, furniture), the home zone, the object,
// the robot (wheeled body, front arm, two fingers) and the switchable overlays. It needs a
// current GL context when constructed, used and destroyed; it keeps no reference to the
// Episode between calls.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "aif/config.hpp"
#include "aif/render/camera.hpp"
#include "aif/render/history.hpp"
#include "aif/scene.hpp"

namespace aif::render {

// Which belief map is drawn on the floor (one at a time: they cover the same cells). kObject:
// the object search's belief over the object's place (task.object_known false; nothing is
// drawn with the place given).
enum class FloorMap { kNone, kOccupancy, kUncertainty, kVisits, kObject };
const char* to_string(FloorMap m);
std::optional<FloorMap> parse_floor_map(const std::string& s);  // the to_string names
// The names, as the front ends' messages list them.
inline constexpr const char* kFloorMapChoices = "none, occupancy, uncertainty, visits or object";

struct Overlays {
  bool rays = true;      // the ray fan with its hit points
  bool rollouts = true;  // the nine candidate rollouts, the chosen one highlighted
  bool trail = true;     // the path so far, coloured by phase
  FloorMap map = FloorMap::kNone;
};

// "rays,rollouts,trail" (any of them, comma-separated, in any order) or "none": the three
// line overlays of `aif render --overlays`; the floor map is chosen apart (--map). Nothing for
// an empty list or an unknown name.
std::optional<Overlays> parse_overlays(const std::string& list);
inline constexpr const char* kDefaultOverlays = "rays,rollouts,trail";

// Everything one frame shows. `bodies` may be interpolated between two control steps; the
// overlays come from the episode and its history as they are after the last step.
struct FrameInput {
  const Episode& episode;
  const History& history;
  BodyState bodies;
};

class Renderer {
 public:
  Renderer(const Config& config, const Scene& scene);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Clears `viewport` and draws the scene into it (into the currently bound framebuffer).
  void draw(const FrameInput& frame, const Overlays& overlays, const CameraMatrices& camera,
            const Viewport& viewport);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aif::render
