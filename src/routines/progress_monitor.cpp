#include "routines/progress_monitor.hpp"

#include <algorithm>

namespace aif {

void update_progress(ProgressMonitor& m, const EscapeConfig& cfg, double goal_distance,
                     bool touch, bool blocked) {
  if (m.has_last) {
    const double delta = m.last_goal_distance - goal_distance;
    if (delta < cfg.progress_min) ++m.no_progress;
    else m.no_progress = std::max(0, m.no_progress - cfg.progress_credit);
  }
  if (touch || (blocked && cfg.blocked_is_contact)) m.no_progress += cfg.touch_penalty;
  m.last_goal_distance = goal_distance;
  m.has_last = true;
}

void reset_progress(ProgressMonitor& m) { m = ProgressMonitor{}; }

bool escape_triggered(const ProgressMonitor& m, const EscapeConfig& cfg, double min_range,
                      bool blocked) {
  const bool near = min_range < cfg.trigger_min_ray || (blocked && cfg.blocked_is_contact);
  return m.no_progress >= cfg.trigger_count && near;
}

}  // namespace aif
