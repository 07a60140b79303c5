// One collect-and-return episode: the only place that knows the whole order of the loop of
// sec 14 (observe, infer, decide, act, adapt, switch goal, stop). Everything it drives is a
// stage with its own file; the Episode owns the per-episode state (MuJoCo's mjData idea) and
// reads the constant Config and Scene.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aif/belief.hpp"
#include "aif/commitment.hpp"
#include "aif/config.hpp"
#include "aif/map_metrics.hpp"
#include "aif/observation.hpp"
#include "aif/planner.hpp"
#include "aif/plant.hpp"
#include "aif/rng.hpp"
#include "aif/routines/escape.hpp"
#include "aif/routines/grasp.hpp"
#include "aif/routines/post_pickup.hpp"
#include "aif/routines/progress_monitor.hpp"
#include "aif/scene.hpp"
#include "aif/world.hpp"

namespace aif {

// What happened in one control step (one row of steps.csv).
struct StepRecord {
  int step = 0;
  double t = 0.0;                 // sim time at the start of the step (s)
  const char* phase = "seek";     // seek | return | grasp | post_pickup | escape
  PlanarState state;              // plant state at the start of the step
  Command command;                // clipped command applied
  bool blocked = false;
  std::string policy;             // primitive name, or "<routine>:<stage>"
  bool has_object = false;        // at the start of the step
  Vec2 goal;
  double goal_distance = 0.0;
  double goal_bearing = 0.0;
  double min_ray = 0.0;
  bool touch = false;
  bool planned = false;           // the planner chose this step's command
  int primitive = -1;             // chosen primitive when planned
  const char* commitment = "";    // new | kept | better | unsafe when planned
  std::vector<double> voice_terms;  // weighted terms of the chosen primitive, per voice
  double total = 0.0;             // J of the chosen primitive
  MotionParams model;             // learned model after this step
};

struct CalibrationReport {
  int transitions = 0;          // adaptation steps taken
  int blocked = 0;              // rollout steps that hit geometry (not used)
};

// A one-off fault that happened (faults.* in the config).
struct FaultEvent {
  int step = 0;
  std::string kind;  // plant_change | object_move | kidnap | slip
  Vec2 where;        // new object / robot position (object_move, kidnap, slip)
};

struct EpisodeSummary {
  bool success = false;
  std::string reason;           // "success" | "step_cap" | "running" | "error: <message>"
  int steps = 0;
  double sim_time_s = 0.0;
  // The `step` (steps.csv row) of the step in which the object was captured / home was
  // reached, -1 if never; home_step is the last row, steps - 1.
  int pickup_step = -1;
  int home_step = -1;
  double path_length_m = 0.0;
  int blocked_steps = 0;
  int escapes = 0;
  int grasp_attempts = 0;
  uint64_t seed = 0;
  Vec2 home, object_start;
  double start_heading = 0.0;
  MotionParams plant, model_initial, model_calibrated, model_final;
  MotionParams plant_final;         // differs from plant after a faults.plant_change
  std::vector<FaultEvent> faults;
  bool calibrated = false;
  CalibrationReport calibration;
  MapScore map;
  std::optional<ObjectPose> placed_object;  // where a placed object came to rest
};

// Home and object positions for a seed: the scene's nominal ones jittered by +/- task.jitter,
// redrawn (deterministically) while they would not be valid; and a uniform start heading.
struct EpisodeStart {
  Vec2 home, object;
  double heading = 0.0;
};
EpisodeStart draw_episode_start(const Config& config, const Scene& scene, uint64_t seed);

class Episode {
 public:
  Episode(const Config& config, const Scene& scene, uint64_t seed);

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

  bool done() const { return done_; }
  bool success() const { return summary_.success; }
  EpisodeSummary summary() const;  // with the final model and map scores filled in

  const Config& config() const { return config_; }
  const Scene& scene() const { return scene_; }
  const PlanarState& plant_state() const { return plant_; }
  const Belief& belief() const { return belief_; }
  const Observation& observation() const { return observation_; }
  const std::vector<double>& ray_angles() const { return ray_fan_.angles; }
  const MotionParams& model() const { return model_; }
  Planner& planner() { return planner_; }
  const Planner& planner() const { return planner_; }
  const World& world() const { return world_; }
  const GraspRoutine& grasp() const { return grasp_; }
  const EscapeRoutine& escape() const { return escape_; }
  const CommitmentState& commitment() const { return commitment_; }
  const PostPickupRoutine& post_pickup() const { return post_pickup_; }
  // The true plant now (config.plant.params until a faults.plant_change).
  const MotionParams& plant_params() const { return plant_params_; }
  const std::string& reason() const { return summary_.reason; }
  bool has_object() const { return has_object_; }
  Vec2 home() const { return start_.home; }
  Vec2 goal() const;
  int steps_taken() const { return step_; }

 private:
  // What decides this step when no routine acts.
  struct External {
    Command command;
    std::string policy;
  };
  const StepRecord& advance(const External* external, bool routines);  // the error policy
  const StepRecord& advance_once(const External* external, bool routines);
  void end_with_error(const std::string& message);
  Command decide(StepRecord& rec, const External* external, bool routines);
  Command plan(StepRecord& rec);
  Command plan_random(StepRecord& rec);
  void on_grasp_event(GraspEvent event);
  void place_object();
  void apply_scheduled_faults();
  void perturb_ranges();
  Command perturb_command(Command u);
  // A position `distance` away from `from` in a random direction, clear of walls and boxes by
  // `clearance`; nullopt if 64 directions fail.
  std::optional<Vec2> random_free_position(Vec2 from, double distance, double clearance);

  Config config_;
  Scene scene_;
  uint64_t seed_;
  EpisodeStart start_;  // drawn once from the seed; the world is built around it

  World world_;
  PlanarState plant_;
  Belief belief_;
  Observation observation_;
  RayFan ray_fan_;
  MotionParams model_;
  Planner planner_;
  enum class ControllerKind { kActiveInference, kReactive, kRandom } controller_;
  Rng decision_rng_;  // the random baseline's own stream
  Rng fault_rng_;     // fault injection's own stream (faults never perturb other draws)
  MotionParams plant_params_;  // the true plant now (faults.plant_change alters it)
  int safety_index_ = -1;
  CommitmentState commitment_;
  ProgressMonitor progress_;
  EscapeRoutine escape_;
  GraspRoutine grasp_;
  PostPickupRoutine post_pickup_;
  std::vector<uint8_t> true_map_;

  int blocked_direction_ = 0;  // sign of v_cmd of the last step if it was blocked, else 0
  bool has_object_ = false;
  bool done_ = false;
  int step_ = 0;
  StepRecord record_;
  EpisodeSummary summary_;
};


}  // namespace aif
