// What the front ends remember of an episode for drawing: where the moving bodies are (so
// frames between two control steps can be interpolated), and the per-step history behind the
// trail and the panel's model-parameter plots. Filled from Episode's read-only accessors and
// the StepRecord each step() returns.
#pragma once

#include <optional>
#include <vector>

#include "aif/episode.hpp"
#include "aif/phase.hpp"

namespace aif::render {

// The moving bodies at one instant.
struct BodyState {
  Pose2 robot;
  double arm_extension = 0.0;  // (m)
  double finger_gap = 0.0;     // inner gap (m)
  ObjectPose object;
  bool holding = false;
};

BodyState capture_bodies(const Episode& episode);
// Linear blend (headings along the shorter arc); f in [0, 1].
BodyState interpolate(const BodyState& a, const BodyState& b, double f);

struct HistoryStep {
  Vec2 position;  // plant position at the start of the step
  Phase phase = Phase::kSeek;
  bool blocked = false;
  MotionParams model;  // learned model after the step
  MotionParams plant;  // the true plant after the step (faults.plant_change alters it)
};

class History {
 public:
  // Clears it and records the episode's initial model and plant (before any step).
  void reset(const Episode& episode);
  // After each Episode::step(): the step's record, and the episode as it is after the step.
  void record(const StepRecord& r, const Episode& episode);

  const std::vector<HistoryStep>& steps() const { return steps_; }
  const std::optional<StepRecord>& last() const { return last_; }
  // The model the agent starts from (config model.initial, before any calibration).
  const MotionParams& initial_model() const { return initial_model_; }
  // The plant at the start (config plant.params until a faults.plant_change).
  const MotionParams& initial_plant() const { return initial_plant_; }
  Vec2 current_position() const { return current_; }

 private:
  std::vector<HistoryStep> steps_;
  std::optional<StepRecord> last_;
  MotionParams initial_model_, initial_plant_;
  Vec2 current_;
};

}  // namespace aif::render
