// The phases of the loop (StepRecord::phase) under steps.csv's names (seek, return, grasp,
// post_pickup, escape): the renderer's trail, the panel and the top-down figure colour and
// count by them.
#pragma once

#include <array>
#include <cstddef>

namespace aif {

enum class Phase { kSeek, kReturn, kGrasp, kPostPickup, kEscape };
inline constexpr size_t kPhaseCount = 5;

// steps.csv's name of each phase, in the enum's order.
inline constexpr std::array<const char*, kPhaseCount> kPhaseNames{"seek", "return", "grasp",
                                                                   "post_pickup", "escape"};

// A phase name read back (steps.csv); null or an unknown name is seek (the loop's default).
Phase parse_phase(const char* name);
const char* to_string(Phase p);

}  // namespace aif
