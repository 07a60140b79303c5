#include "aif/object_belief.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aif {

namespace {

// The estimate is the mean of at most this many detections (the last one weighs 1 / this at
// least), so it follows an object the robot pushes while it reaches for it.
constexpr int kEstimateMemory = 4;

// Back to the prior (in the grid's own memory: Python's view aliases it).
void fill_prior(ObjectBelief& b) {
  const auto n = static_cast<size_t>(b.grid.size());
  if (b.prior.empty()) b.probability.assign(n, 1.0 / static_cast<double>(n));
  else b.probability.assign(b.prior.begin(), b.prior.end());
}

// Divides by the sum; false (nothing changed) when the sum is not a positive finite number.
bool normalise(std::vector<double>& p) {
  double sum = 0.0;
  for (double x : p) sum += x;
  if (!(sum > 0.0) || !std::isfinite(sum)) return false;
  const double inv = 1.0 / sum;
  for (double& x : p) x *= inv;
  return true;
}

}  // namespace

std::vector<double> prior_probability(const GridGeometry& g, const ObjectPrior& prior) {
  std::vector<double> p(static_cast<size_t>(g.size()), prior.background);
  // Each region adds its weight to the cells whose centres it holds, looking only at the cells
  // of its bounding box (a region costs its own cells, not the grid's), in the regions' order.
  for (const PriorRegion& r : prior.regions) {
    const double yaw = deg_to_rad(r.yaw_deg);
    const double hx = 0.5 * (std::abs(std::cos(yaw)) * r.size[0] + std::abs(std::sin(yaw)) * r.size[1]);
    const double hy = 0.5 * (std::abs(std::sin(yaw)) * r.size[0] + std::abs(std::cos(yaw)) * r.size[1]);
    const double x0 = r.center[0] - hx, x1 = r.center[0] + hx;
    const double y0 = r.center[1] - hy, y1 = r.center[1] + hy;
    if (!(x1 >= 0.0 && x0 <= g.width && y1 >= 0.0 && y0 <= g.height)) continue;  // off the grid
    // One cell of slack each way: the box is only a bound, the containment test decides.
    const int i0 = std::max(0, g.col(std::max(x0, 0.0)) - 1), i1 = std::min(g.nx - 1, g.col(std::min(x1, g.width)) + 1);
    const int j0 = std::max(0, g.row(std::max(y0, 0.0)) - 1), j1 = std::min(g.ny - 1, g.row(std::min(y1, g.height)) + 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (rectangle_contains(r.center, r.size, r.yaw_deg, {g.center_x(i), g.center_y(j)}))
          p[static_cast<size_t>(g.index(i, j))] += r.weight;
  }
  double sum = 0.0;
  for (double w : p) sum += w;
  if (!(sum > 0.0) || !std::isfinite(sum)) return {};
  for (double& x : p) x /= sum;
  return p;
}

ObjectBelief make_object_belief(const GridGeometry& grid, const ObjectPrior* prior) {
  ObjectBelief b;
  b.grid = grid;
  if (prior) b.prior = prior_probability(grid, *prior);
  fill_prior(b);
  b.entropy_bits = entropy_bits(b.probability);
  return b;
}

double entropy_bits(std::span<const double> probability) {
  double h = 0.0;
  for (double p : probability)
    if (p > 0.0) h -= p * std::log2(p);
  return h;
}

void visible_cells(const GridGeometry& g, const DetectionConfig& cfg, const Pose2& pose,
                   const RayFan& fan, std::span<const double> ranges, double slack,
                   double body_radius, std::vector<int>& out) {
  out.clear();
  const size_t n = std::min(fan.angles.size(), ranges.size());
  if (n == 0) return;
  const double cw = g.cell_w(), ch = g.cell_h();
  // Every point of a cell lies within this of its centre.
  const double margin = 0.5 * std::hypot(cw, ch);
  const double half_fov = 0.5 * deg_to_rad(cfg.fov_deg);
  const double a0 = fan.angles.front(), a1 = fan.angles[n - 1];
  const double step = n > 1 ? (a1 - a0) / static_cast<double>(n - 1) : 0.0;
  const int i0 = g.col(pose.x - cfg.range), i1 = g.col(pose.x + cfg.range);
  const int j0 = g.row(pose.y - cfg.range), j1 = g.row(pose.y + cfg.range);
  // Two tests that only skip cells the tests below would skip, without their hypot, atan2 and
  // asin; each leaves a margin far beyond the rounding of either side. Far: a squared distance
  // past (range - margin) (1 + 1e-9) squared puts r + margin past the range (and past the
  // body's radius, when it is within the range). Behind: a direction more than half the field
  // of view plus 1e-6 rad off the heading (its cos below that angle's) puts |phi| past half
  // the field of view, whatever the spread.
  const bool cull_far = cfg.range > 2.0 * margin && body_radius <= cfg.range;
  const double far = (cfg.range - margin) * (1.0 + 1e-9);
  const double far_squared = cull_far ? far * far : std::numeric_limits<double>::infinity();
  const double cull_angle = half_fov + 1e-6;
  const bool cull_behind = cull_angle > 1e-3 && cull_angle < kPi - 1e-3;
  const double cos_cull = std::cos(cull_angle);
  const double hx = std::cos(pose.theta), hy = std::sin(pose.theta);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const double dx = g.center_x(i) - pose.x, dy = g.center_y(j) - pose.y;
      const double squared = dx * dx + dy * dy;
      if (squared > far_squared) continue;
      const double r = std::hypot(dx, dy);
      // Under the robot's body, which would push the object away: known not to hold it.
      if (r + margin <= body_radius) {
        out.push_back(g.index(i, j));
        continue;
      }
      // The whole cell within range (cells at the centre have no bearing to speak of).
      if (r <= margin || r + margin > cfg.range) continue;
      if (cull_behind && dx * hx + dy * hy < std::sqrt(squared) * cos_cull) continue;
      const double phi = wrap_angle(std::atan2(dy, dx) - pose.theta);
      const double spread = std::asin(std::min(1.0, margin / r));  // the cell's half-angle
      if (std::abs(phi) + spread > half_fov) continue;
      if (phi - spread < a0 || phi + spread > a1) continue;  // outside the scan's fan
      // The rays that bound the cell's angular extent, and every ray inside it: each must
      // reach past the cell. The object's half size is slack: no centre lies closer than that
      // to what a ray hit (so the cells against a wall can be seen, as the object there can).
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
}

void predict_object_belief(ObjectBelief& b, double move_probability) {
  if (move_probability <= 0.0) return;
  if (!b.prior.empty()) {
    for (size_t k = 0; k < b.probability.size(); ++k)
      b.probability[k] = (1.0 - move_probability) * b.probability[k] + move_probability * b.prior[k];
    return;
  }
  const double floor = move_probability / static_cast<double>(b.probability.size());
  for (double& p : b.probability) p = (1.0 - move_probability) * p + floor;
}

void update_without_detection(ObjectBelief& b, std::span<const int> visible, double miss) {
  for (int k : visible) b.probability[static_cast<size_t>(k)] *= miss;
  if (!normalise(b.probability)) fill_prior(b);
  b.entropy_bits = entropy_bits(b.probability);
}

void update_with_detection(ObjectBelief& b, Vec2 z, size_t visible_count,
                           const DetectionConfig& cfg) {
  const GridGeometry& g = b.grid;
  const double cw = g.cell_w(), ch = g.cell_h();
  const double var = cfg.position_sigma * cfg.position_sigma + (cw * cw + ch * ch) / 24.0;
  const double density = 1.0 / (2.0 * kPi * var);  // g(0)
  const double false_term =
      cfg.false_probability / (static_cast<double>(std::max<size_t>(visible_count, 1)) * cw * ch);
  const double hit = 1.0 - cfg.miss_probability;
  auto likelihood = [&](int i, int j) {
    const double dx = g.center_x(i) - z.x, dy = g.center_y(j) - z.y;
    return hit * density * std::exp(-(dx * dx + dy * dy) / (2.0 * var)) + false_term;
  };
  std::vector<double> prior = b.probability;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) b.probability[static_cast<size_t>(g.index(i, j))] *= likelihood(i, j);
  if (!normalise(b.probability)) {
    // The report contradicts the belief entirely (it had ruled out every cell near z): the
    // evidence is taken on the prior instead.
    fill_prior(b);
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) b.probability[static_cast<size_t>(g.index(i, j))] *= likelihood(i, j);
    // Copied into the grid's own memory, never a new buffer: Python's view aliases it.
    if (!normalise(b.probability)) std::copy(prior.begin(), prior.end(), b.probability.begin());
  }
  b.entropy_bits = entropy_bits(b.probability);
}

void update_estimate(ObjectBelief& b, const ObjectDetection& d, std::span<const int> visible,
                     const DetectionConfig& cfg) {
  if (!b.tracking) {
    if (!d.detected) return;
    b.tracking = true;
    b.estimate = d.position;
    b.estimate_count = 1;
    b.missed_looks = 0;
    return;
  }
  if (d.detected && distance(d.position, b.estimate) <= cfg.gate) {
    b.estimate_count = std::min(b.estimate_count + 1, kEstimateMemory);
    const double w = 1.0 / b.estimate_count;
    b.estimate = {b.estimate.x + w * (d.position.x - b.estimate.x),
                  b.estimate.y + w * (d.position.y - b.estimate.y)};
    b.missed_looks = 0;
    return;
  }
  // `visible` is in row-major order, so sorted.
  const int k = b.grid.cell_index(b.estimate.x, b.estimate.y);
  if (!std::binary_search(visible.begin(), visible.end(), k)) return;
  if (++b.missed_looks >= cfg.drop_after) {
    b.tracking = false;
    b.estimate_count = 0;
    b.missed_looks = 0;
  }
}

double expected_information_gain(double visible_mass, double miss, double false_probability) {
  auto h = [](double q) {
    if (!(q > 0.0) || !(q < 1.0)) return 0.0;
    return -q * std::log2(q) - (1.0 - q) * std::log2(1.0 - q);
  };
  const double p = std::clamp(visible_mass, 0.0, 1.0);
  const double in_view = (1.0 - miss) + miss * false_probability;
  const double report = p * in_view + (1.0 - p) * false_probability;
  return std::max(0.0, h(report) - p * h(in_view) - (1.0 - p) * h(false_probability));
}

Vec2 choose_search_goal(const ObjectBelief& b, std::span<const double> cost_to_go, Vec2 robot,
                        const SearchConfig& cfg, std::optional<Vec2> previous) {
  const GridGeometry& g = b.grid;
  const int nx = g.nx, ny = g.ny, w = cfg.window;
  bool any_reachable = false;
  for (double d : cost_to_go) any_reachable = any_reachable || std::isfinite(d);
  // A summed-area table of the mass of the cells that count: the reachable ones (a cell the
  // robot cannot get near, inside furniture say, is never a goal nor draws one to it), or all
  // when none is.
  std::vector<double> sat(static_cast<size_t>((nx + 1) * (ny + 1)), 0.0);
  auto at = [&](int i, int j) -> double& { return sat[static_cast<size_t>(j * (nx + 1) + i)]; };
  auto counts = [&](size_t k) { return !any_reachable || std::isfinite(cost_to_go[k]); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const auto k = static_cast<size_t>(g.index(i, j));
      at(i + 1, j + 1) = (counts(k) ? b.probability[k] : 0.0) + at(i, j + 1) + at(i + 1, j) - at(i, j);
    }
  const auto score_of = [&](int i, int j) {
    const auto k = static_cast<size_t>(g.index(i, j));
    const int ia = std::max(0, i - w), ib = std::min(nx - 1, i + w);
    const int ja = std::max(0, j - w), jb = std::min(ny - 1, j + w);
    const double mass = at(ib + 1, jb + 1) - at(ia, jb + 1) - at(ib + 1, ja) + at(ia, ja);
    const double d = any_reachable ? cost_to_go[k] : distance(robot, {g.center_x(i), g.center_y(j)});
    return mass / (d + cfg.look_cost);
  };
  double best = -1.0;
  int best_i = g.col(robot.x), best_j = g.row(robot.y);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (!counts(static_cast<size_t>(g.index(i, j)))) continue;
      const double score = score_of(i, j);
      if (score > best) {
        best = score;
        best_i = i;
        best_j = j;
      }
    }
  if (previous && cfg.goal_hysteresis > 0.0) {
    const int i = g.col(previous->x), j = g.row(previous->y);
    if (counts(static_cast<size_t>(g.index(i, j))) &&
        score_of(i, j) >= (1.0 - cfg.goal_hysteresis) * best)
      return {g.center_x(i), g.center_y(j)};
  }
  return {g.center_x(best_i), g.center_y(best_j)};
}

}  // namespace aif
