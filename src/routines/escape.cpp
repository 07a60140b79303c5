#include "routines/escape.hpp"

namespace aif {

namespace {
int stage_length(EscapeStage s, const EscapeConfig& cfg) {
  switch (s) {
    case EscapeStage::kReverse: return cfg.reverse_steps;
    case EscapeStage::kPivot: return cfg.pivot_steps;
    case EscapeStage::kAdvance: return cfg.advance_steps;
    case EscapeStage::kIdle: break;
  }
  return 0;
}

// Moves past finished stages (and stages configured to zero length).
void skip_finished(EscapeRoutine& e, const EscapeConfig& cfg) {
  while (e.active() && e.step >= stage_length(e.stage, cfg)) {
    e.step = 0;
    e.stage = e.stage == EscapeStage::kReverse ? EscapeStage::kPivot
              : e.stage == EscapeStage::kPivot ? EscapeStage::kAdvance
                                               : EscapeStage::kIdle;
  }
}
}  // namespace

void start_escape(EscapeRoutine& e) {
  e.stage = EscapeStage::kReverse;
  e.step = 0;
  e.pivot_sign = 1.0;
}

double more_open_side(std::span<const double> angles, std::span<const double> ranges) {
  double left = 0.0, right = 0.0;
  int nl = 0, nr = 0;
  for (size_t i = 0; i < ranges.size(); ++i) {
    if (angles[i] > 1e-9) { left += ranges[i]; ++nl; }
    else if (angles[i] < -1e-9) { right += ranges[i]; ++nr; }
  }
  const double ml = nl ? left / nl : 0.0, mr = nr ? right / nr : 0.0;
  return ml >= mr ? 1.0 : -1.0;
}

Command escape_step(EscapeRoutine& e, const EscapeConfig& cfg, std::span<const double> angles,
                    std::span<const double> ranges) {
  skip_finished(e, cfg);
  Command u;
  switch (e.stage) {
    case EscapeStage::kIdle: return u;
    case EscapeStage::kReverse: u = {cfg.reverse_v, 0.0}; break;
    case EscapeStage::kPivot:
      if (e.step == 0) e.pivot_sign = more_open_side(angles, ranges);
      u = {0.0, e.pivot_sign * cfg.pivot_omega};
      break;
    case EscapeStage::kAdvance: u = {cfg.advance_v, 0.0}; break;
  }
  ++e.step;
  skip_finished(e, cfg);  // so active() turns false right after the last step
  return u;
}

const char* to_string(EscapeStage s) {
  switch (s) {
    case EscapeStage::kIdle: return "idle";
    case EscapeStage::kReverse: return "reverse";
    case EscapeStage::kPivot: return "pivot";
    case EscapeStage::kAdvance: return "advance";
  }
  return "?";
}

}  // namespace aif
