#include "goal.hpp"

#include <cmath>

#include "aif/observation.hpp"

namespace aif {

double GoalVoice::score(const Rollout& r, const PlanningContext& ctx) const {
  const PlanarState& first = r.states.front();
  const PlanarState& last = r.states.back();
  const double start_dist = distance({first.x, first.y}, ctx.goal);  // (24)
  const double end_dist = distance({last.x, last.y}, ctx.goal);      // (25)
  const double progress = start_dist - end_dist;                      // (26)
  const double heading_error = std::abs(bearing_to(last.pose(), ctx.goal));
  return end_dist - params_.progress_gain * progress + params_.heading_gain * heading_error;
}

}  // namespace aif
