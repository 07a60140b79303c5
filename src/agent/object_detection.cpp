#include "aif/object_detection.hpp"

#include <cmath>

#include "aif/observation.hpp"

namespace aif {

bool in_detection_view(const DetectionConfig& cfg, const Pose2& pose, Vec2 object) {
  if (distance({pose.x, pose.y}, object) > cfg.range) return false;
  return std::abs(bearing_to(pose, object)) <= 0.5 * deg_to_rad(cfg.fov_deg);
}

bool object_detectable(const DetectionConfig& cfg, const Pose2& pose, const ObjectPose& object,
                       const World& world) {
  const Vec2 o{object.x, object.y};
  return in_detection_view(cfg, pose, o) && world.line_of_sight({pose.x, pose.y}, o, object.z);
}

ObjectDetection detect_object(const DetectionConfig& cfg, const Pose2& pose,
                              const ObjectPose& object, bool held, const World& world, Rng& rng) {
  ObjectDetection d;
  if (held) return d;
  // The miss is drawn only for an object in range, view and sight, then the two noise draws:
  // a fixed order, so one seed gives one sequence of reports.
  if (object_detectable(cfg, pose, object, world) && rng.uniform01() >= cfg.miss_probability) {
    d.detected = d.of_object = true;
    d.position = {object.x + cfg.position_sigma * rng.normal(),
                  object.y + cfg.position_sigma * rng.normal()};
    return d;
  }
  if (cfg.false_probability > 0.0 && rng.uniform01() < cfg.false_probability) {
    // Uniform over the view's sector (area-uniform in the radius).
    const double r = cfg.range * std::sqrt(rng.uniform01());
    const double a = pose.theta + deg_to_rad(cfg.fov_deg) * (rng.uniform01() - 0.5);
    d.detected = true;
    d.position = {pose.x + r * std::cos(a), pose.y + r * std::sin(a)};
  }
  return d;
}

}  // namespace aif
