// The belief state B_t of sec 6: the mean robot state (pose copied from the plant, velocities
// low-pass filtered), the log-odds occupancy map with its probability view, the uncertainty
// map, and the decaying visit memory.
#pragma once

#include <span>
#include <vector>

#include "aif/config.hpp"
#include "aif/grid.hpp"
#include "aif/plant.hpp"

namespace aif {

struct Belief {
  GridGeometry grid;
  PlanarState mu;                  // mean state, sec 6.1
  std::vector<double> logodds;     // L(i,j) in [min, max], sec 6.2
  std::vector<double> occupancy;   // P(i,j) = sigma(L(i,j)), kept in step with logodds
  std::vector<double> uncertainty; // U(i,j) in [0,1], starts at 1, sec 6.3
  std::vector<double> visits;      // V(i,j), sec 6.4
  bool has_velocity = false;       // the filter starts from the first measurement
};

Belief make_belief(const GridGeometry& grid);

double logistic(double l);

// Sec 6.1: pose copied, velocities mu = keep * mu + (1 - keep) * measured.
void update_state_belief(Belief& b, const PlanarState& measured, double velocity_keep);

// Sec 6.2-6.3: one ray from `origin` along absolute angle `angle` with measured distance `d`.
// Traversed cells get logodds_free (eq 11), the hit cell logodds_hit (eq 12) when d < range;
// every updated cell loses uncertainty_decrement of uncertainty (floored at 0).
void integrate_ray(Belief& b, const MapConfig& cfg, Vec2 origin, double angle, double d,
                   double range);

// All rays of one scan: relative angles to the heading and their ranges.
void integrate_scan(Belief& b, const MapConfig& cfg, const Pose2& pose,
                    std::span<const double> relative_angles, std::span<const double> ranges,
                    double range);

// Sec 6.4: V <- lambda V, then the cell under `position` gains visit_increment.
void update_visits(Belief& b, const MapConfig& cfg, Vec2 position);

}  // namespace aif
