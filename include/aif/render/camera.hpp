// The three camera modes of the viewer and the video: follow (behind and above the robot,
// smoothed), orbit (mouse drag and wheel around a target) and top-down (orthographic, the whole
// room). One CameraRig holds the state of all three, so switching modes keeps each one's pose.
#pragma once

#include <optional>
#include <string>

#include "aif/math.hpp"
#include "aif/render/math3d.hpp"

namespace aif::render {

enum class CameraMode { kFollow, kOrbit, kTop };

const char* to_string(CameraMode m);
// "follow" | "orbit" | "top" (also "topdown", "top-down").
std::optional<CameraMode> parse_camera_mode(const std::string& s);

// Pixel rectangle, OpenGL convention: (x, y) is the bottom-left corner.
struct Viewport {
  int x = 0, y = 0, width = 1, height = 1;
  float aspect() const { return height > 0 ? static_cast<float>(width) / height : 1.0f; }
};

struct CameraMatrices {
  Mat4 view, projection, view_projection;
  Vec3f eye;
  Vec3f forward;              // unit view direction
  bool orthographic = false;  // top-down: parallel rays along `forward`
};

class CameraRig {
 public:
  CameraRig(double room_width, double room_height);

  CameraMode mode = CameraMode::kFollow;

  // Follow mode: camera distance behind and height above the robot, and the smoothing time
  // constants (s) of its position and heading. The robot is fast (several m/s at full
  // command), so the position lags little; the heading is smoothed more, so pivots swing the
  // view gently.
  double follow_distance = 1.9;
  double follow_height = 2.0;
  double follow_lookahead = 0.9;
  double follow_position_time_constant = 0.06;
  double follow_heading_time_constant = 0.35;

  // Orbit mode: spherical coordinates around `orbit_target`.
  Vec3f orbit_target;
  double orbit_yaw = -2.2;    // rad, around z
  double orbit_pitch = 0.85;  // rad above the horizon
  double orbit_distance = 7.5;

  // Snaps the follow camera onto the robot (no smoothing), e.g. after a restart.
  void reset_follow(const Pose2& robot);
  // Advances the follow smoothing by `dt` seconds of wall (or video) time.
  void update(const Pose2& robot, double dt);

  // Mouse input for orbit mode: drag in pixels, wheel in notches.
  void orbit_drag(double dx, double dy);
  void orbit_pan(double dx, double dy);
  void orbit_zoom(double notches);

  CameraMatrices matrices(const Viewport& viewport) const;

 private:
  double room_w_, room_h_;
  bool follow_valid_ = false;
  Vec2 follow_pos_;
  double follow_heading_ = 0.0;
};

// World point -> pixel (x right, y DOWN from the top of the whole image of height
// `image_height`); false when behind the camera.
bool project_to_pixel(const CameraMatrices& cam, const Viewport& vp, int image_height, Vec3f p,
                      double& px, double& py);

}  // namespace aif::render
