// Efficiency voice, sec 9.4: J = v_gain |v_cmd| + omega_gain |omega_cmd|, plus a penalty for
// reversing and one for hard pivots (turning in place with a strong turn command).
#pragma once

#include "aif/config.hpp"
#include "aif/voice.hpp"
#include "voices/voice_names.hpp"

namespace aif {

class EfficiencyVoice final : public ParamVoice<EfficiencyVoiceConfig> {
 public:
  explicit EfficiencyVoice(const EfficiencyVoiceConfig& params)
      : ParamVoice(voice_names::efficiency, params) {}
  double score(const Rollout& rollout, const PlanningContext& context) const override;
};

}  // namespace aif
