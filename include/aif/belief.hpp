// The belief state B_t of sec 6: the mean robot state (pose copied from the plant, velocities
// low-pass filtered), the log-odds occupancy map with its probability view, the uncertainty
// map, and the decaying visit memory.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "aif/config.hpp"
#include "aif/grid.hpp"
#include "aif/observation.hpp"
#include "aif/plant.hpp"

namespace aif {

// Log-odds live on an exact lattice: every value is an integer multiple of 1/denominator, with
// the increments (eqs 11-12) and the clip bounds on it too. Sums are then exact integer sums
// (no floating-point drift however long the episode), and sigma(L) is a table lookup.
// The denominator is the smallest D <= kMaxDenominator that represents all four map numbers.
struct LogOddsLattice {
  static constexpr int kMaxDenominator = 10000;
  int denominator = 20;
  int32_t free = -1, hit = 11, min = -80, max = 80;  // in lattice steps
  std::vector<double> sigma;                          // sigma(q / D) for q in [min, max]
  std::vector<double> values;                         // q / D for q in [min, max]

  double value(int32_t q) const { return static_cast<double>(q) / denominator; }
  double probability(int32_t q) const { return sigma[static_cast<size_t>(q - min)]; }
};

// Throws InputError naming the map entry that is not a multiple of 1/kMaxDenominator.
LogOddsLattice make_lattice(const MapConfig& cfg);

struct Belief {
  GridGeometry grid;
  PlanarState mu;                  // mean state, sec 6.1
  LogOddsLattice lattice;
  // L(i,j) in lattice steps. Every entry lies in [lattice.min, lattice.max] (the map update
  // clips what it writes, and relies on it: a free cell's update clips only from below).
  std::vector<int32_t> logodds_steps;
  std::vector<double> logodds;     // L(i,j) in [min, max], sec 6.2 (= steps / denominator)
  std::vector<double> occupancy;   // P(i,j) = sigma(L(i,j)), kept in step with logodds
  std::vector<double> uncertainty; // U(i,j) in [0,1], starts at 1, sec 6.3
  std::vector<double> visits;      // V(i,j), sec 6.4
  // Cells with V > 0, each once: decaying only these equals decaying the whole map (0 stays 0)
  // at a fraction of the cost.
  std::vector<int> visited_cells;
  std::vector<uint8_t> visited_flag;
  bool has_velocity = false;       // the filter starts from the first measurement

  // The change journal, for consumers that keep something derived from the map up to date
  // (the navigator's distance field): with journal_enabled, every cell whose CellClass changes
  // is appended to class_changes (possibly more than once, and, with a zero
  // uncertainty_decrement, an updated cell that stays unknown: the consumer compares classes
  // itself); the consumer empties it.
  bool journal_enabled = false;
  std::vector<int> class_changes;
};

// What a cell is to a planner: never observed (uncertainty still 1, the prior), believed
// occupied (L > 0, P > 0.5), or observed and believed free.
enum class CellClass : uint8_t { kUnknown, kFree, kOccupied };
inline CellClass cell_class(const Belief& b, size_t k) {
  if (b.uncertainty[k] >= 1.0) return CellClass::kUnknown;
  return b.logodds_steps[k] > 0 ? CellClass::kOccupied : CellClass::kFree;
}

Belief make_belief(const GridGeometry& grid, const MapConfig& map = MapConfig{});

// The belief's grid over a width x height room: map.cells x map.cells (sec 6.2), or cells of
// about map.cell_size whatever the room's size.
GridGeometry belief_grid(const MapConfig& map, double width, double height);

double logistic(double l);

// Sec 6.1: pose copied, velocities mu = keep * mu + (1 - keep) * measured.
void update_state_belief(Belief& b, const PlanarState& measured, double velocity_keep);

// Sec 6.2-6.3: one ray from `origin` along absolute angle `angle` with measured distance `d`.
// Traversed cells get logodds_free (eq 11), the hit cell logodds_hit (eq 12) when d < range;
// every updated cell loses uncertainty_decrement of uncertainty (floored at 0).
void integrate_ray(Belief& b, const MapConfig& cfg, Vec2 origin, double angle, double d,
                   double range);
// The same with the ray's unit direction (cos, sin) given.
void integrate_ray_dir(Belief& b, const MapConfig& cfg, Vec2 origin, double c, double s,
                       double d, double range);

// A bump (ours, map.contact_evidence): the plant refused a motion that met an obstacle at
// `contact`; the cell just beyond it, along `direction` (a unit vector), gets the hit evidence
// of eq (12) as a ray ending there would give it.
void integrate_contact(Belief& b, const MapConfig& cfg, Vec2 contact, Vec2 direction);

// All rays of one scan from `pose`: the fan's directions and the measured ranges.
void integrate_scan(Belief& b, const MapConfig& cfg, const Pose2& pose, const RayFan& fan,
                    std::span<const double> ranges, double range);

// Sec 6.4: V <- lambda V, then the cell under `position` gains visit_increment.
void update_visits(Belief& b, const MapConfig& cfg, Vec2 position);

}  // namespace aif
