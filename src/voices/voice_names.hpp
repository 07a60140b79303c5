// The built-in voices' names, the table every list of voices follows: the registry
// (src/voices/builtin_voices.cpp), each voice's name() and the palette's colours read them from
// here; the config table (config.def: the blocks voices.<name>, planner.voices' default) spells
// them as its keys, and tests/voice_names_test.cpp checks that it lists exactly these.
#pragma once

#include <array>
#include <string_view>

namespace aif::voice_names {

inline constexpr char kGoal[] = "goal";              // sec 9.1
inline constexpr char kSafety[] = "safety";          // sec 9.2
inline constexpr char kEpistemic[] = "epistemic";    // sec 9.3
inline constexpr char kEfficiency[] = "efficiency";  // sec 9.4
inline constexpr char kMemory[] = "memory";          // sec 9.5
inline constexpr char kClearance[] = "clearance";    // an example, ours

// The paper's five, in the order of planner.voices' default (the order of the sum J).
inline constexpr std::array<std::string_view, 5> kPaper{kGoal, kSafety, kEpistemic, kEfficiency, kMemory};
// Every built-in voice, in the registry's order: the paper's five, then the examples that are
// off by default.
inline constexpr std::array<std::string_view, 6> kBuiltin{kGoal,       kSafety, kEpistemic,
                                                          kEfficiency, kMemory, kClearance};

}  // namespace aif::voice_names
