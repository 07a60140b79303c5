// Steps 4-6 of sec 14: who acts this step. A scripted routine starts when it triggers (grasp,
// sec 12; escape, sec 11; post-pickup follows a grasp, task.cpp); a running one acts, otherwise
// the controller: the active-inference planner (sec 8-10) or a baseline, or an outside
// controller's choice.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "controllers/reactive.hpp"
#include "planner/policy_posterior.hpp"
#include "stages.hpp"

namespace aif::stages {

namespace {

// "<routine>:<stage>", the policy label of a routine's step in steps.csv, built once per
// routine from the stage names (every routine has four stages, idle included).
template <class Stage>
std::string_view routine_label(const char* routine, Stage stage) {
  static const std::array<std::string, 4> labels = [routine] {
    std::array<std::string, 4> out;
    for (size_t k = 0; k < out.size(); ++k)
      out[k] = std::string(routine) + ":" + to_string(static_cast<Stage>(k));
    return out;
  }();
  return labels[static_cast<size_t>(stage)];
}

// The object in reach and in sight: nothing between (the gripper does not reach through).
bool object_in_sight(const EpisodeState& s, const World& world, Vec2 goal) {
  return world.line_of_sight({s.plant.x, s.plant.y}, goal, world.object_pose().z);
}

// Sec 12: the grasp triggers with the object within range and the bearing window, in sight,
// once any earlier miss has cooled down, and not while disengaging after a pickup. In the
// object search, only at an object the robot has detected (the goal is then its estimate).
bool grasp_triggers(const EpisodeSetup& setup, const EpisodeState& s, const World& world,
                    Vec2 goal) {
  const bool located = !s.search || s.search->belief.tracking;
  return located && !s.task.has_object && !s.grasp.active() && s.grasp.cooldown == 0 &&
         grasp_in_reach(setup.config.grasp, s.observation.goal_distance,
                        s.observation.goal_bearing) &&
         object_in_sight(s, world, goal) && !s.post_pickup.active();
}

Decision grasp(const EpisodeSetup& setup, EpisodeState& s, const World& world, Vec2 goal) {
  Decision d;
  d.phase = Phase::kGrasp;
  d.routine = true;
  d.policy = routine_label("grasp", s.grasp.stage);
  // Closing, the fingers capture nothing through an obstacle.
  const bool closing = s.grasp.stage == GraspStage::kClose;
  const GraspStepResult r = grasp_step(s.grasp, setup.config, world.arm(), s.plant, s.model,
                                       goal, !closing || object_in_sight(s, world, goal));
  d.command = r.command;
  d.grasp_event = r.event;
  return d;
}

Decision post_pickup(const EpisodeSetup& setup, EpisodeState& s) {
  Decision d;
  d.phase = Phase::kPostPickup;
  d.routine = true;
  d.policy = routine_label("post_pickup", s.post_pickup.stage);
  d.command = post_pickup_step(s.post_pickup, setup.config, s.plant, s.model,
                               bearing_to(s.plant.pose(), setup.start.home));
  if (!s.post_pickup.active()) reset_progress(s.progress);
  return d;
}

Decision escape(const EpisodeSetup& setup, EpisodeState& s) {
  Decision d;
  d.phase = Phase::kEscape;
  d.routine = true;
  d.policy = routine_label("escape", s.escape.stage);
  d.command = escape_step(s.escape, setup.config.escape, setup.ray_fan.angles,
                          s.observation.ranges);
  if (!s.escape.active()) {  // out of the trap: start afresh
    reset_progress(s.progress);
    s.commitment = CommitmentState{};
  }
  return d;
}

// The navigator's field answers the goal voice about the cells the rollouts reach, so its
// search is aimed there: around the robot, as far as the last step's rollouts went. Only the
// work depends on this, never an answer (distance_field.hpp).
void aim_field(DistanceField& field, const Belief& belief, const std::vector<Rollout>& last) {
  double reach = 0.0;
  for (const Rollout& r : last)
    if (!r.states.empty())
      reach = std::max(reach, distance({r.states.front().x, r.states.front().y},
                                       {r.states.back().x, r.states.back().y}));
  field.aim({belief.mu.x, belief.mu.y}, reach);
}

// Sec 9: every primitive rolled out and scored by the voices, under the belief and the
// learned model of this step.
const Evaluation& score_candidates(const EpisodeSetup& setup, EpisodeState& s, Planner& planner,
                                   Vec2 goal) {
  if (s.field) aim_field(*s.field, s.belief, planner.rollouts());
  PlanningContext ctx{s.belief, s.observation, goal, s.task.blocked_direction,
                      s.field ? &*s.field : nullptr};
  // The object search while the object is sought and not yet seen: the epistemic voice values
  // what each rollout would tell about its place.
  if (s.search && !s.task.has_object && !s.search->belief.tracking) {
    ctx.object_belief = &s.search->belief;
    ctx.detection = &setup.config.task.detection;
  }
  return planner.evaluate(ctx, s.model);
}

// Sec 9-10: the candidates scored; commitment keeps the current choice unless a new best is
// clearly better or the current one has become unsafe.
Decision plan(const EpisodeSetup& setup, EpisodeState& s, Planner& planner, Vec2 goal,
              Decision d) {
  const Evaluation& e = score_candidates(setup, s, planner, goal);
  // The proposal: the argmin, or a draw from the posterior (one uniform per planned step, on
  // the selection's own stream, whatever commitment then does with it).
  int proposal = e.best;
  if (setup.config.planner.selection == Selection::kSoftmax)
    proposal = sample_policy(e.q, s.selection_rng.uniform01());
  const CommitmentDecision c = commit(s.commitment, e, setup.config.commitment, proposal);
  const Primitive& p = planner.primitives()[static_cast<size_t>(c.primitive)];
  d.planned = true;
  d.primitive = c.primitive;
  d.policy = p.name;
  d.commitment = c.reason;
  d.command = p.command;
  return d;
}

// The random baseline: a uniformly random primitive, held for commitment.steps steps like
// the planner's choices.
Decision plan_random(const EpisodeSetup& setup, EpisodeState& s, const Planner& planner,
                     Decision d) {
  CommitmentState& c = s.commitment;
  if (c.current < 0 || c.remaining <= 0) {
    c.current = static_cast<int>(s.decision_rng.next_u64() % planner.primitives().size());
    c.remaining = setup.config.commitment.steps;
  }
  --c.remaining;
  const Primitive& p = planner.primitives()[static_cast<size_t>(c.current)];
  d.primitive = c.current;
  d.policy = p.name;
  d.command = p.command;
  return d;
}

}  // namespace

RoutineStarts trigger_routines(const EpisodeSetup& setup, EpisodeState& s, const World& world,
                               bool routines) {
  RoutineStarts started;
  if (!s.grasp.active()) tick_grasp_cooldown(s.grasp);
  if (!routines) return started;
  if (grasp_triggers(setup, s, world, current_goal(setup, s, world))) {
    start_grasp(s.grasp);
    s.escape = EscapeRoutine{};  // the object is in reach: no more need to escape
    started.grasp = true;
  }
  // A running grasp or post-pickup routine holds the robot: no escape from it.
  if (!s.grasp.active() && !s.post_pickup.active() && !s.escape.active() &&
      escape_triggered(s.progress, setup.config.escape, s.observation.min_range,
                       s.task.blocked_direction != 0)) {
    start_escape(s.escape);
    started.escape = true;
  }
  return started;
}

namespace {

// What config.controller decides when no routine acts and no outside choice is given.
Decision controller(const EpisodeSetup& setup, EpisodeState& s, const World& world,
                    Planner& planner, Decision d) {
  const ControllerConfig& c = setup.config.controller;
  switch (c.kind) {
    case ControllerKind::kActiveInference:
      return plan(setup, s, planner, current_goal(setup, s, world), d);
    case ControllerKind::kRandom: return plan_random(setup, s, planner, d);
    case ControllerKind::kReactive:
    case ControllerKind::kFrontier:  // its goal (the frontier's waypoint) is set by choose_goal
    case ControllerKind::kCoverage:  // its goal (the sweep's waypoint) is set by choose_goal
      d.policy = kControllerKindWords[static_cast<size_t>(c.kind)];  // the controller's word
      d.command = reactive_command(c, setup.config.sensing, setup.ray_fan, s.observation);
      return d;
  }
  return d;
}

}  // namespace

Decision decide(const EpisodeSetup& setup, EpisodeState& s, const World& world,
                Planner& planner, const ExternalChoice* external, bool routines, bool observer) {
  Decision d;
  d.phase = s.task.has_object ? Phase::kReturn : Phase::kSeek;
  const bool routine_acts =
      (!external || routines) && (s.grasp.active() || s.post_pickup.active() || s.escape.active());
  if (routine_acts) {
    if (s.grasp.active()) return grasp(setup, s, world, current_goal(setup, s, world));
    if (s.post_pickup.active()) return post_pickup(setup, s);
    return escape(setup, s);
  }
  if (external) {
    d.policy = external->policy;
    d.command = external->command;
    d.primitive = external->primitive;
  } else {
    d = controller(setup, s, world, planner, d);
  }
  // The planner as an observer of a choice it did not make: the candidates scored as it would
  // have scored them, before the plant moves. Nothing of the state but the planner's workspace
  // (and the navigator field's aim, which changes its work, never an answer) is touched.
  if (observer && !d.planned) {
    score_candidates(setup, s, planner, current_goal(setup, s, world));
    d.observed = true;
  }
  return d;
}

}  // namespace aif::stages
