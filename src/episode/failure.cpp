// Why an episode failed, from how it ended (EpisodeSummary): the classes of FailureClass, told
// apart in this order, the first that fits:
//   error          a step raised;
//   grasp_failed   never picked up, though the robot came within grasp.range + 0.1 m of the
//                  object and tried at least once;
//   stuck_blocked  in the last stretch (300 steps) at least a quarter of the steps blocked:
//                  pressing against an obstacle, usually one behind the ray fan;
//   trapped        in the last stretch at least two escapes, and the robot ended within 1 m
//                  of where the stretch began: the objective's local minimum holds it;
//   oscillating    in the last stretch at least 2 m travelled but less than 0.5 m gained;
//   timeout        none of these: still on its way when the step cap came.
#include <string>

#include "aif/episode_summary.hpp"
#include "stages.hpp"

namespace aif {

std::string EpisodeSummary::reason() const {
  switch (end) {
    case EndReason::kRunning: return "running";
    case EndReason::kSuccess: return "success";
    case EndReason::kStepCap: return "step_cap";
    case EndReason::kError: return "error: " + error;
  }
  return "?";
}

const char* to_string(FailureClass f) {
  switch (f) {
    case FailureClass::kNone: return "";
    case FailureClass::kError: return "error";
    case FailureClass::kGraspFailed: return "grasp_failed";
    case FailureClass::kStuckBlocked: return "stuck_blocked";
    case FailureClass::kTrapped: return "trapped";
    case FailureClass::kOscillating: return "oscillating";
    case FailureClass::kTimeout: return "timeout";
  }
  return "?";
}

namespace stages {

RecentMotion recent_motion(const MotionTrace& trace, const EpisodeState& s) {
  RecentMotion r;
  if (trace.marks.empty()) return r;
  // The latest mark at least kWindow steps before the end, or the first one.
  const MotionTrace::Mark* from = &trace.marks.front();
  for (const MotionTrace::Mark& m : trace.marks)
    if (m.step <= s.task.step - MotionTrace::kWindow) from = &m;
  r.steps = s.task.step - from->step;
  r.displacement_m = distance(from->position, {s.plant.x, s.plant.y});
  r.path_m = s.summary.path_length_m - from->path_m;
  r.blocked_steps = s.summary.blocked_steps - from->blocked_steps;
  r.escapes = s.summary.escapes - from->escapes;
  return r;
}

FailureClass classify_failure(const EpisodeSummary& s, const Config& cfg) {
  if (s.success) return FailureClass::kNone;
  if (s.end == EndReason::kError) return FailureClass::kError;
  if (s.pickup_step < 0 && s.grasp_attempts > 0 &&
      s.closest_to_object_m <= cfg.grasp.range + 0.1)
    return FailureClass::kGraspFailed;
  const RecentMotion& r = s.recent;
  if (r.steps > 0 && r.blocked_steps * 4 >= r.steps) return FailureClass::kStuckBlocked;
  if (r.escapes >= 2 && r.displacement_m < 1.0) return FailureClass::kTrapped;
  if (r.path_m >= 2.0 && r.displacement_m < 0.5) return FailureClass::kOscillating;
  return FailureClass::kTimeout;
}

}  // namespace stages
}  // namespace aif
