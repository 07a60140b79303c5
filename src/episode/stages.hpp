// The stages of one control step (sec 14), in the order Episode::advance_once runs them:
//
//   inject_faults     scheduled one-off faults (faults.cpp; before the robot senses)
//   observe           1-2. rays from the world (world.rays), the goal cue of the task wrapper
//                          (sec 5); in the object search the detector's report
//   infer             3.   state belief, occupancy, uncertainty, visits (sec 6); in the object
//                          search the belief over the object's place
//   choose_goal       3.   the goal of the step: the goal cue, or seeking in the object search
//                          the belief's estimate, the search goal or a baseline's waypoint
//   monitor_progress  3.   progress toward the goal (sec 11); the navigator's field follows it
//   trigger_routines  4-6. a scripted routine (grasp, sec 12; escape, sec 11) starts
//   decide            4-6. the running routine (grasp, post-pickup, escape) or the controller
//   act               7.   the plant (sec 4.1), accepted only if Bullet finds the motion free (4.2)
//   adapt             8.   the learned model from the observed transition (sec 7.1)
//   switch_goal       9.   the object captured: the goal becomes home (sec 13)
//   check_done        10.  home with the object, or the step cap
//   place_object           with task.place_at_home, the object set down at home after success
//   account                the step counted: summary counters, the motion trace, the step count
//
// Each stage takes the constant setup, the mutable state and what else it needs, and returns
// what the step's record shows; the loop fills the record in one place. Internal to the
// library: the public face is Episode.
#pragma once

#include <string_view>

#include "episode/episode_state.hpp"
#include "aif/phase.hpp"
#include "aif/planner.hpp"
#include "aif/world.hpp"

namespace aif::stages {

// What the task wrapper says the goal is now (sec 13): the object, or home once it is held.
Vec2 current_goal(const EpisodeSetup& setup, const EpisodeState& state, const World& world);

// ---- faults.cpp: fault injection (faults.*), on the episode's own random stream ----

// The one-off faults scheduled for this step (plant change, object move, kidnap, slip).
void inject_faults(const EpisodeSetup& setup, EpisodeState& state, World& world);
// Ray noise and dropout on the measured ranges.
void perturb_ranges(const FaultsConfig& faults, double range, Rng& rng, std::vector<double>& ranges);
// Actuator noise on the command the plant receives (the agent believes it sent `u`).
Command perturb_command(const Config& config, Rng& rng, Command u);

// ---- observe.cpp ----

// Casts the rays and completes the observation tuple; returns the goal it was taken for.
Vec2 observe(const EpisodeSetup& setup, EpisodeState& state, const World& world);

// ---- infer.cpp ----

// The belief takes in the observation: pose and velocity, the scan, the visit, and in the
// object search the detector's report.
void infer(const EpisodeSetup& setup, EpisodeState& state);

// ---- goal.cpp ----

// `cue` is the goal observe() took the goal cue for. Returns the goal of the step: that one, or
// seeking in the object search the goal the belief gives (the goal cue is then completed here):
// its estimate once the object is seen, else the frontier or coverage baseline's waypoint, or
// the search goal.
Vec2 choose_goal(const EpisodeSetup& setup, EpisodeState& state, Vec2 cue);

// The progress monitor (sec 11) sees the goal distance; the navigator's distance field (if
// any) follows the map and the goal.
void monitor_progress(const EpisodeSetup& setup, EpisodeState& state, Vec2 goal);

// ---- decide.cpp ----

// An outside controller's choice for this step (step_with / step_primitive).
struct ExternalChoice {
  Command command;
  std::string_view policy;  // "external", or the primitive's name
  int primitive = -1;       // step_primitive's choice, else -1
};

// The routines that started this step (account counts them).
struct RoutineStarts {
  bool grasp = false;
  bool escape = false;
};

// Ticks the grasp's cooldown, then (with `routines`) starts the grasp when the object is in
// reach and in sight (sec 12), or the escape when the progress monitor says trapped (sec 11).
RoutineStarts trigger_routines(const EpisodeSetup& setup, EpisodeState& state, const World& world,
                               bool routines);

struct Decision {
  Command command;                // before the plant's clip
  Phase phase = Phase::kSeek;
  std::string_view policy;        // primitive name or routine label (static or planner-owned)
  bool routine = false;           // a scripted routine (grasp, post-pickup, escape) acted
  bool planned = false;           // the active-inference planner chose
  bool observed = false;          // the planner scored the candidates of another's choice
  int primitive = -1;             // the chosen primitive (planner, random baseline, outside)
  CommitmentReason commitment = CommitmentReason::kNone;
  GraspEvent grasp_event = GraspEvent::kNone;
};

// Who acts: the running routine, else `external` (null: config.controller decides). With
// `routines` false the outside choice acts even while a routine runs (only with `external`).
// With `observer`, a step no routine takes and the planner does not choose still has its
// candidates scored (planner.last_evaluation()), for fitting the choice that was made.
Decision decide(const EpisodeSetup& setup, EpisodeState& state, const World& world,
                Planner& planner, const ExternalChoice* external, bool routines, bool observer);

// ---- act.cpp ----

struct Transition {
  PlanarState before, after;
  Command command;  // the clipped command the agent sent (and adapts on)
  bool blocked = false;
};

// Applies the grasp's capture to the world, runs the plant and the collision check, moves the
// robot's bodies and steps Bullet.
Transition act(const EpisodeSetup& setup, EpisodeState& state, World& world, Command command,
               GraspEvent grasp_event);

// ---- adapt.cpp ----

void adapt(const EpisodeSetup& setup, EpisodeState& state, const Transition& transition);

// ---- task.cpp: sec 13 ----

// The grasp's events change the task: a capture makes home the goal, the end of a successful
// grasp starts the post-pickup routine. `step` is the row of the step that caused them.
void switch_goal(EpisodeState& state, GraspEvent event, int step);

// Ends the episode in success at home with the object, or at the step cap when `step` (this
// step's row) is the last one task.max_steps allows.
void check_done(const EpisodeSetup& setup, EpisodeState& state, int step);

// After success with task.place_at_home: the arm lowers, the fingers open and Bullet drops the
// object at home, simulated until it rests (bounded).
void place_object(const EpisodeSetup& setup, EpisodeState& state, World& world);

// ---- account.cpp ----

// Counts the step `step` into the summary and the motion trace (the routines it started, the
// path and the blocked step of its transition, the object belief's entropy on the stride) and
// advances the step count. The trace marks the step's start, as the failure classes read it.
void account(EpisodeState& state, int step, const RoutineStarts& starts, const Transition& transition);

// ---- failure.cpp: how an episode that did not succeed ended ----

RecentMotion recent_motion(const MotionTrace& trace, const EpisodeState& state);
FailureClass classify_failure(const EpisodeSummary& summary, const Config& config);

// ---- calibrate.cpp: sec 7.2 ----

void calibrate(const EpisodeSetup& setup, EpisodeState& state, const World& world,
               const std::vector<Primitive>& primitives);

}  // namespace aif::stages
