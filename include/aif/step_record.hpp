// What happened in one control step: one row of steps.csv. The loop fills it in one place
// (the end of Episode::advance_once, src/episode/episode.cpp) from what its stages returned.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "aif/commitment_reason.hpp"
#include "aif/math.hpp"
#include "aif/phase.hpp"
#include "aif/plant.hpp"

namespace aif {

struct StepRecord {
  int step = 0;
  double t = 0.0;                 // sim time at the start of the step (s)
  Phase phase = Phase::kSeek;
  PlanarState state;              // plant state at the start of the step
  Command command;                // clipped command applied
  bool blocked = false;
  std::string policy;             // primitive name, or "<routine>:<stage>", "reactive", "external"
  bool routine = false;           // a scripted routine (grasp, post-pickup, escape) acted
  bool has_object = false;        // at the start of the step
  Vec2 goal;
  double goal_distance = 0.0;
  double goal_bearing = 0.0;
  double min_ray = 0.0;
  bool touch = false;
  bool planned = false;           // the planner chose this step's command
  // The planner scored the candidates of a choice it did not make (Episode::set_observer):
  // they are in planner.last_evaluation() until the next step.
  bool observed = false;
  int primitive = -1;             // chosen primitive when planned (or random / step_primitive)
  CommitmentReason commitment = CommitmentReason::kNone;  // set when planned
  std::vector<double> voice_terms;  // weighted terms of the chosen primitive, per voice
  double total = 0.0;             // J of the chosen primitive
  // The policy posterior when planned with a precision (planner.precision), else NaN: its
  // entropy (nats) and ln q of the executed candidate.
  double policy_entropy = std::numeric_limits<double>::quiet_NaN();
  double policy_logq = std::numeric_limits<double>::quiet_NaN();
  MotionParams model;             // learned model after this step
  // Entropy of the belief over the object's place after this step (bits); 0 when the place is
  // given (task.object_known, the paper): the belief is then certain.
  double object_entropy = 0.0;
};

}  // namespace aif
