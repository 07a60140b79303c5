// Goal voice, sec 9.1: J = endDist - progress_gain * (startDist - endDist) + heading_gain |dtheta|,
// with startDist from the first predicted position, endDist from the last, and dtheta the final
// heading error.
//
// voices.goal.distance chooses the distance:
//   euclidean  the straight line to the goal, dtheta relative to the direction to the goal
//              (the paper);
//   field      the cost-to-go over the belief map (distance_field.hpp), dtheta relative to the
//              field's descent direction, navigation.lookahead cells down its path (ours). A
//              step where the field reaches neither the goal nor the robot falls back to the
//              straight line for every candidate; a rollout that passes through a cell the
//              field blocks (a believed obstacle grown by the robot's footprint) ends, for
//              this voice, kUnreachedPenalty farther than the robot is: the imagined motion
//              would collide.
#pragma once

#include "aif/config.hpp"
#include "aif/voice.hpp"
#include "voices/voice_names.hpp"

namespace aif {

class GoalVoice final : public ParamVoice<GoalVoiceConfig> {
 public:
  static constexpr double kUnreachedPenalty = 5.0;  // (m)

  GoalVoice(const GoalVoiceConfig& params, int lookahead = 4)
      : ParamVoice(voice_names::goal, params), lookahead_(lookahead) {}
  void prepare(const PlanningContext& context) override;
  double score(const Rollout& rollout, const PlanningContext& context) const override;

 private:
  // The field's distance at a rollout's first position, for this planning step: rollouts that
  // differ only in their turn share it (the first step moves along the start heading), so
  // each position is asked of the field once.
  double start_distance(const DistanceField& field, Vec2 p) const;

  int lookahead_;
  bool use_field_ = false;    // this step: the field reaches the robot
  double robot_field_ = 0.0;  // the field's distance at the robot (m)
  struct Asked {
    Vec2 at;
    double distance;
  };
  static constexpr int kStartMemo = 16;
  mutable Asked start_memo_[kStartMemo];
  mutable int start_memo_size_ = 0;
};

}  // namespace aif
