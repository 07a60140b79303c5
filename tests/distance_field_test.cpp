// The navigator's distance field (src/agent/distance_field.hpp): against a brute-force
// Bellman-Ford reference of the same metric on random maps (exact equality), the optimistic
// cost of unknown cells by hand, and the incremental repair against a full recomputation after
// random map edits (exact equality), and the lazy search's answers against a complete search's
// (exact equality).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "aif/belief.hpp"
#include "agent/distance_field.hpp"
#include "aif/rng.hpp"
#include "infinity.hpp"

namespace aif {
namespace {

using aif::testing::kInf;

void set_class(Belief& b, int k, CellClass c) {
  const auto i = static_cast<size_t>(k);
  b.uncertainty[i] = c == CellClass::kUnknown ? 1.0 : 0.5;
  b.logodds_steps[i] = c == CellClass::kOccupied ? 10 : (c == CellClass::kFree ? -10 : 0);
  b.class_changes.push_back(k);
}

Belief random_belief(const GridGeometry& g, Rng& rng, double p_occupied, double p_unknown) {
  Belief b = make_belief(g);
  for (int k = 0; k < g.size(); ++k) {
    const double u = rng.uniform01();
    set_class(b, k, u < p_occupied ? CellClass::kOccupied
                    : u < p_occupied + p_unknown ? CellClass::kUnknown
                                                 : CellClass::kFree);
  }
  b.class_changes.clear();
  return b;
}

// A burst of `edits` map edits as a scan makes them: cells drawn within `reach` cells of
// (ci, cj) (clamped to the grid), each occupied when its draw u < occupied_below, unknown when
// u < unknown_below, else free.
void distance_field_scan_edits(Belief& b, Rng& rng, int ci, int cj, int edits, int reach,
                               double occupied_below, double unknown_below) {
  const GridGeometry& g = b.grid;
  const auto span = static_cast<uint64_t>(2 * reach + 1);
  for (int e = 0; e < edits; ++e) {
    const int i = std::clamp(ci + static_cast<int>(rng.next_u64() % span) - reach, 0, g.nx - 1);
    const int j = std::clamp(cj + static_cast<int>(rng.next_u64() % span) - reach, 0, g.ny - 1);
    const double u = rng.uniform01();
    set_class(b, g.index(i, j), u < occupied_below ? CellClass::kOccupied
                                : u < unknown_below ? CellClass::kUnknown
                                                    : CellClass::kFree);
  }
}

// The metric of distance_field.hpp written out plainly: costs by brute force over all occupied
// cells, then Bellman-Ford sweeps until nothing changes.
std::vector<double> reference_field(const Belief& b, const DistanceFieldParams& p, Vec2 goal) {
  const GridGeometry& g = b.grid;
  const double cw = g.cell_w(), ch = g.cell_h();
  const auto n = static_cast<size_t>(g.size());
  std::vector<double> cost(n);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double x = g.center_x(i), y = g.center_y(j);
      const double edge = std::min(std::min(x, g.width - x), std::min(y, g.height - y));
      double nearest = kInf;  // to an occupied cell's centre
      for (int jj = 0; jj < g.ny; ++jj)
        for (int ii = 0; ii < g.nx; ++ii)
          if (cell_class(b, static_cast<size_t>(g.index(ii, jj))) == CellClass::kOccupied)
            nearest = std::min(nearest, std::hypot(std::abs(ii - i) * cw, std::abs(jj - j) * ch));
      const CellClass c = cell_class(b, static_cast<size_t>(g.index(i, j)));
      const double base = c == CellClass::kUnknown ? p.unknown_cost : 1.0;
      const bool blocked = edge < p.lethal || nearest <= p.lethal;
      const bool inflated = edge < p.inflation || nearest <= p.inflation;
      cost[static_cast<size_t>(g.index(i, j))] =
          blocked ? kInf : (inflated ? base * p.inflation_cost : base);
    }
  auto ok = [&](int i, int j) { return g.inside(i, j) && cost[static_cast<size_t>(g.index(i, j))] < kInf; };
  std::vector<double> d(n, kInf);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double r = std::sqrt((g.center_x(i) - goal.x) * (g.center_x(i) - goal.x) +
                                 (g.center_y(j) - goal.y) * (g.center_y(j) - goal.y));
      if (ok(i, j) && r <= p.goal_reach) d[static_cast<size_t>(g.index(i, j))] = r;
    }
  for (bool changed = true; changed;) {
    changed = false;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        if (!ok(i, j)) continue;
        const auto v = static_cast<size_t>(g.index(i, j));
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            if ((di == 0 && dj == 0) || !ok(i + di, j + dj)) continue;
            if (di != 0 && dj != 0 && !(ok(i + di, j) && ok(i, j + dj))) continue;
            const auto u = static_cast<size_t>(g.index(i + di, j + dj));
            const double w =
                std::hypot(std::abs(di) * cw, std::abs(dj) * ch) * 0.5 * (cost[u] + cost[v]);
            if (d[u] + w < d[v]) {
              d[v] = d[u] + w;
              changed = true;
            }
          }
      }
  }
  return d;
}

void expect_same(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size());
  int differ = 0;
  for (size_t k = 0; k < a.size(); ++k)
    if (!(a[k] == b[k] || (std::isinf(a[k]) && std::isinf(b[k])))) ++differ;
  EXPECT_EQ(differ, 0) << what << ": cells that differ";
}

TEST(DistanceField, EqualsBruteForceReferenceOnRandomMaps) {
  Rng rng(7);
  for (int trial = 0; trial < 12; ++trial) {
    const int nx = 10 + static_cast<int>(rng.next_u64() % 30), ny = 10 + static_cast<int>(rng.next_u64() % 30);
    const GridGeometry g{nx, ny, nx * 0.1, ny * (0.08 + 0.04 * rng.uniform01())};
    Belief b = random_belief(g, rng, 0.08, 0.3);
    DistanceFieldParams p;
    p.lethal = 0.05 + 0.15 * rng.uniform01();
    p.inflation = p.lethal + 0.2 * rng.uniform01();
    p.inflation_cost = 1.0 + 2.0 * rng.uniform01();
    p.unknown_cost = 1.0 + rng.uniform01();
    p.goal_reach = 0.1 + 0.3 * rng.uniform01();
    const Vec2 goal{rng.uniform(0.0, g.width), rng.uniform(0.0, g.height)};
    DistanceField f(g, p);
    f.update(b, goal);
    expect_same(f.values(), reference_field(b, p, goal), "full computation vs reference");
  }
}

TEST(DistanceField, UnknownCellsArePassableAtTheirExtraCost) {
  // An unseen 2 m x 1 m room of 0.1 m cells, no inflation beyond the edge cells: the goal at
  // the centre of cell (3, 5). Along row 5 every edge costs 0.1 x 1.5, so cell (3 + n, 5) is
  // 0.15 n from the source at the goal itself.
  const GridGeometry g{20, 10, 2.0, 1.0};
  Belief b = make_belief(g);
  DistanceFieldParams p;
  p.lethal = p.inflation = 0.04;
  p.unknown_cost = 1.5;
  p.goal_reach = 0.01;
  DistanceField f(g, p);
  const Vec2 goal{g.center_x(3), g.center_y(5)};
  f.update(b, goal);
  EXPECT_EQ(f.values()[static_cast<size_t>(g.index(3, 5))], 0.0);
  EXPECT_NEAR(f.values()[static_cast<size_t>(g.index(13, 5))], 10 * 0.15, 1e-12);
  // Seen and free, the same row costs 0.1 per cell.
  for (int i = 0; i < g.nx; ++i) set_class(b, g.index(i, 5), CellClass::kFree);
  f.update(b, goal);
  EXPECT_NEAR(f.values()[static_cast<size_t>(g.index(13, 5))], 10 * 0.1, 1e-12);
  // A point halfway between two centres adds its distance to the nearer one.
  EXPECT_NEAR(f.distance({g.center_x(13) + 0.03, g.center_y(5)}), 1.0 + 0.03, 1e-12);
  // The way down the row: descent points along -x.
  const Vec2 dir = f.descent({g.center_x(13), g.center_y(5)});
  EXPECT_NEAR(dir.x, -1.0, 1e-12);
  EXPECT_NEAR(dir.y, 0.0, 1e-12);
}

TEST(DistanceField, AWallWithADoorIsWalkedAround) {
  // 4 m x 4 m, 0.1 m cells, a wall along x = 2 with a door at y in [3.2, 3.6]: from (1, 1) to
  // the goal at (3, 1) the way leads through the door, far longer than the straight 2 m.
  const GridGeometry g{40, 40, 4.0, 4.0};
  Belief b = make_belief(g);
  for (int k = 0; k < g.size(); ++k) set_class(b, k, CellClass::kFree);
  for (int j = 0; j < g.ny; ++j) {
    const double y = g.center_y(j);
    if (y > 3.2 && y < 3.6) continue;
    set_class(b, g.index(20, j), CellClass::kOccupied);
  }
  b.class_changes.clear();
  DistanceFieldParams p;
  p.lethal = p.inflation = 0.1;
  DistanceField f(g, p);
  f.update(b, {3.05, 1.05});
  const double d = f.distance({1.05, 1.05});
  // Around through the door: at least the two straight legs to the door's centre, (1, 1) ->
  // (2, 3.4) -> (3, 1), at most 15% more (8-connected paths are longer than straight lines).
  const double legs = 2 * std::hypot(1.0, 2.4);
  EXPECT_GT(d, legs - 0.3);
  EXPECT_LT(d, 1.15 * legs);
  // Heading from (1, 1): up toward the door, not straight at the goal.
  const Vec2 dir = f.descent({1.05, 1.05});
  EXPECT_GT(dir.y, 0.5);
  expect_same(f.values(), reference_field(b, p, {3.05, 1.05}), "door room vs reference");
}

TEST(DistanceField, IncrementalRepairEqualsFullRecomputation) {
  Rng rng(11);
  for (int trial = 0; trial < 6; ++trial) {
    const GridGeometry g{48, 40, 4.8, 4.0};
    Belief b = random_belief(g, rng, 0.03, 0.6);
    DistanceFieldParams p;
    p.lethal = 0.1 + 0.1 * rng.uniform01();
    p.inflation = p.lethal + 0.15 * rng.uniform01();
    p.inflation_cost = 1.0 + rng.uniform01();
    p.unknown_cost = 1.0 + rng.uniform01();
    const Vec2 goal{rng.uniform(0.5, 4.3), rng.uniform(0.5, 3.5)};
    DistanceField incremental(g, p);
    incremental.update(b, goal);
    for (int round = 0; round < 40; ++round) {
      // A burst of edits somewhere, as a scan makes them: some cells seen, some flipping.
      const int ci = static_cast<int>(rng.next_u64() % 48), cj = static_cast<int>(rng.next_u64() % 40);
      const int edits = 1 + static_cast<int>(rng.next_u64() % 25);
      distance_field_scan_edits(b, rng, ci, cj, edits, 4, 0.3, 0.4);
      incremental.update(b, goal);
      DistanceField full(g, p);
      full.update(b, goal);
      expect_same(incremental.values(), full.values(), "incremental vs full");
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_EQ(incremental.full_recomputations(), 1);
    expect_same(incremental.values(), reference_field(b, p, goal), "after the edits vs reference");
  }
}

// The lazy search answers every question as a complete search does, to the last bit: a robot
// walks about a map that keeps changing (repaired every few steps, as the episode does), the
// field is aimed at it, and its answers near the robot and far from it are compared with those
// of a field that has finished its search over the map as of the last repair.
TEST(DistanceField, LazyAnswersEqualACompleteSearch) {
  Rng rng(23);
  for (int trial = 0; trial < 6; ++trial) {
    const GridGeometry g{60, 48, 6.0, 4.8};
    Belief b = random_belief(g, rng, 0.02, 0.7);
    DistanceFieldParams p;
    p.lethal = 0.1 + 0.1 * rng.uniform01();
    p.inflation = p.lethal + 0.25 * rng.uniform01();
    p.inflation_cost = 1.0 + 2.0 * rng.uniform01();
    p.unknown_cost = 1.0 + rng.uniform01();
    Vec2 goal{rng.uniform(0.5, 5.5), rng.uniform(0.5, 4.3)};
    Vec2 robot{rng.uniform(0.5, 5.5), rng.uniform(0.5, 4.3)};
    DistanceField lazy(g, p);
    lazy.update(b, goal);
    Belief repaired = b;  // the map as the lazy field's values see it
    for (int step = 0; step < 120; ++step) {
      robot.x = std::clamp(robot.x + rng.uniform(-0.08, 0.08), 0.1, 5.9);
      robot.y = std::clamp(robot.y + rng.uniform(-0.08, 0.08), 0.1, 4.7);
      if (step % 40 == 39) goal = {rng.uniform(0.5, 5.5), rng.uniform(0.5, 4.3)};  // a new goal
      // A scan's worth of edits around the robot.
      const int ci = g.col(robot.x), cj = g.row(robot.y);
      const int edits = static_cast<int>(rng.next_u64() % 12);
      distance_field_scan_edits(b, rng, ci, cj, edits, 7, 0.25, 0.3);
      const bool moved_goal = step % 40 == 39;
      if (lazy.follow(b, goal) && step % 3 == 0) lazy.repair();
      if (moved_goal || !lazy.repair_pending()) repaired = b;
      lazy.aim(robot, 0.3);
      DistanceField complete(g, p);
      Belief copy = repaired;
      complete.update(copy, lazy.goal());
      (void)complete.values();  // finishes its search
      for (int q = 0; q < 12; ++q) {
        const double r = q < 9 ? 0.35 : 3.0;  // mostly where the field is aimed, some far away
        const Vec2 at{std::clamp(robot.x + rng.uniform(-r, r), 0.0, 6.0),
                      std::clamp(robot.y + rng.uniform(-r, r), 0.0, 4.8)};
        const DistanceField::Answer a = lazy.query(at, 4), want = complete.query(at, 4);
        EXPECT_TRUE(a.distance == want.distance ||
                    (std::isinf(a.distance) && std::isinf(want.distance)))
            << "trial " << trial << " step " << step << ": " << a.distance << " vs " << want.distance;
        EXPECT_EQ(a.direction.x, want.direction.x) << "trial " << trial << " step " << step;
        EXPECT_EQ(a.direction.y, want.direction.y) << "trial " << trial << " step " << step;
        EXPECT_EQ(lazy.distance(at), a.distance);
        if (::testing::Test::HasFailure()) return;
      }
    }
    // And once finished, every value is the complete search's.
    lazy.repair();
    Belief copy = b;
    DistanceField complete(g, p);
    complete.update(copy, lazy.goal());
    expect_same(lazy.values(), complete.values(), "lazy, finished, vs complete");
  }
}

// distance(p) by its definition, near the grid's edges and corners too, where some of the 3 x 3
// cells around p's cell lie outside the grid (the field's padding ring stands for them).
TEST(DistanceField, DistanceIsTheMinimumOverTheCellsAroundEvenAtTheEdges) {
  Rng rng(31);
  const GridGeometry g{30, 24, 3.0, 2.4};
  const double cw = g.cell_w(), ch = g.cell_h();
  int finite = 0;
  for (int trial = 0; trial < 8; ++trial) {
    Belief b = random_belief(g, rng, 0.02, 0.5);
    DistanceFieldParams p;
    p.lethal = 0.05;  // cells next to the room's edge stay passable
    p.inflation = 0.1;
    // The goal anywhere, or along an edge (then the cheapest cells around a point near that
    // edge are often the ones beside it, on the grid's border).
    Vec2 goal{rng.uniform(0.2, 2.8), rng.uniform(0.2, 2.2)};
    if (trial % 2) goal.x = trial % 4 == 1 ? 0.06 : 2.94;
    if (trial >= 4) goal.y = trial % 4 < 2 ? 0.06 : 2.34;
    DistanceField f(g, p);
    f.update(b, goal);
    const std::vector<double> v = f.values();
    for (int n = 0; n < 1000; ++n) {
      // Along a side, or in a corner, or anywhere; exactly on the edge now and then.
      Vec2 at{rng.uniform(0.0, g.width), rng.uniform(0.0, g.height)};
      if (n % 4 != 3) at.x = n % 2 ? rng.uniform(0.0, 1.5 * cw) : g.width - rng.uniform(0.0, 1.5 * cw);
      if (n % 4 >= 2) at.y = n % 8 < 4 ? rng.uniform(0.0, 1.5 * ch) : g.height - rng.uniform(0.0, 1.5 * ch);
      if (n % 16 == 0) at.x = n % 32 ? 0.0 : g.width;
      const int i = g.col(at.x), j = g.row(at.y);
      double want = kInf;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          if (!g.inside(i + di, j + dj)) continue;
          const double d = v[static_cast<size_t>(g.index(i + di, j + dj))];
          if (d < kInf)
            want = std::min(want, d + std::hypot(at.x - g.center_x(i + di), at.y - g.center_y(j + dj)));
        }
      finite += want < kInf;
      EXPECT_EQ(f.distance(at), want) << "trial " << trial << std::hexfloat << " " << at.x << " " << at.y;
      if (::testing::Test::HasFailure()) return;
    }
  }
  EXPECT_GT(finite, 6000);
}

// The cell a question starts from (the one its direction points at with no steps down the path)
// is the first in row order among the cells around p that give the least sum, also when several
// tie. On a grid of binary cell sizes, with the goal at a cell centre and p at cell corners and
// edge midpoints, symmetric cells tie exactly.
TEST(DistanceField, AQuestionStartsFromTheFirstOfEqualCells) {
  const GridGeometry g{24, 24, 3.0, 3.0};  // 0.125 m cells
  Rng rng(37);
  int ties = 0;
  for (int trial = 0; trial < 4; ++trial) {
    Belief b = trial == 0 ? make_belief(g) : random_belief(g, rng, 0.03, 0.5);
    DistanceFieldParams p;
    p.lethal = 0.05;
    p.inflation = 0.1;
    const Vec2 goal{g.center_x(11), g.center_y(12)};
    DistanceField f(g, p);
    f.update(b, goal);
    const std::vector<double> v = f.values();
    // Quarter cells (corners, midpoints, centres), then points far outside the grid (their
    // cells are the border's; past 1.34e154 the squared offsets overflow).
    std::vector<Vec2> points;
    for (int qj = 1; qj < 4 * g.ny; ++qj)
      for (int qi = 1; qi < 4 * g.nx; ++qi) points.push_back({qi * 0.03125, qj * 0.03125});
    for (double far : {1e200, -1e200, 1e160, 1.4e154, 1e154, -7.0, 40.0})
      points.insert(points.end(), {{far, 1.0}, {1.0, far}, {far, far}, {far, -far}});
    for (const Vec2 at : points) {
      {
        const int i = g.col(at.x), j = g.row(at.y);
        double best = kInf;
        int bi = 0, bj = 0, equal = 0;
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            if (!g.inside(i + di, j + dj)) continue;
            const double d = v[static_cast<size_t>(g.index(i + di, j + dj))];
            if (!(d < kInf)) continue;
            const double sum = d + std::hypot(std::abs(at.x - g.center_x(i + di)),
                                              std::abs(at.y - g.center_y(j + dj)));
            if (sum < best) {
              best = sum;
              bi = i + di;
              bj = j + dj;
              equal = 1;
            } else if (sum == best) {
              ++equal;
            }
          }
        if (!(best < kInf)) continue;
        ties += equal > 1;
        const double dx = g.center_x(bi) - at.x, dy = g.center_y(bj) - at.y, r = std::hypot(dx, dy);
        const Vec2 want = r > 1e-9 ? Vec2{dx / r, dy / r} : Vec2{1.0, 0.0};
        const DistanceField::Answer a = f.query(at, 0);
        EXPECT_EQ(a.distance, best) << "trial " << trial << " at " << at.x << " " << at.y;
        EXPECT_EQ(a.direction.x, want.x) << "trial " << trial << " at " << at.x << " " << at.y;
        EXPECT_EQ(a.direction.y, want.y) << "trial " << trial << " at " << at.x << " " << at.y;
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
  EXPECT_GT(ties, 200);
}

// The point of the laziness: with the goal and the robot close together in a large open room,
// answering about the robot expands a small part of what a complete search does.
TEST(DistanceField, ALazySearchExpandsOnlyWhatTheQuestionsNeed) {
  const GridGeometry g{144, 144, 12.0, 12.0};
  Belief b = make_belief(g);
  DistanceFieldParams p;
  DistanceField lazy(g, p);
  lazy.update(b, {6.0, 6.0});
  lazy.aim({7.0, 6.0}, 0.3);
  const double d = lazy.distance({7.0, 6.0});
  EXPECT_NEAR(d, 1.0 * p.unknown_cost, 0.1);
  DistanceField complete(g, p);
  complete.update(b, {6.0, 6.0});
  (void)complete.values();
  EXPECT_EQ(complete.distance({7.0, 6.0}), d);
  EXPECT_GT(complete.expanded_cells(), 10000);
  EXPECT_LT(lazy.expanded_cells(), complete.expanded_cells() / 20);
}

TEST(DistanceField, TheJournalRecordsClassChangesOfTheScan) {
  const GridGeometry g{72, 72, 6.0, 6.0};
  MapConfig map;
  Belief b = make_belief(g, map);
  b.journal_enabled = true;
  integrate_ray(b, map, {1.0, 1.0}, 0.0, 1.0, 4.0);  // free to x = 2, a hit there
  // Every cell the ray traversed changed from unknown: (1, 1) to (2, 1) is 13 cells (12 free,
  // the 13th, at x = 2.0 + 1e-6, hit).
  EXPECT_EQ(b.class_changes.size(), 13u);
  EXPECT_EQ(cell_class(b, static_cast<size_t>(b.class_changes.back())), CellClass::kOccupied);
  b.class_changes.clear();
  integrate_ray(b, map, {1.0, 1.0}, 0.0, 1.0, 4.0);  // the same evidence again: no change
  EXPECT_TRUE(b.class_changes.empty());
  Belief quiet = make_belief(g, map);  // off by default: nothing recorded
  integrate_ray(quiet, map, {1.0, 1.0}, 0.0, 1.0, 4.0);
  EXPECT_TRUE(quiet.class_changes.empty());
}

}  // namespace
}  // namespace aif
