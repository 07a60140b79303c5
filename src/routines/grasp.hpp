// The discrete grasp routine of sec 12. Triggered when the object is within `range` and within
// +/- bearing_deg of the heading; then
//   reach:   the robot turns to face the object; the arm extends toward it while it is centred
//            between the fingers, and the base brakes, or closes what the arm cannot reach,
//   close:   the fingers close (still braking),
//   retract: the arm retracts, with the object if it was really between the fingers.
// Whether the object is captured is decided from its true pose when the fingers have closed
// (and only with nothing between the robot and the object);
// a miss opens the fingers, retracts, and blocks new triggers for retry_cooldown steps.
#pragma once

#include "aif/config.hpp"
#include "aif/math.hpp"
#include "aif/plant.hpp"

namespace aif {

struct ArmGeometry;  // world/robot_geometry.hpp: only referred to here

enum class GraspStage { kIdle, kReach, kClose, kRetract };

struct GraspRoutine {
  GraspStage stage = GraspStage::kIdle;
  int step = 0;                // steps done in the current stage
  double arm_extension = 0.0;  // (m)
  double finger_gap = 0.0;     // inner gap (m); set to the open gap at construction
  bool captured = false;       // decided at the end of the close stage
  int cooldown = 0;            // steps before a new trigger is allowed

  bool active() const { return stage != GraspStage::kIdle; }
};

GraspRoutine make_grasp_routine(const GraspConfig& cfg);

// Trigger geometry, sec 12: distance < range and |bearing| <= bearing window.
bool grasp_in_reach(const GraspConfig& cfg, double object_distance, double object_bearing);

// Is the object (centre `object`, cube edge `object_size`) between the fingers of an arm at
// `extension`: at tip_offset (+/- capture_depth) ahead of the tip, and laterally inside the
// open gap?
bool object_between_fingers(const Pose2& pose, Vec2 object, double object_size, double extension,
                            const RobotConfig& robot, const ArmGeometry& arm,
                            const GraspConfig& cfg);

void start_grasp(GraspRoutine& g);

enum class GraspEvent { kNone, kCaptured, kMissed, kFinished };

struct GraspStepResult {
  Command command;
  GraspEvent event = GraspEvent::kNone;
};

// One step of the routine. `state` is the plant state at the start of the step, `model` the
// learned model (used to brake and align), `object` the object's true position, `in_sight`
// whether nothing (a wall, a box) stands between the robot and the object: the fingers
// capture nothing through an obstacle.
GraspStepResult grasp_step(GraspRoutine& g, const Config& cfg, const ArmGeometry& arm,
                           const PlanarState& state, const MotionParams& model, Vec2 object,
                           bool in_sight = true);

// Counts the cooldown down; call once per step when not grasping.
void tick_grasp_cooldown(GraspRoutine& g);

const char* to_string(GraspStage s);

}  // namespace aif
