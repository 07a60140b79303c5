// Progress monitoring, sec 11: Delta r_t = r_{t-1} - r_t; a step with Delta r < progress_min
// increments the no-progress counter, a touch adds touch_penalty more, a step with progress
// pays back progress_credit. Escape triggers when the counter reaches trigger_count while the
// nearest ray is below trigger_min_ray.
#pragma once

#include "aif/config.hpp"

namespace aif {

struct ProgressMonitor {
  int no_progress = 0;
  double last_goal_distance = 0.0;
  bool has_last = false;
};

// Feeds one step's goal distance and contact flags (touch from the rays; blocked from the
// plant's last step, used when cfg.blocked_is_contact).
void update_progress(ProgressMonitor& m, const EscapeConfig& cfg, double goal_distance,
                     bool touch, bool blocked = false);

// Forgets the last distance (the goal changed, or a routine moved the robot).
void reset_progress(ProgressMonitor& m);

// `blocked` (the last step was refused by the plant) counts as contact when
// cfg.blocked_is_contact.
bool escape_triggered(const ProgressMonitor& m, const EscapeConfig& cfg, double min_range,
                      bool blocked);

}  // namespace aif
