#include "goal.hpp"

#include <cmath>

#include "agent/distance_field.hpp"
#include "aif/observation.hpp"

namespace aif {

void GoalVoice::prepare(const PlanningContext& ctx) {
  use_field_ = false;
  start_memo_size_ = 0;
  if (params_.distance != GoalDistance::kField || !ctx.field || !ctx.field->has_sources()) return;
  robot_field_ = ctx.field->distance({ctx.belief.mu.x, ctx.belief.mu.y});
  use_field_ = std::isfinite(robot_field_);
}

double GoalVoice::start_distance(const DistanceField& field, Vec2 p) const {
  // The same position bit for bit gives the same answer; a field question is a search.
  for (int k = 0; k < start_memo_size_; ++k)
    if (start_memo_[k].at.x == p.x && start_memo_[k].at.y == p.y) return start_memo_[k].distance;
  const double d = field.distance(p);
  if (start_memo_size_ < kStartMemo) start_memo_[start_memo_size_++] = {p, d};
  return d;
}

double GoalVoice::score(const Rollout& r, const PlanningContext& ctx) const {
  const PlanarState& first = r.states.front();
  const PlanarState& last = r.states.back();
  if (!use_field_) {
    const double start_dist = distance({first.x, first.y}, ctx.goal);  // (24)
    const double end_dist = distance({last.x, last.y}, ctx.goal);      // (25)
    const double progress = start_dist - end_dist;                      // (26)
    const double heading_error = std::abs(bearing_to(last.pose(), ctx.goal));
    return end_dist - params_.progress_gain * progress + params_.heading_gain * heading_error;
  }
  const DistanceField& f = *ctx.field;
  const double unreached = robot_field_ + kUnreachedPenalty;
  bool collides = false;
  // The rollout's cells are the field's when both grids are one (the navigator's is the
  // belief's): then no position needs dividing by the cell size again.
  const GridGeometry& g = ctx.belief.grid;
  const CellsOn cells(r, g);
  const bool same_grid = f.grid() == g;
  for (size_t h = 0; h < r.states.size() && !collides; ++h) {
    if (same_grid) {
      const RolloutCell c = cells[h];
      collides = !f.passable_cell(c.i, c.j);
    } else {
      collides = !f.passable_at({r.states[h].x, r.states[h].y});
    }
  }
  const auto or_unreached = [&](double d) { return std::isfinite(d) ? d : unreached; };
  const DistanceField::Answer at_end = f.query({last.x, last.y}, lookahead_);
  const double start_dist = or_unreached(start_distance(f, {first.x, first.y}));  // (24) over the map
  const double end_dist = collides ? unreached : or_unreached(at_end.distance);  // (25)
  const double progress = start_dist - end_dist;  // (26)
  const Vec2 way = at_end.direction;
  const double heading_error = std::abs(wrap_angle(std::atan2(way.y, way.x) - last.theta));
  return end_dist - params_.progress_gain * progress + params_.heading_gain * heading_error;
}

}  // namespace aif
