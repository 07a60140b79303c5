#include "efficiency.hpp"

#include <cmath>

namespace aif {

double EfficiencyVoice::score(const Rollout& r, const PlanningContext&) const {
  const Command u = r.command;
  double j = params_.v_gain * std::abs(u.v) + params_.omega_gain * std::abs(u.omega);
  if (u.v < 0.0) j += params_.reverse_penalty;
  if (std::abs(u.v) < params_.pivot_v_max && std::abs(u.omega) >= params_.pivot_omega_min)
    j += params_.pivot_penalty;
  return j;
}

}  // namespace aif
