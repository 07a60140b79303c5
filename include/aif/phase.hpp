// The phases of the loop under steps.csv's names (seek, return, grasp, post_pickup, escape),
// as one enum for everything that colours or counts by phase: the renderer's trail, the
// panel and the top-down figure all read them from StepRecord::phase through parse_phase.
#pragma once

#include <array>
#include <cstddef>

namespace aif {

enum class Phase { kSeek, kReturn, kGrasp, kPostPickup, kEscape };
inline constexpr size_t kPhaseCount = 5;

// steps.csv's name of each phase, in the enum's order.
inline constexpr std::array<const char*, kPhaseCount> kPhaseNames{"seek", "return", "grasp",
                                                                   "post_pickup", "escape"};

// A StepRecord::phase name; null or an unknown name is seek (the loop's default phase).
Phase parse_phase(const char* name);
const char* to_string(Phase p);

}  // namespace aif
