// Step 3 of sec 14: the belief takes in the observation. Pose is observed and velocity
// low-pass filtered (sec 6.1), the scan updates occupancy and uncertainty (6.2-6.3), the
// current cell is visited (6.4); the progress monitor of sec 11 sees the new goal distance.
// Beyond the paper: the navigator's distance field over the map (distance_field.hpp), and in
// the object search the belief over the object's place, which gives the goal while seeking
// (object_belief.hpp, docs/object-search.md).
#include <optional>
#include <vector>

#include "aif/controllers/coverage.hpp"
#include "aif/controllers/frontier.hpp"
#include "stages.hpp"

namespace aif::stages {

namespace {

// The frontier baseline: frontiers nearer than this (m of cost-to-go) are passed over (one the
// robot stands at and cannot resolve would hold it), and it (and the coverage baseline) steers
// toward the point of the path this far ahead.
constexpr double kFrontierMinDistance = 0.3;
constexpr double kFrontierLookahead = 0.6;

// The object search's belief takes in the detector's report, and gives the goal: the estimate
// once the object has been seen, else the search goal.
Vec2 search_goal(const EpisodeSetup& setup, EpisodeState& s) {
  const Config& cfg = setup.config;
  ObjectSearch& search = *s.search;
  ObjectBelief& b = search.belief;
  const DetectionConfig& det = cfg.task.detection;
  predict_object_belief(b, cfg.task.search.move_probability);
  visible_cells(b.grid, det, s.plant.pose(), setup.ray_fan, s.observation.ranges,
                0.5 * cfg.object.size, cfg.robot.radius, b.visible);
  if (search.detection.detected)
    update_with_detection(b, search.detection.position, b.visible.size(), det);
  else
    update_without_detection(b, b.visible, det.miss_probability);
  update_estimate(b, search.detection, b.visible, det);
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

Vec2 infer(const EpisodeSetup& setup, EpisodeState& s, Vec2 goal) {
  const Config& cfg = setup.config;
  update_state_belief(s.belief, s.plant, cfg.belief.velocity_keep);
  {
    const PartTimer timer(s.profile, StepPart::kMap);
    integrate_scan(s.belief, cfg.map, s.plant.pose(), setup.ray_fan, s.observation.ranges,
                   cfg.sensing.range);
    update_visits(s.belief, cfg.map, {s.plant.x, s.plant.y});
  }
  // Seeking in the object search, the goal cue is the belief's goal of this step.
  if (s.search && !s.task.has_object) {
    goal = search_goal(setup, s);
    s.observation.goal_distance = distance({s.plant.x, s.plant.y}, goal);
    s.observation.goal_bearing = bearing_to(s.plant.pose(), goal);
  }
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
  return goal;
}

}  // namespace aif::stages
