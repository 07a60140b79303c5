// Clearance voice (ours, not in the paper; the worked example of docs/voices.md, off by default):
// J = (1/H) sum_h max(0, 1 - d_h / radius), d_h the distance from predicted position h to the
// centre of the nearest cell believed occupied (P >= occupied); no such cell within radius
// costs nothing. A rollout that grazes an obstacle costs more than one that keeps its distance.
#pragma once

#include "aif/config.hpp"
#include "aif/voice.hpp"
#include "voices/voice_names.hpp"

namespace aif {

class ClearanceVoice final : public ParamVoice<ClearanceVoiceConfig> {
 public:
  explicit ClearanceVoice(const ClearanceVoiceConfig& params) : ParamVoice(voice_names::clearance, params) {}
  double score(const Rollout& rollout, const PlanningContext& context) const override;
};

}  // namespace aif
