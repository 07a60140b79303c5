// The belief over the object's place (object search): Bayes' rule against hand-computed cases,
// the entropy, the prediction, the visible region, the estimate and the search goal.
#include "aif/object_belief.hpp"
#include "aif/rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "aif/world.hpp"
#include "box_room.hpp"

namespace aif {
namespace {

// A 2 x 2 grid of 1 m cells.
ObjectBelief four_cells() { return make_object_belief(GridGeometry{2, 2, 2.0, 2.0}); }

TEST(ObjectBelief, PriorIsUniformWithLog2CellsOfEntropy) {
  const ObjectBelief b = make_object_belief(GridGeometry{72, 72, 6.0, 6.0});
  ASSERT_EQ(b.probability.size(), 72u * 72u);
  for (double p : b.probability) EXPECT_DOUBLE_EQ(p, 1.0 / (72.0 * 72.0));
  EXPECT_NEAR(b.entropy_bits, std::log2(72.0 * 72.0), 1e-9);  // 12.34 bits
  EXPECT_FALSE(b.tracking);
}

TEST(ObjectBelief, EntropyOfASimpleBelief) {
  // -(1/2 log2 1/2 + 2 x 1/4 log2 1/4) = 1/2 + 1 = 1.5 bits; an empty cell adds nothing.
  const std::vector<double> p = {0.5, 0.25, 0.25, 0.0};
  EXPECT_DOUBLE_EQ(entropy_bits(p), 1.5);
  const std::vector<double> certain = {0.0, 1.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(entropy_bits(certain), 0.0);
}

TEST(ObjectBelief, OneCellSeenEmptyWithMissProbability) {
  // Prior 1/4 each. Cell 0 is seen and nothing detected, with miss probability 0.2:
  //   unnormalised  0.25 x 0.2 = 0.05, and 0.25 for the three unseen cells; sum 0.8;
  //   posterior     0.05 / 0.8 = 0.0625, 0.25 / 0.8 = 0.3125 (x 3).
  //   entropy       0.0625 x 4 + 3 x 0.3125 x (4 - log2 5) = 0.25 + 0.9375 x 1.678072
  //                 = 1.823192 bits (from 2 bits).
  ObjectBelief b = four_cells();
  const std::vector<int> seen = {0};
  update_without_detection(b, seen, 0.2);
  EXPECT_NEAR(b.probability[0], 0.0625, 1e-15);
  for (int k = 1; k < 4; ++k) EXPECT_NEAR(b.probability[static_cast<size_t>(k)], 0.3125, 1e-15);
  EXPECT_NEAR(b.entropy_bits, 0.25 + 0.9375 * (4.0 - std::log2(5.0)), 1e-12);
  EXPECT_NEAR(b.entropy_bits, 1.823192, 1e-6);

  // Seen again: 0.0625 x 0.2 = 0.0125 against 0.9375; 0.0125 / 0.95 = 0.013158.
  update_without_detection(b, seen, 0.2);
  EXPECT_NEAR(b.probability[0], 0.0125 / 0.95, 1e-15);
  EXPECT_NEAR(b.probability[1], 0.3125 / 0.95, 1e-15);
}

TEST(ObjectBelief, EverythingRuledOutStartsAgainFromThePrior) {
  ObjectBelief b = four_cells();
  const std::vector<int> all = {0, 1, 2, 3};
  update_without_detection(b, all, 0.0);  // a perfect detector saw every cell empty
  for (double p : b.probability) EXPECT_DOUBLE_EQ(p, 0.25);
}

TEST(ObjectBelief, PredictionMixesInTheUniformPrior) {
  ObjectBelief b = four_cells();
  b.probability = {1.0, 0.0, 0.0, 0.0};
  predict_object_belief(b, 0.1);  // 0.9 x p + 0.1 / 4
  EXPECT_DOUBLE_EQ(b.probability[0], 0.925);
  for (int k = 1; k < 4; ++k) EXPECT_DOUBLE_EQ(b.probability[static_cast<size_t>(k)], 0.025);
  predict_object_belief(b, 0.0);
  EXPECT_DOUBLE_EQ(b.probability[0], 0.925);
}

TEST(ObjectBelief, DetectionAgainstAHandComputedCase) {
  // Two 1 m cells side by side; exact positions (sigma 0): the Gaussian's variance is the
  // cell's own, (1 + 1) / 24 = 1/12 m^2 per axis. A detection at the centre of cell 0 is
  // 1 m from cell 1's centre: g1 / g0 = exp(-1 / (2 / 12)) = exp(-6), whatever the miss
  // probability. From the uniform prior: P(0) = 1 / (1 + exp(-6)) = 0.9975274.
  DetectionConfig cfg;
  cfg.position_sigma = 0.0;
  cfg.miss_probability = 0.3;
  cfg.false_probability = 0.0;
  ObjectBelief b = make_object_belief(GridGeometry{2, 1, 2.0, 1.0});
  update_with_detection(b, {0.5, 0.5}, 2, cfg);
  EXPECT_NEAR(b.probability[0], 1.0 / (1.0 + std::exp(-6.0)), 1e-12);
  EXPECT_NEAR(b.probability[1], std::exp(-6.0) / (1.0 + std::exp(-6.0)), 1e-12);

  // With false detections (alpha 0.5, two cells in view of 1 m^2 each): each cell's
  // likelihood gains alpha / A = 0.25 beside (1 - beta) g = 0.7 x 12 / (2 pi) x {1, e^-6}.
  cfg.false_probability = 0.5;
  ObjectBelief c = make_object_belief(GridGeometry{2, 1, 2.0, 1.0});
  update_with_detection(c, {0.5, 0.5}, 2, cfg);
  const double g0 = 0.7 * 12.0 / (2.0 * kPi), g1 = g0 * std::exp(-6.0);
  EXPECT_NEAR(c.probability[0], (g0 + 0.25) / (g0 + g1 + 0.5), 1e-12);
}

TEST(ObjectBelief, EstimateStartsRefinesAndIsDropped) {
  DetectionConfig cfg;
  cfg.gate = 0.3;
  cfg.drop_after = 3;
  ObjectBelief b = make_object_belief(GridGeometry{10, 10, 10.0, 10.0});
  const std::vector<int> none;
  ObjectDetection d;
  d.detected = true;
  d.position = {2.0, 2.0};
  update_estimate(b, d, none, cfg);
  ASSERT_TRUE(b.tracking);
  EXPECT_DOUBLE_EQ(b.estimate.x, 2.0);
  d.position = {2.2, 2.0};  // within the gate: the mean of the two
  update_estimate(b, d, none, cfg);
  EXPECT_DOUBLE_EQ(b.estimate.x, 2.1);
  d.position = {5.0, 5.0};  // beyond the gate: ignored while tracking
  update_estimate(b, d, none, cfg);
  EXPECT_DOUBLE_EQ(b.estimate.x, 2.1);
  // Nothing detected with the estimate's cell (2, 2) out of view: kept.
  const ObjectDetection nothing;
  for (int k = 0; k < 5; ++k) update_estimate(b, nothing, none, cfg);
  EXPECT_TRUE(b.tracking);
  // In view three steps in a row without a detection: dropped.
  const std::vector<int> in_view = {b.grid.cell_index(2.1, 2.0)};
  update_estimate(b, nothing, in_view, cfg);
  update_estimate(b, nothing, in_view, cfg);
  EXPECT_TRUE(b.tracking);
  update_estimate(b, nothing, in_view, cfg);
  EXPECT_FALSE(b.tracking);
}

TEST(ObjectBelief, ScenePriorWeighsTheRegionsAndTheMovesFollowIt) {
  // Three 1 m cells; a region holding the centre of cell 2 only (2.5, 0.5), weight 3, over a
  // background of 1: weights 1, 1, 4, so the prior is 1/6, 1/6, 4/6.
  const GridGeometry g{3, 1, 3.0, 1.0};
  const ObjectPrior prior{.background = 1.0, .regions = {{.center = {2.6, 0.5}, .size = {0.5, 0.5},
                                                          .yaw_deg = 0.0, .weight = 3.0}}};
  ObjectBelief b = make_object_belief(g, &prior);
  ASSERT_EQ(b.probability.size(), 3u);
  EXPECT_DOUBLE_EQ(b.probability[0], 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(b.probability[1], 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(b.probability[2], 4.0 / 6.0);
  // H = 2 (1/6) log2 6 + (2/3) log2 (3/2) = 1.2516 bits.
  EXPECT_NEAR(b.entropy_bits, 2.0 / 6.0 * std::log2(6.0) + 2.0 / 3.0 * std::log2(1.5), 1e-12);
  // The prediction moves the object to where the prior says: with m = 0.5 and P = (1, 0, 0),
  // P = 0.5 (1, 0, 0) + 0.5 (1/6, 1/6, 4/6) = (7/12, 1/12, 4/12).
  b.probability = {1.0, 0.0, 0.0};
  predict_object_belief(b, 0.5);
  EXPECT_DOUBLE_EQ(b.probability[0], 7.0 / 12.0);
  EXPECT_DOUBLE_EQ(b.probability[1], 1.0 / 12.0);
  EXPECT_DOUBLE_EQ(b.probability[2], 4.0 / 12.0);
  // Every cell seen empty with beta = 0: back to the prior, not to uniform.
  const std::vector<int> all = {0, 1, 2};
  update_without_detection(b, all, 0.0);
  EXPECT_DOUBLE_EQ(b.probability[2], 4.0 / 6.0);
  // A rotated region: 45 degrees about (1.5, 0.5), 1.2 x 0.2 m, holds cell 1's centre only.
  const ObjectPrior turned{.background = 0.0, .regions = {{.center = {1.5, 0.5}, .size = {1.2, 0.2},
                                                           .yaw_deg = 45.0, .weight = 2.0}}};
  const std::vector<double> p = prior_probability(g, turned);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], 0.0);
  EXPECT_EQ(p[1], 1.0);
  EXPECT_EQ(p[2], 0.0);
  // No weight anywhere: empty (the scene check refuses it).
  const ObjectPrior none{.background = 0.0, .regions = {}};
  EXPECT_TRUE(prior_probability(g, none).empty());
}

TEST(ObjectBelief, ScenePriorEqualsEveryCellTestedAgainstEveryRegion) {
  // prior_probability looks only at each region's bounding box; the reference tests every cell
  // against every region, adding the weights in the same order, so the two agree exactly.
  Rng rng(11);
  const GridGeometry g{53, 41, 7.3, 5.9};
  for (int trial = 0; trial < 20; ++trial) {
    ObjectPrior prior{.background = trial % 3 == 0 ? 0.0 : rng.uniform(0.0, 2.0), .regions = {}};
    const int n = 1 + trial % 6;
    for (int k = 0; k < n; ++k) {
      prior.regions.push_back({.center = {rng.uniform(-1.0, 8.3), rng.uniform(-1.0, 6.9)},
                               .size = {rng.uniform(0.05, 4.0), rng.uniform(0.05, 4.0)},
                               .yaw_deg = rng.uniform(-360.0, 360.0),
                               .weight = rng.uniform(0.0, 50.0)});
    }
    std::vector<double> reference(static_cast<size_t>(g.size()));
    double sum = 0.0;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        double w = prior.background;
        for (const PriorRegion& r : prior.regions)
          if (rectangle_contains(r.center, r.size, r.yaw_deg, {g.center_x(i), g.center_y(j)})) w += r.weight;
        reference[static_cast<size_t>(g.index(i, j))] = w;
        sum += w;
      }
    const std::vector<double> p = prior_probability(g, prior);
    if (!(sum > 0.0)) {
      EXPECT_TRUE(p.empty()) << "trial " << trial;
      continue;
    }
    ASSERT_EQ(p.size(), reference.size());
    for (size_t k = 0; k < p.size(); ++k) ASSERT_EQ(p[k], reference[k] / sum) << "trial " << trial << " cell " << k;
  }
}

TEST(ObjectBelief, SearchGoalTradesMassForCostToGo) {
  SearchConfig cfg;
  cfg.window = 0;
  cfg.look_cost = 1.0;
  ObjectBelief b = make_object_belief(GridGeometry{3, 1, 3.0, 1.0});
  const double inf = std::numeric_limits<double>::infinity();
  // 0.6 at 2 m scores 0.6 / 3 = 0.2; 0.4 at 0 m scores 0.4 / 1 = 0.4: the near one.
  b.probability = {0.4, 0.0, 0.6};
  std::vector<double> d = {0.0, 1.0, 2.0};
  Vec2 g = choose_search_goal(b, d, {0.5, 0.5}, cfg);
  EXPECT_DOUBLE_EQ(g.x, 0.5);
  // 0.9 at 2 m (0.3) beats 0.1 at 0 m (0.1).
  b.probability = {0.1, 0.0, 0.9};
  g = choose_search_goal(b, d, {0.5, 0.5}, cfg);
  EXPECT_DOUBLE_EQ(g.x, 2.5);
  // A cell the robot cannot reach is never the goal, however much it holds.
  d = {0.0, 1.0, inf};
  g = choose_search_goal(b, d, {0.5, 0.5}, cfg);
  EXPECT_DOUBLE_EQ(g.x, 0.5);
  // With a window of one cell each goal collects its neighbours' reachable mass: cell 0 has
  // 0.1 / (0 + 1) = 0.1, the middle one (0.1 + 0) / (1 + 1) = 0.05 (cell 2's 0.9 is out of
  // reach and counts for no goal).
  cfg.window = 1;
  g = choose_search_goal(b, d, {0.5, 0.5}, cfg);
  EXPECT_DOUBLE_EQ(g.x, 0.5);
  // Nothing reachable: the straight-line distance from the robot stands in.
  d = {inf, inf, inf};
  cfg.window = 0;
  g = choose_search_goal(b, d, {0.5, 0.5}, cfg);
  EXPECT_DOUBLE_EQ(g.x, 2.5);  // 0.9 / (2 + 1) = 0.3 > 0.1 / 1
}

TEST(ObjectBelief, SearchGoalKeepsThePreviousWhileItScoresNearTheBest) {
  SearchConfig cfg;
  cfg.window = 0;
  cfg.look_cost = 1.0;
  cfg.goal_hysteresis = 0.3;
  ObjectBelief b = make_object_belief(GridGeometry{3, 1, 3.0, 1.0});
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> d = {0.0, 1.0, 2.0};
  // Scores 0.3 / 1 = 0.3, 0.2 / 2 = 0.1, 0.5 / 3 = 0.1667: cell 0 is the best.
  b.probability = {0.3, 0.2, 0.5};
  EXPECT_DOUBLE_EQ(choose_search_goal(b, d, {0.5, 0.5}, cfg).x, 0.5);
  // Cell 2 was last step's goal: 0.1667 < 0.7 x 0.3 = 0.21, so the best replaces it.
  EXPECT_DOUBLE_EQ(choose_search_goal(b, d, {0.5, 0.5}, cfg, Vec2{2.5, 0.5}).x, 0.5);
  // 0.22, 0.2 / 2 = 0.1, 0.58 / 3 = 0.1933 >= 0.7 x 0.22 = 0.154: the previous goal stays...
  b.probability = {0.22, 0.2, 0.58};
  EXPECT_DOUBLE_EQ(choose_search_goal(b, d, {0.5, 0.5}, cfg, Vec2{2.5, 0.5}).x, 2.5);
  // ... but not without hysteresis, nor without a previous goal, nor once out of reach.
  SearchConfig greedy = cfg;
  greedy.goal_hysteresis = 0.0;
  EXPECT_DOUBLE_EQ(choose_search_goal(b, d, {0.5, 0.5}, greedy, Vec2{2.5, 0.5}).x, 0.5);
  EXPECT_DOUBLE_EQ(choose_search_goal(b, d, {0.5, 0.5}, cfg).x, 0.5);
  const std::vector<double> walled = {0.0, 1.0, inf};
  EXPECT_DOUBLE_EQ(choose_search_goal(b, walled, {0.5, 0.5}, cfg, Vec2{2.5, 0.5}).x, 0.5);
}

// The shared 4 m room, its box covering [1.5, 2.5] x [1.5, 2.5].
Scene belief_box_room() { return testing_rooms::box_room({3.2, 0.8}); }

TEST(ObjectBelief, VisibleRegionEndsWhereTheScanSaw) {
  const Config c;
  const Scene scene = belief_box_room();
  const World w(scene, c, {3.2, 0.8});
  const GridGeometry g{48, 48, 4.0, 4.0};
  const RayFan fan = make_ray_fan(c.sensing);
  const Pose2 pose{0.5, 2.0, 0.0};  // facing the box's face x = 1.5, 1 m ahead
  std::vector<double> ranges(fan.angles.size());
  w.cast_rays(pose, fan.angles, c.sensing.range, ranges);
  std::vector<int> v;
  visible_cells(g, c.task.detection, pose, fan, ranges, 0.5 * c.object.size, c.robot.radius, v);
  auto seen = [&](double x, double y) {
    return std::binary_search(v.begin(), v.end(), g.cell_index(x, y));
  };
  EXPECT_TRUE(seen(1.0, 2.0));    // in front of the box
  EXPECT_TRUE(seen(1.45, 2.0));   // against its face (the object's half size is slack)
  EXPECT_FALSE(seen(2.0, 2.0));   // inside it
  EXPECT_FALSE(seen(3.0, 2.0));   // behind it
  EXPECT_FALSE(seen(0.1, 2.0));   // behind the robot
  EXPECT_FALSE(seen(1.0, 3.5));   // outside the field of view (72 deg off the heading)
  EXPECT_TRUE(seen(0.5, 2.0));    // under the body: the object would have been pushed away
  // Beyond the detection range (2.5 m), over open floor: facing +x from (0.5, 0.4).
  const Pose2 low{0.5, 0.4, 0.0};
  w.cast_rays(low, fan.angles, c.sensing.range, ranges);
  visible_cells(g, c.task.detection, low, fan, ranges, 0.5 * c.object.size, c.robot.radius, v);
  EXPECT_TRUE(seen(2.5, 0.4));
  EXPECT_FALSE(seen(3.5, 0.4));
}

// visible_cells by its definition, every cell of the range's box tested in full (hypot, atan2,
// asin), without the shortcuts that skip cells too far or behind.
std::vector<int> visible_by_definition(const GridGeometry& g, const DetectionConfig& cfg,
                                       const Pose2& pose, const RayFan& fan,
                                       const std::vector<double>& ranges, double slack,
                                       double body_radius) {
  std::vector<int> out;
  const size_t n = std::min(fan.angles.size(), ranges.size());
  const double margin = 0.5 * std::hypot(g.cell_w(), g.cell_h());
  const double half_fov = 0.5 * deg_to_rad(cfg.fov_deg);
  const double a0 = fan.angles.front(), a1 = fan.angles[n - 1];
  const double step = n > 1 ? (a1 - a0) / static_cast<double>(n - 1) : 0.0;
  for (int j = g.row(pose.y - cfg.range); j <= g.row(pose.y + cfg.range); ++j)
    for (int i = g.col(pose.x - cfg.range); i <= g.col(pose.x + cfg.range); ++i) {
      const double dx = g.center_x(i) - pose.x, dy = g.center_y(j) - pose.y;
      const double r = std::hypot(dx, dy);
      if (r + margin <= body_radius) {
        out.push_back(g.index(i, j));
        continue;
      }
      if (r <= margin || r + margin > cfg.range) continue;
      const double phi = wrap_angle(std::atan2(dy, dx) - pose.theta);
      const double spread = std::asin(std::min(1.0, margin / r));
      if (std::abs(phi) + spread > half_fov) continue;
      if (phi - spread < a0 || phi + spread > a1) continue;
      int lo = 0, hi = 0;
      if (n > 1) {
        lo = std::clamp(static_cast<int>(std::floor((phi - spread - a0) / step)), 0, static_cast<int>(n) - 1);
        hi = std::clamp(static_cast<int>(std::ceil((phi + spread - a0) / step)), 0, static_cast<int>(n) - 1);
      }
      double reach = std::numeric_limits<double>::infinity();
      for (int k = lo; k <= hi; ++k) reach = std::min(reach, ranges[static_cast<size_t>(k)]);
      if (r + margin > reach + slack) continue;
      out.push_back(g.index(i, j));
    }
  return out;
}

// The shortcuts change no cell: random poses, ranges, fields of view (narrow, the scan's, wider
// than it, all round) and body radii (none, the robot's, past the range), scans of random ranges.
TEST(ObjectBelief, VisibleRegionSkipsOnlyCellsItsTestsWouldSkip) {
  Rng rng(43);
  const GridGeometry grids[] = {{72, 72, 6.0, 6.0}, {41, 29, 5.0, 3.5}};
  const double fovs[] = {0.05, 30.0, 90.0, 179.9, 240.0, 360.0};
  size_t cells = 0;
  for (const GridGeometry& g : grids)
    for (int trial = 0; trial < 300; ++trial) {
      SensingConfig sensing;
      sensing.fov_deg = rng.uniform(60.0, 300.0);
      const RayFan fan = make_ray_fan(sensing);
      std::vector<double> ranges(fan.angles.size());
      for (double& r : ranges) r = rng.uniform(0.1, 4.0);
      DetectionConfig det;
      det.fov_deg = fovs[trial % 6];
      det.range = trial % 7 == 0 ? 0.05 : rng.uniform(0.3, 4.0);
      const double body = trial % 5 == 0 ? 0.0 : (trial % 5 == 1 ? 5.0 : 0.25);
      const Pose2 pose{rng.uniform(0.0, g.width), rng.uniform(0.0, g.height), rng.uniform(-kPi, kPi)};
      std::vector<int> v;
      visible_cells(g, det, pose, fan, ranges, 0.04, body, v);
      const std::vector<int> want = visible_by_definition(g, det, pose, fan, ranges, 0.04, body);
      EXPECT_EQ(v, want) << "trial " << trial << " fov " << det.fov_deg << " range " << det.range;
      cells += want.size();
      if (::testing::Test::HasFailure()) return;
    }
  EXPECT_GT(cells, 20000u);
}

}  // namespace
}  // namespace aif
