// The stages of one control step (sec 14), in the order Episode::advance_once runs them:
//
//   inject_faults  scheduled one-off faults (faults.cpp; before the robot senses)
//   observe        1-2. rays from the world (world.rays), the goal cue of the task wrapper (sec 5)
//   infer          3.   state belief, occupancy, uncertainty, visits (sec 6); progress (sec 11);
//                       in the object search the belief over the object's place and the goal
//   decide         4-6. a scripted routine (grasp, post-pickup, escape) or the controller
//   act            7.   the plant (sec 4.1), accepted only if Bullet finds the motion free (4.2)
//   adapt          8.   the learned model from the observed transition (sec 7.1)
//   switch_goal    9.   the object captured: the goal becomes home (sec 13)
//   check_done     10.  home with the object, or the step cap
//
// Each stage takes the constant setup, the mutable state and what else it needs, and returns
// what the step's record shows; the loop fills the record in one place. Internal to the
// library: the public face is Episode.
#pragma once

#include <string_view>

#include "aif/episode_state.hpp"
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

// `goal` is what observe() took the goal cue for. Returns the goal of the step: that one, or in
// the object search while seeking the goal the belief gives (the goal cue is then completed
// here). The distance field (if any) follows it.
Vec2 infer(const EpisodeSetup& setup, EpisodeState& state, Vec2 goal);

// ---- decide.cpp ----

// An outside controller's choice for this step (step_with / step_primitive).
struct ExternalChoice {
  Command command;
  std::string_view policy;  // "external", or the primitive's name
};

struct Decision {
  Command command;                // before the plant's clip
  Phase phase = Phase::kSeek;
  std::string_view policy;        // primitive name or routine label (static or planner-owned)
  bool planned = false;           // the active-inference planner chose
  int primitive = -1;             // the chosen primitive (planner or random baseline)
  CommitmentReason commitment = CommitmentReason::kNone;
  GraspEvent grasp_event = GraspEvent::kNone;
};

// `external` null: config.controller decides when no routine acts. `routines` false: the
// outside choice acts even when a routine would (only with `external`).
Decision decide(const EpisodeSetup& setup, EpisodeState& state, const World& world,
                Planner& planner, const ExternalChoice* external, bool routines);

// ---- act.cpp ----

struct Transition {
  PlanarState before, after;
  Command command;  // the clipped command the agent sent (and adapts on)
  bool blocked = false;
};

// Applies the grasp's capture to the world, runs the plant and the collision check, moves the
// robot's bodies and steps Bullet; counts path length and blocked steps.
Transition act(const EpisodeSetup& setup, EpisodeState& state, World& world, Command command,
               GraspEvent grasp_event);

// ---- adapt.cpp ----

void adapt(const EpisodeSetup& setup, EpisodeState& state, const Transition& transition);

// ---- task.cpp: sec 13 ----

// The grasp's events change the task: a capture makes home the goal, the end of a successful
// grasp starts the post-pickup routine. `step` is the row of the step that caused them.
void switch_goal(EpisodeState& state, GraspEvent event, int step);

// Success at home with the object (placing it if task.place_at_home), or the step cap.
void check_done(const EpisodeSetup& setup, EpisodeState& state, World& world, int step);

// ---- failure.cpp: how an episode that did not succeed ended ----

RecentMotion recent_motion(const MotionTrace& trace, const EpisodeState& state);
FailureClass classify_failure(const EpisodeSummary& summary, const Config& config);

// ---- calibrate.cpp: sec 7.2 ----

void calibrate(const EpisodeSetup& setup, EpisodeState& state, const World& world,
               const std::vector<Primitive>& primitives);

}  // namespace aif::stages
