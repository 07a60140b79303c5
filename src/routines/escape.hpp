// The scripted escape of sec 11: reverse for a fixed number of steps, pivot toward the more
// open side (the half of the ray fan with the larger mean range), then advance.
#pragma once

#include <span>

#include "aif/config.hpp"
#include "aif/plant.hpp"

namespace aif {

enum class EscapeStage { kIdle, kReverse, kPivot, kAdvance };

struct EscapeRoutine {
  EscapeStage stage = EscapeStage::kIdle;
  int step = 0;              // steps done in the current stage
  double pivot_sign = 1.0;   // +1 left (counter-clockwise), -1 right

  bool active() const { return stage != EscapeStage::kIdle; }
};

void start_escape(EscapeRoutine& e);

// +1 when the rays on the left (positive relative angles) see more room than those on the
// right, else -1. Rays straight ahead count for neither side.
double more_open_side(std::span<const double> relative_angles, std::span<const double> ranges);

// The command for this step; advances the routine (to kIdle when it ends). The pivot side is
// chosen from `ranges` when the pivot stage begins.
Command escape_step(EscapeRoutine& e, const EscapeConfig& cfg,
                    std::span<const double> relative_angles, std::span<const double> ranges);

const char* to_string(EscapeStage s);

}  // namespace aif
