// The goal of the step and the progress toward it. The task wrapper's goal cue (sec 5, 13)
// is the goal, except while seeking in the object search (docs/object-search.md): then the
// belief gives it, as its estimate once the object has been seen, else as the point to search
// next (the frontier and coverage baselines: their waypoint). The progress monitor of sec 11
// sees the goal distance, and the navigator's distance field (distance_field.hpp) follows the
// map and the goal.
#include <optional>
#include <vector>

#include "controllers/coverage.hpp"
#include "controllers/frontier.hpp"
#include "stages.hpp"

namespace aif::stages {

namespace {

// The frontier baseline: frontiers nearer than this (m of cost-to-go) are passed over (one the
// robot stands at and cannot resolve would hold it), and it (and the coverage baseline) steers
// toward the point of the path this far ahead.
constexpr double kFrontierMinDistance = 0.3;
constexpr double kFrontierLookahead = 0.6;

// The object search's goal: the estimate once the object has been seen, else the search goal.
Vec2 search_goal(const EpisodeSetup& setup, EpisodeState& s) {
  const Config& cfg = setup.config;
  ObjectSearch& search = *s.search;
  ObjectBelief& b = search.belief;
  if (b.tracking) {
    search.goal = b.estimate;
    search.searching = false;
  } else {
    const Vec2 robot{s.plant.x, s.plant.y};
    search.reach.reset(s.belief, robot);
    const std::vector<double> reach = search.reach.values();
    // The frontier baseline: toward the nearest frontier; the coverage baseline: toward the
    // sweep's waypoint; both along the field's path to it.
    std::optional<int> target;
    if (cfg.controller.kind == ControllerKind::kFrontier)
      target = nearest_frontier(s.belief, reach, kFrontierMinDistance);
    else if (cfg.controller.kind == ControllerKind::kCoverage) {
      if (search.sweep.waypoints.empty())
        search.sweep.waypoints = boustrophedon_waypoints(b.grid, cfg.controller.coverage_spacing);
      target = advance_coverage(search.sweep, b.grid, reach, robot, cfg.controller);
    }
    const std::optional<Vec2> previous =
        search.searching ? std::optional<Vec2>(search.goal) : std::nullopt;
    search.goal = target ? frontier_waypoint(b.grid, reach, *target, kFrontierLookahead)
                         : choose_search_goal(b, reach, robot, cfg.task.search, previous);
    search.searching = !target;
  }
  return search.goal;
}

}  // namespace

Vec2 choose_goal(const EpisodeSetup& setup, EpisodeState& s, Vec2 cue) {
  if (!s.search || s.task.has_object) return cue;
  const Vec2 goal = search_goal(setup, s);
  s.observation.goal_distance = distance({s.plant.x, s.plant.y}, goal);
  s.observation.goal_bearing = bearing_to(s.plant.pose(), goal);
  return goal;
}

void monitor_progress(const EpisodeSetup& setup, EpisodeState& s, Vec2 goal) {
  const Config& cfg = setup.config;
  update_progress(s.progress, cfg.escape, s.observation.goal_distance, s.observation.touch,
                  s.task.blocked_direction != 0);
  // The navigator's cost-to-go follows the map and the goal: its costs every step (so what is
  // blocked is always current), its values every navigation.repair_interval steps (repaired,
  // not recomputed), and at once when the goal moves. Not while grasping or disengaging: the
  // planner does not run then, and the object, the goal, moves with the fingers; the map's
  // changes wait in the journal.
  const bool planner_idle = s.grasp.active() || s.post_pickup.active();
  const PartTimer timer(s.profile, StepPart::kField);
  if (s.field && !planner_idle && s.field->follow(s.belief, goal, cfg.navigation.goal_move) &&
      s.task.step % cfg.navigation.repair_interval == 0)
    s.field->repair();
}

}  // namespace aif::stages
