// The step's bookkeeping, last: what the summary counts (escapes, grasp attempts, path length,
// blocked steps, the object belief's entropy on its stride), the motion trace the failure
// classes read (failure.cpp), and the step count. No stage before it changes any of these.
#include "stages.hpp"

namespace aif::stages {

void account(EpisodeState& s, int step, const RoutineStarts& starts, const Transition& t) {
  EpisodeSummary& sum = s.summary;
  if (starts.grasp) ++sum.grasp_attempts;
  if (starts.escape) ++sum.escapes;
  // A mark of the step's start every kTraceEvery steps: where the robot was, the path and the
  // blocked steps before it, the escapes counting one that started in it.
  if (step % MotionTrace::kTraceEvery == 0) {
    auto& marks = s.trace.marks;
    marks.push_back({step, {t.before.x, t.before.y}, sum.path_length_m, sum.blocked_steps, sum.escapes});
    // Only the newest mark a whole window back is ever read: older ones go (flat memory).
    while (marks.size() >= 2 && marks[1].step <= step - MotionTrace::kWindow)
      marks.erase(marks.begin());
  }
  sum.path_length_m += distance({t.before.x, t.before.y}, {t.after.x, t.after.y});
  if (t.blocked) ++sum.blocked_steps;
  if (s.search && step % kObjectEntropyEvery == 0) sum.object_entropy.push_back(s.search->belief.entropy_bits);
  s.task.step = step + 1;
}

}  // namespace aif::stages
