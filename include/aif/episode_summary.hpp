// What an episode reports when it ends (summary.json, episodes.jsonl): outcome, counters, the
// plant and the learned model at each milestone, the faults that fired, the map's quality.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/map_metrics.hpp"
#include "aif/math.hpp"
#include "aif/world.hpp"

namespace aif {

struct CalibrationReport {
  int transitions = 0;          // adaptation steps taken
  int blocked = 0;              // rollout steps that hit geometry (not used)
};

// The one-off faults of faults.* in the config.
enum class FaultKind { kPlantChange, kObjectMove, kKidnap, kSlip };
const char* to_string(FaultKind k);  // plant_change | object_move | kidnap | slip

// A one-off fault that happened.
struct FaultEvent {
  int step = 0;
  FaultKind kind = FaultKind::kPlantChange;
  Vec2 where;        // new object / robot position (object_move, kidnap, slip); the robot
                     // for plant_change
};

// How an episode ended, or that it is still running: summary.json's `reason` is its word
// (running | success | step_cap | error: <message>).
enum class EndReason {
  kRunning,  // no end yet
  kSuccess,  // home with the object (sec 13)
  kStepCap,  // task.max_steps taken
  kError,    // a step raised (EpisodeSummary::error says what)
};

// How an episode ended, when it did not succeed (failure.cpp says how each is told apart).
enum class FailureClass {
  kNone,             // a success
  kError,            // a step raised (reason "error: ...")
  kGraspFailed,      // reached the object, never captured it
  kStuckBlocked,     // pressing against an obstacle at the end (often one the rays never saw)
  kTrapped,          // escapes without getting out: a local minimum of the objective
  kOscillating,      // moving a lot at the end without getting anywhere
  kTimeout,          // still making its way when the step cap came
};
const char* to_string(FailureClass f);  // "" for kNone, else grasp_failed, stuck_blocked, ...

// The last stretch of an episode (up to 300 steps), for the failure classes.
struct RecentMotion {
  int steps = 0;
  double displacement_m = 0.0;  // straight-line distance between the stretch's ends
  double path_m = 0.0;          // distance travelled in it
  int blocked_steps = 0;
  int escapes = 0;
};

// The stride of EpisodeSummary::object_entropy (steps).
inline constexpr int kObjectEntropyEvery = 10;

struct EpisodeSummary {
  bool success = false;
  EndReason end = EndReason::kRunning;
  std::string error;            // with EndReason::kError: the exception's first line
  // summary.json's reason: "running" | "success" | "step_cap" | "error: <error>"
  std::string reason() const;
  int steps = 0;
  double sim_time_s = 0.0;
  // The `step` (steps.csv row) of the step in which the object was captured / home was
  // reached, -1 if never; home_step is the last row, steps - 1.
  int pickup_step = -1;
  int home_step = -1;
  // With task.object_known false: the step (steps.csv row) in which the detector first
  // reported the object itself, -1 if never or when the object's place was given.
  int detection_step = -1;
  // With task.object_known false: the entropy (bits) of the belief over the object's place
  // after steps.csv rows 0, kObjectEntropyEvery, 2 kObjectEntropyEvery, ... and, last, after
  // the last row: entry k is row min(k kObjectEntropyEvery, steps - 1). Every tenth step, not
  // every one, so `aif eval` can keep it per episode in one episodes.jsonl line (the report's
  // entropy plot); empty when the place was given.
  std::vector<double> object_entropy;
  double path_length_m = 0.0;
  int blocked_steps = 0;
  int escapes = 0;
  int grasp_attempts = 0;
  uint64_t seed = 0;
  Vec2 home, object_start;
  double start_heading = 0.0;
  MotionParams plant, model_initial, model_calibrated, model_final;
  MotionParams plant_final;         // differs from plant after a faults.plant_change
  std::vector<FaultEvent> faults;
  bool calibrated = false;
  CalibrationReport calibration;
  MapScore map;
  std::optional<ObjectPose> placed_object;  // where a placed object came to rest
  // How it ended: where, holding the object or not, the closest it came to the object while
  // seeking it, the last stretch, and (failures) the class.
  Vec2 final_position;
  bool ended_with_object = false;
  double closest_to_object_m = 0.0;
  RecentMotion recent;
  FailureClass failure = FailureClass::kNone;
};

}  // namespace aif
