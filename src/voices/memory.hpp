// Memory voice, sec 9.5: J = gamma (1/H) sum_h f_h V(x_h), V the visit map at predicted cell h,
// f_h = 1 the first time a cell appears in the rollout and repeat_factor for repeats.
#pragma once

#include "aif/config.hpp"
#include "aif/voice.hpp"
#include "voices/voice_names.hpp"

namespace aif {

class MemoryVoice final : public ParamVoice<MemoryVoiceConfig> {
 public:
  explicit MemoryVoice(const MemoryVoiceConfig& params) : ParamVoice(voice_names::memory, params) {}
  double score(const Rollout& rollout, const PlanningContext& context) const override;
};

}  // namespace aif
