#include "aif/voices/efficiency.hpp"

#include <cmath>

namespace aif {

double EfficiencyVoice::score(const Rollout& r, const PlanningContext&) const {
  const Command u = r.command;
  double j = cfg_.v_gain * std::abs(u.v) + cfg_.omega_gain * std::abs(u.omega);
  if (u.v < 0.0) j += cfg_.reverse_penalty;
  if (std::abs(u.v) < cfg_.pivot_v_max && std::abs(u.omega) >= cfg_.pivot_omega_min)
    j += cfg_.pivot_penalty;
  return j;
}

}  // namespace aif
