#include "aif/render/camera.hpp"

#include <algorithm>
#include <cmath>

namespace aif::render {

const char* to_string(CameraMode m) {
  switch (m) {
    case CameraMode::kFollow: return "follow";
    case CameraMode::kOrbit: return "orbit";
    case CameraMode::kTop: return "top";
  }
  return "follow";
}

std::optional<CameraMode> parse_camera_mode(const std::string& s) {
  if (s == "follow") return CameraMode::kFollow;
  if (s == "orbit") return CameraMode::kOrbit;
  if (s == "top" || s == "topdown" || s == "top-down") return CameraMode::kTop;
  return std::nullopt;
}

CameraRig::CameraRig(double room_width, double room_height)
    : orbit_target{static_cast<float>(0.5 * room_width), static_cast<float>(0.5 * room_height),
                   0.0f},
      room_w_(room_width),
      room_h_(room_height) {}

void CameraRig::reset_follow(const Pose2& robot) {
  follow_valid_ = true;
  follow_pos_ = {robot.x, robot.y};
  follow_heading_ = robot.theta;
}

void CameraRig::update(const Pose2& robot, double dt) {
  if (!follow_valid_) {
    reset_follow(robot);
    return;
  }
  // First-order lag with time constant tau: exact for any frame time.
  const double t = std::max(dt, 0.0);
  const double kp = 1.0 - std::exp(-t / std::max(follow_position_time_constant, 1e-3));
  const double kh = 1.0 - std::exp(-t / std::max(follow_heading_time_constant, 1e-3));
  follow_pos_.x += kp * (robot.x - follow_pos_.x);
  follow_pos_.y += kp * (robot.y - follow_pos_.y);
  follow_heading_ += kh * wrap_angle(robot.theta - follow_heading_);
  follow_heading_ = wrap_angle(follow_heading_);
}

void CameraRig::orbit_drag(double dx, double dy) {
  orbit_yaw -= 0.008 * dx;
  orbit_pitch = std::clamp(orbit_pitch + 0.008 * dy, 0.08, 1.55);
}

void CameraRig::orbit_pan(double dx, double dy) {
  // Grab the floor: dragging right moves the target left, dragging down moves it forward.
  const double s = 0.0015 * orbit_distance;
  const double right_x = -std::sin(orbit_yaw), right_y = std::cos(orbit_yaw);
  const double fwd_x = -std::cos(orbit_yaw), fwd_y = -std::sin(orbit_yaw);
  orbit_target.x += static_cast<float>(s * (-right_x * dx + fwd_x * dy));
  orbit_target.y += static_cast<float>(s * (-right_y * dx + fwd_y * dy));
  orbit_target.x = std::clamp(orbit_target.x, -1.0f, static_cast<float>(room_w_ + 1.0));
  orbit_target.y = std::clamp(orbit_target.y, -1.0f, static_cast<float>(room_h_ + 1.0));
}

void CameraRig::orbit_zoom(double notches) {
  orbit_distance = std::clamp(orbit_distance * std::pow(0.9, notches), 0.8, 25.0);
}

CameraMatrices CameraRig::matrices(const Viewport& vp) const {
  CameraMatrices c;
  const float aspect = vp.aspect();
  const Vec3f up{0.0f, 0.0f, 1.0f};
  switch (mode) {
    case CameraMode::kFollow: {
      const double ch = std::cos(follow_heading_), sh = std::sin(follow_heading_);
      c.eye = {static_cast<float>(follow_pos_.x - follow_distance * ch),
               static_cast<float>(follow_pos_.y - follow_distance * sh),
               static_cast<float>(follow_height)};
      const Vec3f target{static_cast<float>(follow_pos_.x + follow_lookahead * ch),
                         static_cast<float>(follow_pos_.y + follow_lookahead * sh), 0.05f};
      c.view = Mat4::look_at(c.eye, target, up);
      c.projection = Mat4::perspective(1.0f, aspect, 0.05f, 40.0f);
      break;
    }
    case CameraMode::kOrbit: {
      const double cp = std::cos(orbit_pitch), sp = std::sin(orbit_pitch);
      c.eye = orbit_target + Vec3f{static_cast<float>(orbit_distance * cp * std::cos(orbit_yaw)),
                                   static_cast<float>(orbit_distance * cp * std::sin(orbit_yaw)),
                                   static_cast<float>(orbit_distance * sp)};
      c.view = Mat4::look_at(c.eye, orbit_target, up);
      c.projection = Mat4::perspective(0.9f, aspect, 0.05f, 60.0f);
      break;
    }
    case CameraMode::kTop: {
      // The room plus its walls, centred, filling the viewport's shorter side; x right, y up.
      const float margin = 0.25f;
      const float cx = static_cast<float>(0.5 * room_w_), cy = static_cast<float>(0.5 * room_h_);
      float half_w = static_cast<float>(0.5 * room_w_) + margin;
      float half_h = static_cast<float>(0.5 * room_h_) + margin;
      if (half_w / half_h < aspect)
        half_w = half_h * aspect;
      else
        half_h = half_w / aspect;
      c.eye = {cx, cy, 10.0f};
      c.view = Mat4::look_at(c.eye, {cx, cy, 0.0f}, {0.0f, 1.0f, 0.0f});
      c.projection = Mat4::ortho(-half_w, half_w, -half_h, half_h, 0.1f, 20.0f);
      c.orthographic = true;
      c.forward = {0.0f, 0.0f, -1.0f};
      break;
    }
  }
  if (!c.orthographic) c.forward = normalize(Vec3f{-c.view.at(2, 0), -c.view.at(2, 1), -c.view.at(2, 2)});
  c.view_projection = c.projection * c.view;
  return c;
}

bool project_to_pixel(const CameraMatrices& cam, const Viewport& vp, int image_height, Vec3f p,
                      double& px, double& py) {
  const auto clip = transform(cam.view_projection, p);
  if (clip[3] <= 1e-6f) return false;
  const double nx = clip[0] / clip[3], ny = clip[1] / clip[3];
  px = vp.x + (nx * 0.5 + 0.5) * vp.width;
  const double gl_y = vp.y + (ny * 0.5 + 0.5) * vp.height;
  py = image_height - gl_y;
  return true;
}

}  // namespace aif::render
