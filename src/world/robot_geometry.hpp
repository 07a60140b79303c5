// Where the arm, the fingers and a held object are, given the planar pose, the arm extension and
// the finger gap (sec 3, sec 12). Shared by the Bullet world (to place the bodies), the grasp
// routine (to test capture) and the viewer.
#pragma once

#include "aif/config.hpp"
#include "aif/math.hpp"

namespace aif {

struct ArmGeometry {
  double base_x = 0.12;      // arm root, robot frame, ahead of the centre (m)
  double stub = 0.04;        // tip sits radius + stub ahead of the centre when retracted (m)
  double width = 0.035;      // arm cross-section (m)
  double z = 0.05;           // arm and finger centre height (m)
  double finger_length = 0.08;    // along the heading, from the tip forward (m)
  double finger_thickness = 0.015;
  double finger_height = 0.05;
};

// Tip distance ahead of the robot centre (robot frame x) for an extension in [0, max].
inline double tip_forward(const RobotConfig& robot, const ArmGeometry& arm, double extension) {
  return robot.radius + arm.stub + extension;
}

// Robot-frame -> world-frame.
// ... with c = cos(pose.theta), s = sin(pose.theta) given (several points of one pose).
inline Vec2 to_world(const Pose2& pose, double c, double s, double fx, double fy) {
  return {pose.x + c * fx - s * fy, pose.y + s * fx + c * fy};
}
inline Vec2 to_world(const Pose2& pose, double fx, double fy) {
  return to_world(pose, std::cos(pose.theta), std::sin(pose.theta), fx, fy);
}

// World-frame -> robot-frame.
inline Vec2 to_robot(const Pose2& pose, Vec2 p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double dx = p.x - pose.x, dy = p.y - pose.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

// Held object's centre: tip + tip_offset along the heading, sec 12.
inline Vec2 held_object_position(const Pose2& pose, const RobotConfig& robot, const ArmGeometry& arm,
                                 double extension, double tip_offset) {
  return to_world(pose, tip_forward(robot, arm, extension) + tip_offset, 0.0);
}

}  // namespace aif
