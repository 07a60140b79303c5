// The object detector of the object search (task.object_known: false, docs/object-search.md;
// ours: in the paper the task wrapper gives the goal's distance and bearing every step, sec 5).
// The object is detected only within task.detection.range of the robot centre, within its field
// of view about the heading, with a clear line of sight through the Bullet world's walls and
// furniture, and then only with probability 1 - miss_probability; a detection reports the
// object's position with Gaussian noise. With false_probability > 0 a step without a detection
// may report one at a random point of the view. All draws come from the episode's own
// detection stream.
#pragma once

#include "aif/config.hpp"
#include "aif/math.hpp"
#include "aif/rng.hpp"
#include "aif/world.hpp"

namespace aif {

// What the detector reports in one step.
struct ObjectDetection {
  bool detected = false;  // something was reported this step
  Vec2 position;          // where it was seen (noisy); meaningful when detected
  // The report came from the object (not a false detection): for the episode's metric
  // (steps_to_detection) only; the agent never reads it.
  bool of_object = false;
};

// Geometry alone: does `object` lie within the detection range and field of view of `pose`?
bool in_detection_view(const DetectionConfig& cfg, const Pose2& pose, Vec2 object);

// Geometry and sight: in view (above) and a clear line of sight through walls and furniture
// from the robot centre to the object's centre, at the object's height.
bool object_detectable(const DetectionConfig& cfg, const Pose2& pose, const ObjectPose& object,
                       const World& world);

// One step of the detector. A held object is not searched for (nothing is reported).
ObjectDetection detect_object(const DetectionConfig& cfg, const Pose2& pose,
                              const ObjectPose& object, bool held, const World& world, Rng& rng);

}  // namespace aif
