// The two halves of an episode, after MuJoCo's mjModel / mjData split:
//   EpisodeSetup  what is fixed for the episode: config, scene, seed, the drawn start, the ray
//                 fan and the true occupancy the map is scored against;
//   EpisodeState  everything the step changes: plant, belief, learned model, the routines and
//                 the commitment, the task (sec 13), the counters of the summary, the random
//                 streams.
// EpisodeSetup is public (include/aif/episode_setup.hpp); EpisodeState is the library's own:
// Episode holds it behind a pointer and the front ends read it through Episode's accessors.
// The stages of the step (src/episode/stages.hpp) take (const EpisodeSetup&, EpisodeState&)
// and the Bullet world, so what each may change shows in its signature.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "aif/belief.hpp"
#include "aif/config.hpp"
#include "aif/episode_setup.hpp"
#include "aif/episode_summary.hpp"
#include "aif/object_belief.hpp"
#include "aif/object_detection.hpp"
#include "aif/observation.hpp"
#include "aif/plant.hpp"
#include "aif/rng.hpp"
#include "aif/scene.hpp"
#include "aif/step_profile.hpp"

#include "agent/distance_field.hpp"
#include "controllers/coverage.hpp"
#include "planner/commitment.hpp"
#include "routines/escape.hpp"
#include "routines/grasp.hpp"
#include "routines/post_pickup.hpp"
#include "routines/progress_monitor.hpp"

namespace aif {

// The task of sec 13 and the loop's own bookkeeping.
struct TaskState {
  bool has_object = false;     // the goal is home (sec 13)
  bool done = false;
  int step = 0;                // steps taken
  int blocked_direction = 0;   // sign of v_cmd of the last step if the plant blocked it, else 0
  bool slipped = false;        // faults.slip_step has fired (it fires once)
};

// Where the robot was every kTraceEvery steps, with the counters then: the summary's last
// stretch (RecentMotion) is read from it.
struct MotionTrace {
  static constexpr int kTraceEvery = 50;
  static constexpr int kWindow = 300;
  struct Mark {
    int step = 0;
    Vec2 position;
    double path_m = 0.0;
    int blocked_steps = 0;
    int escapes = 0;
  };
  std::vector<Mark> marks;
  double closest_to_object_m = 1e300;
};

// The object search (task.object_known: false; docs/object-search.md): the belief over the
// object's place, this step's report of the detector, the cost-to-go from the robot that picks
// the search goal, and the goal the search gives the task while seeking.
struct ObjectSearch {
  ObjectBelief belief;
  ObjectDetection detection;  // observe: what the detector reported this step
  DistanceField reach;        // infer: cost-to-go from the robot over the belief map
  Vec2 goal;                  // the estimate while tracking, else the search goal
  bool searching = false;     // goal is a search goal (chosen last step without an estimate)
  CoverageSweep sweep;        // the coverage baseline's waypoints and progress (else empty)
};

struct EpisodeState {
  PlanarState plant;
  MotionParams plant_params;   // the true plant now (faults.plant_change alters it)
  Belief belief;
  Observation observation;
  MotionParams model;          // the learned transition model (sec 7)
  CommitmentState commitment;  // sec 10
  ProgressMonitor progress;    // sec 11
  EscapeRoutine escape;        // sec 11
  GraspRoutine grasp;          // sec 12
  PostPickupRoutine post_pickup;  // sec 12
  TaskState task;
  EpisodeSummary summary;      // counters and events so far
  MotionTrace trace;
  // The navigator's cost-to-go over the belief map (voices.goal.distance: field), updated by
  // the infer stage toward the current goal; empty for the paper's Euclidean goal voice.
  std::optional<DistanceField> field;
  // The object search, with task.object_known false; empty for the paper's task.
  std::optional<ObjectSearch> search;
  StepProfile* profile = nullptr;  // where each part's time goes, when someone asks
  Rng decision_rng;            // the random baseline's own stream
  Rng fault_rng;               // fault injection's own stream (faults never perturb other draws)
  Rng detection_rng;           // the object detector's own stream (misses, noise, false reports)
  Rng selection_rng;           // softmax selection's own stream: one draw per planned step
};

}  // namespace aif
