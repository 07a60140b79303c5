// Belief updates of sec 6: velocity filter, log-odds (11)-(12) with clipping, uncertainty,
// visit decay, and the exact grid traversal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "aif/belief.hpp"
#include "aif/error.hpp"
#include "aif/observation.hpp"
#include "agent/grid_traversal.hpp"

namespace aif {
namespace {

// 10 x 10 cells of 1 m: indices are easy to compute by hand.
const GridGeometry kGrid{10, 10, 10.0, 10.0};

std::vector<int> cells_on(double x0, double y0, double x1, double y1) {
  std::vector<int> v;
  traverse_segment(kGrid, x0, y0, x1, y1, [&](int k) { v.push_back(k); });
  return v;
}

TEST(Traversal, StraightAndDiagonal) {
  EXPECT_EQ(cells_on(0.5, 0.5, 3.5, 0.5), (std::vector<int>{0, 1, 2, 3}));
  // Crosses x=1 at y=0.75, y=1 at x=1.5, x=2 at y=1.25: (0,0) (1,0) (1,1) (2,1).
  EXPECT_EQ(cells_on(0.5, 0.5, 2.5, 1.5), (std::vector<int>{0, 1, 11, 12}));
  // Backwards along -y.
  EXPECT_EQ(cells_on(0.5, 2.5, 0.5, 0.2), (std::vector<int>{20, 10, 0}));
  EXPECT_EQ(cells_on(4.2, 4.7, 4.3, 4.9), (std::vector<int>{44}));
}

TEST(Traversal, ClippedToGrid) {
  // From inside to far outside: stops at the border cell.
  EXPECT_EQ(cells_on(7.5, 0.5, 14.0, 0.5), (std::vector<int>{7, 8, 9}));
  EXPECT_TRUE(cells_on(-3.0, -3.0, -1.0, -2.0).empty());
}

TEST(Traversal, EveryCellOnceAndConnected) {
  const std::vector<int> v = cells_on(0.3, 0.7, 9.1, 6.4);
  for (size_t k = 1; k < v.size(); ++k) {
    const int di = std::abs(v[k] % 10 - v[k - 1] % 10), dj = std::abs(v[k] / 10 - v[k - 1] / 10);
    EXPECT_EQ(di + dj, 1) << "step " << k;  // 4-connected: no skipped cell
  }
  EXPECT_EQ(v.front(), 0);
  EXPECT_EQ(v.back(), 6 * 10 + 9);
  EXPECT_EQ(v.size(), 9u + 6u + 1u);  // Manhattan distance + 1
}

// Liang-Barsky as the clip was written before it skipped the divisions for a segment inside
// the box: the reference for ClipInsideTheBoxGivesLiangBarskysNumbers.
bool liang_barsky(double w, double h, double& x0, double& y0, double& x1, double& y1) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0, w - x0, y0, h - y0};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
    } else {
      const double t = q[k] / p[k];
      if (p[k] < 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return false;
  const double ax = x0 + t0 * dx, ay = y0 + t0 * dy;
  x1 = x0 + t1 * dx;
  y1 = y0 + t1 * dy;
  x0 = ax;
  y0 = ay;
  return true;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Traversal, ClipInsideTheBoxGivesLiangBarskysNumbers) {
  // Ends anywhere near the box, on its sides, at its corners, at -0.0, along an axis: the same
  // answer and the same bits of all four ends as the full computation.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> coord(-0.5, 6.5), unit(0.0, 1.0);
  const double w = 6.0, h = 5.0;
  const double special[] = {0.0, -0.0, w, h, 1e-300, w - 1e-15, 3.0};
  int inside = 0;
  for (int n = 0; n < 200000; ++n) {
    double e[4];
    for (double& v : e) v = unit(rng) < 0.2 ? special[static_cast<size_t>(unit(rng) * 7)] : coord(rng);
    if (n % 8 == 7) e[3] = e[1];
    double a[4] = {e[0], e[1], e[2], e[3]}, b[4] = {e[0], e[1], e[2], e[3]};
    const bool got = detail::clip_segment_to_box(w, h, a[0], a[1], a[2], a[3]);
    const bool want = liang_barsky(w, h, b[0], b[1], b[2], b[3]);
    ASSERT_EQ(got, want) << n;
    if (!got) continue;
    for (int k = 0; k < 4; ++k)
      ASSERT_TRUE(same_bits(a[k], b[k])) << n << " end " << k << ": " << a[k] << " vs " << b[k];
    inside += e[0] >= 0.0 && e[0] <= w && e[2] >= 0.0 && e[2] <= w && e[1] >= 0.0 && e[1] <= h &&
              e[3] >= 0.0 && e[3] <= h;
  }
  EXPECT_GT(inside, 50000);  // the shortcut is taken often
}

// The textbook walk (Amanatides & Woo), as traverse_segment ran it before its loop was
// restructured: step along the axis whose border is nearer, and fold a step that drift carries
// past an end cell back onto the other axis. `folds` counts those.
std::vector<int> textbook_walk(const GridGeometry& g, double x0, double y0, double x1, double y1,
                               int& folds) {
  std::vector<int> v;
  if (!detail::clip_segment_to_box(g.width, g.height, x0, y0, x1, y1)) return v;
  const double cw = g.cell_w(), ch = g.cell_h();
  int i = g.col(x0), j = g.row(y0);
  const int i_end = g.col(x1), j_end = g.row(y1);
  const double dx = x1 - x0, dy = y1 - y0;
  const int step_i = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
  const int step_j = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  const double inf = std::numeric_limits<double>::infinity();
  const double t_delta_x = step_i != 0 ? cw / std::abs(dx) : inf;
  const double t_delta_y = step_j != 0 ? ch / std::abs(dy) : inf;
  double t_max_x = inf, t_max_y = inf;
  if (step_i > 0) t_max_x = ((i + 1) * cw - x0) / dx;
  if (step_i < 0) t_max_x = (i * cw - x0) / dx;
  if (step_j > 0) t_max_y = ((j + 1) * ch - y0) / dy;
  if (step_j < 0) t_max_y = (j * ch - y0) / dy;
  int remaining = std::abs(i_end - i) + std::abs(j_end - j);
  v.push_back(g.index(i, j));
  while (remaining-- > 0) {
    if (t_max_x < t_max_y) {
      i += step_i;
      t_max_x += t_delta_x;
    } else {
      j += step_j;
      t_max_y += t_delta_y;
    }
    if ((i - i_end) * step_i > 0) {
      i = i_end;
      j += step_j;
      ++folds;
    }
    if ((j - j_end) * step_j > 0) {
      j = j_end;
      i += step_i;
      ++folds;
    }
    v.push_back(g.index(i, j));
  }
  return v;
}

class TraversalOnGrid : public ::testing::TestWithParam<GridGeometry> {};

TEST_P(TraversalOnGrid, SameCellsInTheSameOrderAsTheTextbookWalk) {
  // The room's grid, 72 x 72 cells over 6 m, whose edge (1/12 m) no double holds exactly, and
  // a grid of unequal sides and cells (nx and ny not to be mixed up).
  const GridGeometry g = GetParam();
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> coord(-0.5, std::max(g.width, g.height) + 0.5), unit(0.0, 1.0);
  std::uniform_int_distribution<int> cell(0, std::max(g.nx, g.ny));
  // A point anywhere, or on a cell border (where drift decides the last cell), or on a corner.
  auto point = [&](int kind, double& x, double& y) {
    x = coord(rng);
    y = coord(rng);
    if (kind & 1) x = cell(rng) * g.cell_w();
    if (kind & 2) y = cell(rng) * g.cell_h();
  };
  int folds = 0, segments = 0;
  for (int n = 0; n < 200000; ++n) {
    double x0, y0, x1, y1;
    point(n % 4, x0, y0);
    point((n / 4) % 4, x1, y1);
    if (n % 16 == 15) {  // short rays, as most of a scan's are near obstacles
      x1 = x0 + 0.3 * (unit(rng) - 0.5);
      y1 = y0 + 0.3 * (unit(rng) - 0.5);
    }
    if (n % 32 == 31) y1 = y0;  // along an axis
    std::vector<int> v;
    traverse_segment(g, x0, y0, x1, y1, [&](int k) { v.push_back(k); });
    ASSERT_EQ(v, textbook_walk(g, x0, y0, x1, y1, folds))
        << std::hexfloat << x0 << " " << y0 << " -> " << x1 << " " << y1;
    segments += !v.empty();
  }
  EXPECT_GT(segments, 100000);
  EXPECT_GT(folds, 0);  // the drift the fold corrects does occur among these
}

INSTANTIATE_TEST_SUITE_P(Grids, TraversalOnGrid,
                         ::testing::Values(GridGeometry{72, 72, 6.0, 6.0},
                                           GridGeometry{50, 31, 7.3, 4.1}));

TEST(Belief, VelocityLowPass) {
  Belief b = make_belief(kGrid);
  update_state_belief(b, {1, 2, 0.3, 1.0, 0.5}, 0.7);  // first measurement initialises
  EXPECT_DOUBLE_EQ(b.mu.v, 1.0);
  update_state_belief(b, {1.5, 2.5, 0.4, 2.0, -0.5}, 0.7);
  EXPECT_NEAR(b.mu.v, 0.7 * 1.0 + 0.3 * 2.0, 1e-12);     // 1.3
  EXPECT_NEAR(b.mu.omega, 0.7 * 0.5 - 0.3 * 0.5, 1e-12);  // 0.2
  EXPECT_DOUBLE_EQ(b.mu.x, 1.5);                           // pose copied
  EXPECT_DOUBLE_EQ(b.mu.theta, 0.4);
}

TEST(Belief, RayLogOddsEqs11And12) {
  Belief b = make_belief(kGrid);
  MapConfig cfg;
  // From (0.5,0.5) along +x, hit at 3.7 m (range 5): cells 0..3 free, cell 4 hit.
  integrate_ray(b, cfg, {0.5, 0.5}, 0.0, 3.7, 5.0);
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(b.logodds[k], -0.05) << k;
    EXPECT_DOUBLE_EQ(b.uncertainty[k], 0.97) << k;
  }
  EXPECT_DOUBLE_EQ(b.logodds[4], 0.55);
  EXPECT_DOUBLE_EQ(b.uncertainty[4], 0.97);
  EXPECT_NEAR(b.occupancy[4], 1.0 / (1.0 + std::exp(-0.55)), 1e-15);
  EXPECT_DOUBLE_EQ(b.logodds[5], 0.0);
  EXPECT_DOUBLE_EQ(b.uncertainty[5], 1.0);
}

TEST(Belief, MaxRangeRayMarksNoHit) {
  Belief b = make_belief(kGrid);
  MapConfig cfg;
  integrate_ray(b, cfg, {0.5, 0.5}, 0.0, 3.7, 3.7);  // d == range: nothing was hit
  for (int k = 0; k <= 4; ++k) EXPECT_DOUBLE_EQ(b.logodds[k], -0.05) << k;
}

TEST(Belief, LogOddsAndUncertaintyClip) {
  Belief b = make_belief(kGrid);
  MapConfig cfg;
  for (int n = 0; n < 10; ++n) integrate_ray(b, cfg, {0.5, 0.5}, 0.0, 3.7, 5.0);
  EXPECT_DOUBLE_EQ(b.logodds[4], 4.0);  // 10 x 0.55 = 5.5 clipped to 4
  EXPECT_NEAR(b.uncertainty[4], 0.7, 1e-12);
  for (int n = 0; n < 80; ++n) integrate_ray(b, cfg, {0.5, 0.5}, 0.0, 3.7, 5.0);
  EXPECT_DOUBLE_EQ(b.logodds[0], -4.0);  // 90 x -0.05 = -4.5 clipped to -4
  EXPECT_DOUBLE_EQ(b.uncertainty[0], 0.0);  // 90 x 0.03 > 1: floored at 0
  EXPECT_NEAR(b.occupancy[0], 1.0 / (1.0 + std::exp(4.0)), 1e-15);
}

TEST(Belief, PositiveFreeIncrementStillClipsAtTheTop) {
  // The config keeps logodds_free <= 0, and the map update then leaves out the upper clip on
  // free cells; an unchecked MapConfig with a positive one must still be clipped at the top.
  MapConfig cfg;
  cfg.logodds_free = 0.05;
  Belief b = make_belief(kGrid, cfg);
  for (int n = 0; n < 100; ++n) integrate_ray(b, cfg, {0.5, 0.5}, 0.0, 3.7, 5.0);
  ASSERT_EQ(b.logodds_steps[0], b.lattice.max);  // 100 x 0.05 = 5 clipped to 4
  EXPECT_DOUBLE_EQ(b.logodds[0], 4.0);
  const Pose2 pose{0.5, 0.5, 0.0};
  const RayFan fan = make_ray_fan(SensingConfig{});
  const std::vector<double> ranges(fan.cos.size(), 3.7);
  for (int n = 0; n < 100; ++n) integrate_scan(b, cfg, pose, fan, ranges, 5.0);
  for (size_t k = 0; k < b.logodds.size(); ++k) ASSERT_LE(b.logodds_steps[k], b.lattice.max) << k;
  EXPECT_DOUBLE_EQ(b.logodds[0], 4.0);
}

TEST(Belief, WallHitLandsOnBorderCell) {
  Belief b = make_belief(kGrid);
  MapConfig cfg;
  // A wall just outside x = 10: the hit at 9.5 m from x = 0.5 is on the border.
  integrate_ray(b, cfg, {0.5, 0.5}, 0.0, 9.5, 12.0);
  EXPECT_DOUBLE_EQ(b.logodds[9], 0.55);
  EXPECT_DOUBLE_EQ(b.logodds[8], -0.05);
}

TEST(Belief, JournalHoldsEveryClassChange) {
  // Whatever the decrement (the config allows [0, 1]; an unchecked MapConfig may hold any
  // number), every cell whose class an update changes is journaled, and any other entry is a
  // cell unknown before and after (which the consumer, comparing classes, skips).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const double decrement : {0.03, 0.0, 0.5, 1.0, -0.6, -0.03}) {
    MapConfig cfg;
    Belief b = make_belief(kGrid, cfg);
    b.journal_enabled = true;
    int changes = 0;
    for (int n = 0; n < 400; ++n) {
      // First some known cells (a decrement of 0.5), then the decrement under test: a
      // negative one takes known cells back to the unknown.
      cfg.uncertainty_decrement = n < 100 ? 0.5 : decrement;
      std::vector<CellClass> before(b.uncertainty.size());
      for (size_t k = 0; k < before.size(); ++k) before[k] = cell_class(b, k);
      b.class_changes.clear();
      const Vec2 origin{10.0 * unit(rng), 10.0 * unit(rng)};
      if (n % 5 == 4)
        integrate_contact(b, cfg, origin, {1.0, 0.0});
      else
        integrate_ray(b, cfg, origin, 6.3 * unit(rng), 6.0 * unit(rng), 5.0);
      std::vector<int> journaled(before.size(), 0);
      for (const int k : b.class_changes) journaled[static_cast<size_t>(k)] = 1;
      for (size_t k = 0; k < before.size(); ++k) {
        const CellClass now = cell_class(b, k);
        if (now != before[k]) {
          ++changes;
          EXPECT_TRUE(journaled[k]) << "decrement " << decrement << ", update " << n << ", cell " << k;
        } else if (journaled[k]) {
          EXPECT_EQ(now, CellClass::kUnknown) << "decrement " << decrement << ", cell " << k;
        }
      }
    }
    EXPECT_GT(changes, 0) << decrement;
  }
}

TEST(Belief, VisitDecay) {
  Belief b = make_belief(kGrid);
  MapConfig cfg;
  update_visits(b, cfg, {0.5, 0.5});
  update_visits(b, cfg, {0.5, 0.5});
  EXPECT_NEAR(b.visits[0], 0.995 + 1.0, 1e-12);
  update_visits(b, cfg, {5.5, 5.5});
  EXPECT_NEAR(b.visits[0], 0.995 * 1.995, 1e-12);
  EXPECT_DOUBLE_EQ(b.visits[55], 1.0);
}

TEST(Belief, WindowMean) {
  std::vector<double> m(100, 0.0);
  m[0] = 1.0;
  m[11] = 0.5;
  EXPECT_DOUBLE_EQ(window_mean(m, kGrid, 0, 0, 1), (1.0 + 0.5) / 4.0);  // corner: 2x2 cells
  EXPECT_DOUBLE_EQ(window_mean(m, kGrid, 1, 1, 1), 1.5 / 9.0);
  EXPECT_DOUBLE_EQ(window_mean(m, kGrid, 0, 0, 0), 1.0);
}

}  // namespace
}  // namespace aif

namespace aif {
namespace {

TEST(LogOddsLattice, DefaultsAreTwentiethsAndExact) {
  const LogOddsLattice l = make_lattice(MapConfig{});
  EXPECT_EQ(l.denominator, 20);  // -0.05, 0.55, -4, 4 are all multiples of 1/20
  EXPECT_EQ(l.free, -1);
  EXPECT_EQ(l.hit, 11);
  EXPECT_EQ(l.min, -80);
  EXPECT_EQ(l.max, 80);
  EXPECT_DOUBLE_EQ(l.probability(0), 0.5);
  EXPECT_DOUBLE_EQ(l.probability(11), 1.0 / (1.0 + std::exp(-0.55)));
}

TEST(LogOddsLattice, FinerIncrementsAndBadValues) {
  MapConfig cfg;
  cfg.logodds_free = -0.0333;
  EXPECT_EQ(make_lattice(cfg).denominator, 10000);
  cfg.logodds_free = -1.0 / 30.0;
  EXPECT_THROW(make_lattice(cfg), InputError);
}

TEST(LogOddsLattice, NoDriftOverLongSequences) {
  // 1000 x (+0.55 then 11 x -0.05) returns exactly to 0: the lattice sums are exact, where
  // repeated floating-point additions of 0.05 would drift.
  Belief b = make_belief(kGrid);
  MapConfig cfg;
  cfg.uncertainty_decrement = 0.0;
  for (int n = 0; n < 1000; ++n) {
    integrate_ray(b, cfg, {0.5, 0.5}, 0.0, 0.7, 5.0);  // hit in cell 1, free cell 0
    for (int m = 0; m < 11; ++m) integrate_ray(b, cfg, {0.5, 0.5}, 0.0, 1.7, 5.0);  // 1 free
  }
  EXPECT_EQ(b.logodds[1], 0.0);
  EXPECT_EQ(b.occupancy[1], 0.5);
}

}  // namespace
}  // namespace aif
