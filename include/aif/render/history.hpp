// What the front ends remember of an episode for drawing: where the moving bodies are (so
// frames between two control steps can be interpolated), and the per-step history behind the
// trail and the panel's model-parameter plots. Filled from Episode's read-only accessors and
// the StepRecord each step() returns.
#pragma once

#include <optional>
#include <vector>

#include "aif/episode.hpp"

namespace aif::render {

// Phases of the loop, in steps.csv's names.
enum class Phase { kSeek, kReturn, kGrasp, kPostPickup, kEscape };
Phase parse_phase(const char* name);
const char* to_string(Phase p);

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
};

class History {
 public:
  // Clears it and records the episode's initial model (before any step).
  void reset(const Episode& episode);
  // After each Episode::step(): the step's record, and the episode as it is after the step.
  void record(const StepRecord& r, const Episode& episode);

  const std::vector<HistoryStep>& steps() const { return steps_; }
  const std::optional<StepRecord>& last() const { return last_; }
  // The model the agent starts from (config model.initial, before any calibration).
  const MotionParams& initial_model() const { return initial_model_; }
  // Plant position where the object was captured (the first step that ends holding it).
  const std::optional<Vec2>& pickup() const { return pickup_; }
  Vec2 current_position() const { return current_; }

 private:
  std::vector<HistoryStep> steps_;
  std::optional<StepRecord> last_;
  MotionParams initial_model_;
  std::optional<Vec2> pickup_;
  Vec2 current_;
};

}  // namespace aif::render
