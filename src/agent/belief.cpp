#include "aif/belief.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "aif/error.hpp"
#include "agent/grid_traversal.hpp"

namespace aif {

LogOddsLattice make_lattice(const MapConfig& cfg) {
  const struct {
    const char* key;
    double value;
  } entries[] = {{"map.logodds_free", cfg.logodds_free},
                 {"map.logodds_hit", cfg.logodds_hit},
                 {"map.logodds_min", cfg.logodds_min},
                 {"map.logodds_max", cfg.logodds_max}};
  auto on_lattice = [](double x, int d) {
    const double scaled = x * d;
    return std::abs(scaled - std::round(scaled)) <= 1e-9 * std::max(1.0, std::abs(scaled));
  };
  for (const auto& e : entries)
    if (!on_lattice(e.value, LogOddsLattice::kMaxDenominator)) {
      char buf[64];  // the shortest text that reads back exactly: "0.00015", not "0.000150"
      const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, e.value);
      throw InputError(std::string(e.key) + ": expected a multiple of 0.0001, got " +
                       std::string(buf, ec == std::errc() ? end : buf));
    }
  LogOddsLattice l;
  for (int d = 1; d <= LogOddsLattice::kMaxDenominator; ++d) {
    bool all = true;
    for (const auto& e : entries) all = all && on_lattice(e.value, d);
    if (!all) continue;
    l.denominator = d;
    auto steps = [d](double x) { return static_cast<int32_t>(std::lround(x * d)); };
    l.free = steps(cfg.logodds_free);
    l.hit = steps(cfg.logodds_hit);
    l.min = steps(cfg.logodds_min);
    l.max = steps(cfg.logodds_max);
    break;
  }
  l.sigma.resize(static_cast<size_t>(l.max - l.min + 1));
  l.values.resize(l.sigma.size());
  for (int32_t q = l.min; q <= l.max; ++q) {
    l.values[static_cast<size_t>(q - l.min)] = l.value(q);
    l.sigma[static_cast<size_t>(q - l.min)] = logistic(l.value(q));
  }
  return l;
}

GridGeometry belief_grid(const MapConfig& map, double width, double height) {
  if (map.cell_size <= 0.0) return GridGeometry{map.cells, map.cells, width, height};
  const auto cells = [&](double extent) {
    // Clamped as a double, before the cast: a side over a tiny cell is past any int
    // (check_map_grid refuses such a map before an episode).
    return static_cast<int>(std::clamp(std::round(extent / map.cell_size), 2.0, 4096.0));
  };
  return GridGeometry{cells(width), cells(height), width, height};
}

Belief make_belief(const GridGeometry& grid, const MapConfig& map) {
  Belief b;
  b.grid = grid;
  b.lattice = make_lattice(map);
  const auto n = static_cast<size_t>(grid.size());
  // The prior L = 0 (P = 0.5), clipped into the configured range.
  const int32_t q0 = std::clamp<int32_t>(0, b.lattice.min, b.lattice.max);
  b.logodds_steps.assign(n, q0);
  b.logodds.assign(n, b.lattice.value(q0));
  b.occupancy.assign(n, b.lattice.probability(q0));
  b.uncertainty.assign(n, 1.0);
  b.visits.assign(n, 0.0);
  b.visited_flag.assign(n, 0);
  return b;
}

double logistic(double l) { return 1.0 / (1.0 + std::exp(-l)); }

void update_state_belief(Belief& b, const PlanarState& measured, double velocity_keep) {
  b.mu.x = measured.x;
  b.mu.y = measured.y;
  b.mu.theta = measured.theta;
  if (!b.has_velocity) {
    b.mu.v = measured.v;
    b.mu.omega = measured.omega;
    b.has_velocity = true;
    return;
  }
  b.mu.v = velocity_keep * b.mu.v + (1.0 - velocity_keep) * measured.v;
  b.mu.omega = velocity_keep * b.mu.omega + (1.0 - velocity_keep) * measured.omega;
}

namespace {

// Applies log-odds increments (in lattice steps) to cells, over the belief's arrays as raw
// pointers taken once: through the belief's vectors, every store could (as far as the compiler
// knows) change the belief's own int and double fields, so it reloaded each pointer and bound
// after each cell. Written without branches on the cell's state, which a scan's cells vary in
// unpredictably: every value is stored, changed or not. An unchanged cell gets back the same
// bits: its log-odds and probability come from the same tables as before, and a spent
// uncertainty stays 0 (max(0, 0 - decrement) = 0). kJournal: whether and how cells whose class
// changes are journaled (the journal's test costs a few instructions a cell; without it, none).
enum class Journal {
  kOff,
  kFalling,  // decrement >= 0 (the config's range): U never rises, a known cell stays known
  kAny,      // any decrement (a negative or NaN one from an unchecked MapConfig)
};

template <Journal kJournal>
class EvidenceWriter {
 public:
  EvidenceWriter(Belief& b, const MapConfig& cfg)
      : steps_(b.logodds_steps.data()),
        logodds_(b.logodds.data()),
        occupancy_(b.occupancy.data()),
        uncertainty_(b.uncertainty.data()),
        values_(b.lattice.values.data() - b.lattice.min),
        sigma_(b.lattice.sigma.data() - b.lattice.min),
        min_(b.lattice.min),
        max_(b.lattice.max),
        decrement_(cfg.uncertainty_decrement),
        journal_(b.class_changes) {}

  // kFalls: delta <= 0, so q + delta <= q <= max (every stored q lies in [min, max]) and only
  // the lower clip can act: the same value as the full clamp, one comparison less.
  template <bool kFalls = false>
  void add(int k, int32_t delta) const {
    const auto i = static_cast<size_t>(k);
    const int32_t q = steps_[i];
    const int32_t updated = kFalls ? std::max(q + delta, min_) : std::clamp(q + delta, min_, max_);
    steps_[i] = updated;
    logodds_[i] = values_[updated];
    occupancy_[i] = sigma_[updated];
    // U = max(0, U - decrement), as std::max(0.0, x) gives it (0 for a NaN too), without the
    // branch compilers make of it (in a scan, spent (0) and unspent cells alternate along each
    // ray): with SSE2, maxsd on the register the load filled (a double made into a vector would
    // cost an instruction to clear its upper half).
#if defined(__SSE2__)
    const __m128d u_vec = _mm_load_sd(uncertainty_ + i);
    const __m128d u_next_vec = _mm_max_sd(_mm_sub_sd(u_vec, _mm_set_sd(decrement_)), _mm_setzero_pd());
    _mm_store_sd(uncertainty_ + i, u_next_vec);
    [[maybe_unused]] const double u = _mm_cvtsd_f64(u_vec), u_next = _mm_cvtsd_f64(u_next_vec);
#else
    const double u = uncertainty_[i];
    const double u_next = std::max(0.0, u - decrement_);
    uncertainty_[i] = u_next;
#endif
    // cell_class before and after: unknown while U >= 1, else occupied when L > 0. Bitwise
    // operators, not && and ||: the only branch is the rarely taken one of a change.
    if constexpr (kJournal != Journal::kOff) {
      bool changed;
      if constexpr (kJournal == Journal::kFalling) {
        // U does not rise, so a cell known before stays known: its class changed exactly when
        // the sign of L flipped. A cell unknown before is journaled whatever it became (with a
        // positive decrement it became known; with 0 the consumer, which compares classes
        // itself, finds no change).
        changed = (u >= 1.0) | ((q > 0) != (updated > 0));
      } else {
        // The class changed when the cell left (or entered) the unknown, or, known before,
        // when the sign of L flipped.
        const bool unknown_before = u >= 1.0, unknown_after = u_next >= 1.0;
        const bool occupied_flip = (q > 0) != (updated > 0);
        changed = (unknown_before != unknown_after) | (!unknown_before & occupied_flip);
      }
      if (changed) [[unlikely]]
        journal_.push_back(k);
    }
  }

 private:
  int32_t* __restrict steps_;
  double* __restrict logodds_;
  double* __restrict occupancy_;
  double* __restrict uncertainty_;
  const double* values_;  // indexed by lattice steps, min_ .. max_
  const double* sigma_;
  int32_t min_, max_;
  double decrement_;
  std::vector<int>& journal_;
};

// Calls update(writer) with the belief's writer of the journal it needs: none, or the test
// for a decrement in the config's range, or the full one.
template <typename Update>
void with_writer(Belief& b, const MapConfig& cfg, Update&& update) {
  if (!b.journal_enabled) update(EvidenceWriter<Journal::kOff>(b, cfg));
  else if (cfg.uncertainty_decrement >= 0.0) update(EvidenceWriter<Journal::kFalling>(b, cfg));
  else update(EvidenceWriter<Journal::kAny>(b, cfg));
}

// Eqs (11)-(12) along one ray: free evidence for the cells it crossed, hit evidence for the
// cell just behind the surface. The writer is taken by value: a copy of its pointers and bounds
// whose address no one has stays in registers, where no store to the map can reach it.
// kFreeFalls: the free increment is <= 0 (the config's range; an unchecked MapConfig may say
// otherwise, and then takes the full clamp).
template <bool kFreeFalls, Journal kJournal>
void integrate_one_ray(EvidenceWriter<kJournal> w, const GridGeometry& g,
                       const LogOddsLattice& l, Vec2 origin, double c, double s, double d,
                       double range) {
  const bool hit = d < range;
  // The hit cell is the one just behind the surface: nudge the end point into the obstacle
  // (walls lie outside the grid; the clamp maps them onto the border cells).
  const double nudge = hit ? 1e-6 : 0.0;
  const double ex = origin.x + (d + nudge) * c, ey = origin.y + (d + nudge) * s;
  const int hit_cell = hit ? g.cell_index(ex, ey) : -1;
  const int32_t free = l.free;
  traverse_segment(g, origin.x, origin.y, ex, ey, [&](int k) {
    if (k != hit_cell) w.template add<kFreeFalls>(k, free);  // (11)
  });
  if (hit) w.add(hit_cell, l.hit);  // (12)
}

// with_writer for the rays' walks: update(writer, free_falls), free_falls std::true_type when
// the free increment is <= 0 (integrate_one_ray's kFreeFalls), std::false_type otherwise.
template <typename Update>
void with_ray_writer(Belief& b, const MapConfig& cfg, Update&& update) {
  with_writer(b, cfg, [&](auto w) {
    if (b.lattice.free <= 0) update(w, std::true_type{});
    else update(w, std::false_type{});
  });
}

}  // namespace

void integrate_ray(Belief& b, const MapConfig& cfg, Vec2 origin, double angle, double d,
                   double range) {
  integrate_ray_dir(b, cfg, origin, std::cos(angle), std::sin(angle), d, range);
}

void integrate_ray_dir(Belief& b, const MapConfig& cfg, Vec2 origin, double c, double s,
                       double d, double range) {
  with_ray_writer(b, cfg, [&](auto w, auto free_falls) {
    integrate_one_ray<decltype(free_falls)::value>(w, b.grid, b.lattice, origin, c, s, d, range);
  });
}

void integrate_contact(Belief& b, const MapConfig& cfg, Vec2 contact, Vec2 direction) {
  // Nudged past the surface, as a ray's hit is (walls lie outside the grid: the clamp maps
  // them onto the border cells).
  const double nudge = 1e-3;
  const int k = b.grid.cell_index(contact.x + nudge * direction.x, contact.y + nudge * direction.y);
  with_writer(b, cfg, [&](auto w) { w.add(k, b.lattice.hit); });
}

void integrate_scan(Belief& b, const MapConfig& cfg, const Pose2& pose, const RayFan& fan,
                    std::span<const double> ranges, double range) {
  // One sincos per scan: each ray's direction is its fan direction rotated by the heading.
  const double ch = std::cos(pose.theta), sh = std::sin(pose.theta);
  with_ray_writer(b, cfg, [&](auto w, auto free_falls) {
    for (size_t r = 0; r < ranges.size(); ++r) {
      const Vec2 u = turn_direction(ch, sh, fan.cos[r], fan.sin[r]);
      integrate_one_ray<decltype(free_falls)::value>(w, b.grid, b.lattice, {pose.x, pose.y}, u.x,
                                                     u.y, ranges[r], range);
    }
  });
}

void update_visits(Belief& b, const MapConfig& cfg, Vec2 position) {
  for (int k : b.visited_cells) b.visits[static_cast<size_t>(k)] *= cfg.visit_decay;
  const int k = b.grid.cell_index(position.x, position.y);
  if (!b.visited_flag[static_cast<size_t>(k)]) {
    b.visited_flag[static_cast<size_t>(k)] = 1;
    b.visited_cells.push_back(k);
  }
  b.visits[static_cast<size_t>(k)] += cfg.visit_increment;
}

double window_mean(const std::vector<double>& map, const GridGeometry& g, int i, int j, int w) {
  const int i0 = std::max(0, i - w), i1 = std::min(g.nx - 1, i + w);
  const int j0 = std::max(0, j - w), j1 = std::min(g.ny - 1, j + w);
  double sum = 0.0;
  for (int jj = j0; jj <= j1; ++jj) {
    const double* row = map.data() + static_cast<size_t>(g.index(0, jj));
    for (int ii = i0; ii <= i1; ++ii) sum += row[ii];
  }
  return sum / static_cast<double>((i1 - i0 + 1) * (j1 - j0 + 1));
}

}  // namespace aif
