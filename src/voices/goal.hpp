// Goal voice, sec 9.1: J = endDist - progress_gain * (startDist - endDist) + heading_gain |dtheta|,
// with startDist from the first predicted position, endDist from the last, and dtheta the final
// heading error relative to the direction to the goal.
#pragma once

#include "aif/config.hpp"
#include "aif/voice.hpp"

namespace aif {

class GoalVoice final : public ParamVoice<GoalVoiceConfig> {
 public:
  explicit GoalVoice(const GoalVoiceConfig& params) : ParamVoice("goal", params) {}
  double score(const Rollout& rollout, const PlanningContext& context) const override;
};

}  // namespace aif
