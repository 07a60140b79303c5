// One collect-and-return episode: the only place that knows the whole order of the loop of
// sec 14. A step is a short sequence of named stages (src/episode/stages.hpp), each in its own
// file, over the episode's constant setup (episode_setup.hpp) and its mutable state (the
// library's own, src/episode/episode_state.hpp, read through the accessors below).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/belief.hpp"
#include "aif/episode_setup.hpp"
#include "aif/plant.hpp"
#include "aif/episode_summary.hpp"
#include "aif/planner.hpp"
#include "aif/scene.hpp"
#include "aif/step_record.hpp"
#include "aif/world.hpp"

namespace aif {

struct EpisodeState;  // src/episode/episode_state.hpp
struct ObjectBelief;
struct GraspRoutine;
struct EscapeRoutine;
struct PostPickupRoutine;
struct CommitmentState;
struct StepProfile;

class Episode {
 public:
  Episode(const Config& config, const Scene& scene, uint64_t seed);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  // Sec 7.2: seed states x canonical actions, short rollouts checked against the Bullet world,
  // each observed transition used to adapt the model. The robot ends where it started.
  void calibrate();

  // One control step of the loop; returns its record (valid until the next step). Once done()
  // a step does nothing and returns the last record.
  //
  // If a step throws (a Python voice raising, a bad score), the episode ends there: done()
  // becomes true, reason() "error: <first line of the message>", and the exception propagates.
  // The failed step is not counted (steps_taken() is unchanged) and, since later steps do
  // nothing, what it had already applied to the belief is never applied twice. The same holds
  // for step_with and step_primitive.
  const StepRecord& step();

  // One step where an outside controller decides instead of config.controller: the command
  // (or primitive) goes through the same clip, plant, Bullet world, sensing and belief. With
  // `routines` the scripted grasp, post-pickup and escape routines still take over when they
  // trigger, exactly as for the built-in controllers.
  const StepRecord& step_with(Command u, bool routines = true);
  const StepRecord& step_primitive(const std::string& name, bool routines = true);

  // Calibrates (if config.calibration.enabled) and steps until done.
  void run();

  // The planner as an observer: with it on, every later step that no routine takes and the
  // planner does not choose (an outside choice, a baseline's command) still has its candidates
  // scored, as the planner would have scored them at that step (planner().last_evaluation(),
  // StepRecord::observed). What the episode does is unchanged; `aif fit` reads the scores to
  // fit the choice that was made.
  void set_observer(bool on) { observer_ = on; }
  bool observer() const { return observer_; }

  bool done() const;
  // Adds the wall-clock time of each part of every later step to `profile` (nullptr: stop).
  // It must outlive the steps it times. Timing never changes what the episode does.
  void set_profile(StepProfile* profile);
  bool success() const;
  EpisodeSummary summary() const;  // with the final model and map scores filled in

  const EpisodeSetup& setup() const { return setup_; }
  // The changing half, for the library's own code (its type is in src/episode/).
  const EpisodeState& state() const { return *state_; }
  const Config& config() const { return setup_.config; }
  const Scene& scene() const { return setup_.scene; }
  uint64_t seed() const { return setup_.seed; }
  const PlanarState& plant_state() const;
  const Belief& belief() const;
  const Observation& observation() const;
  const std::vector<double>& ray_angles() const { return setup_.ray_fan.angles; }
  const RayFan& ray_fan() const { return setup_.ray_fan; }
  const MotionParams& model() const;
  Planner& planner() { return planner_; }
  const Planner& planner() const { return planner_; }
  const World& world() const { return world_; }
  const GraspRoutine& grasp() const;
  const EscapeRoutine& escape() const;
  const CommitmentState& commitment() const;
  const PostPickupRoutine& post_pickup() const;
  // The true plant now (config.plant.params until a faults.plant_change).
  const MotionParams& plant_params() const;
  // The object search's belief over the object's place (task.object_known false), else null.
  const ObjectBelief* object_belief() const;
  bool calibrated() const;  // calibrate() has run
  std::string reason() const;
  bool has_object() const;
  Vec2 home() const { return setup_.start.home; }
  Vec2 goal() const;
  int steps_taken() const;

 private:
  // What decides this step when no routine acts: an outside controller's command.
  struct External {
    Command command;
    int primitive = -1;  // step_primitive's choice, else -1
  };
  const StepRecord& advance(const External* external, bool routines);  // the error policy
  const StepRecord& advance_once(const External* external, bool routines);
  void end_with_error(const std::string& message);

  EpisodeSetup setup_;  // constant once built
  World world_;         // the Bullet world (changes with the state)
  Planner planner_;     // primitives, voices and their scores (a workspace of the decide stage)
  std::unique_ptr<EpisodeState> state_;
  StepRecord record_;
  bool observer_ = false;
};

}  // namespace aif
