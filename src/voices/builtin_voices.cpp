// The one list of built-in voices: a name and a factory from the Config each. Adding a voice
// is its own file (src/voices/<name>.{hpp,cpp}), its line in include/aif/builtin_voices.def
// (its name and config block), its parameters' section in config.def, and one line here; list
// it in planner.voices to use it (docs/voices.md). tests/voice_names_test.cpp fails until the
// registry registers every voice of the table.
#include "voices/voice_names.hpp"
#include "aif/voice_registry.hpp"
#include "voices/clearance.hpp"
#include "voices/efficiency.hpp"
#include "voices/epistemic.hpp"
#include "voices/goal.hpp"
#include "voices/memory.hpp"
#include "voices/safety.hpp"

namespace aif {

const VoiceRegistry& builtin_voices() {
  static const VoiceRegistry registry = [] {
    VoiceRegistry r;
    // The paper's five, sec 9.1-9.5 (planner.voices' default, in this order).
    r.add(voice_names::goal, [](const Config& c) {
      return std::make_unique<GoalVoice>(c.voices.goal, c.navigation.lookahead);
    });
    r.add(voice_names::safety, [](const Config& c) {
      return std::make_unique<SafetyVoice>(c.voices.safety, c.commitment.unsafe_safety);
    });
    r.add(voice_names::epistemic,
          [](const Config& c) { return std::make_unique<EpistemicVoice>(c.voices.epistemic); });
    r.add(voice_names::efficiency,
          [](const Config& c) { return std::make_unique<EfficiencyVoice>(c.voices.efficiency); });
    r.add(voice_names::memory, [](const Config& c) { return std::make_unique<MemoryVoice>(c.voices.memory); });
    // Examples, off by default (list them in planner.voices to use them).
    r.add(voice_names::clearance,
          [](const Config& c) { return std::make_unique<ClearanceVoice>(c.voices.clearance); });
    return r;
  }();
  return registry;
}

}  // namespace aif
