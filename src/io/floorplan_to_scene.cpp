// A floor plan (include/aif/floorplan.hpp) as a scene: the room moved to the origin, the boxes
// clipped to it and rounded, and home and the object placed. The free space is sampled on a grid
// of kCell cells: a cell is passable when the robot's centre may stand at its centre (robot.radius
// from every wall and box), and the largest 4-connected region of passable cells is the one the
// robot lives in. Home and the object are drawn from its cells that keep the wider margin of the
// procedural rooms (robot.radius + task.jitter + clearance) from every box, until the oracle joins
// a pair by a path of at least min_path.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "aif/error.hpp"
#include "aif/floorplan.hpp"
#include "aif/oracle.hpp"
#include "aif/rng.hpp"
#include "aif/scene_io.hpp"
#include "io/yaml_read.hpp"

namespace aif {

namespace {

constexpr uint64_t kPlacementStream = 0xF100E9A7F100E9A7ull;  // the draws of home and the object
constexpr double kCell = 0.05;        // the free-space grid (m)
constexpr int kDraws = 400;           // pairs drawn at most
constexpr int kOracleQueries = 24;    // pairs the oracle is asked about at most

double mm(double x) { return std::round(x * 1000.0) / 1000.0; }
// x in whole millimetres.
double millimetres(double x) { return std::round(x * 1000.0); }

// The boxes in the room's frame. An unrotated box is clipped to the room and its sides rounded to
// the millimetre (so boxes that touch still touch: no crack for a ray); a rotated one keeps its
// size, its centre rounded to the millimetre and its yaw to a hundredth of a degree. Counts the
// walls and the furniture kept.
std::vector<Obstacle> room_boxes(const FloorPlan& plan, double width, double height, ImportedScene& counts) {
  std::vector<Obstacle> out;
  for (size_t k = 0; k < plan.boxes.size(); ++k) {
    const Obstacle& b = plan.boxes[k];
    const double cx = b.center[0] - plan.x0, cy = b.center[1] - plan.y0;
    Obstacle o = b;
    if (b.yaw_deg == 0.0) {
      // In whole millimetres, so that the sides and centre print as the decimals they are.
      const double lx = millimetres(std::max(0.0, cx - 0.5 * b.size[0]));
      const double hx = millimetres(std::min(width, cx + 0.5 * b.size[0]));
      const double ly = millimetres(std::max(0.0, cy - 0.5 * b.size[1]));
      const double hy = millimetres(std::min(height, cy + 0.5 * b.size[1]));
      if (hx - lx < 1.0 || hy - ly < 1.0) continue;  // on the room's walls, or outside the room
      o.center = {(lx + hx) / 2000.0, (ly + hy) / 2000.0};
      o.size = {(hx - lx) / 1000.0, (hy - ly) / 1000.0};
    } else {
      o.center = {mm(cx), mm(cy)};
      o.size = {std::max(SceneLimits::kMinLength, mm(b.size[0])), std::max(SceneLimits::kMinLength, mm(b.size[1]))};
      o.yaw_deg = std::round(b.yaw_deg * 100.0) / 100.0;
    }
    out.push_back(o);
    ++(static_cast<int>(k) < plan.walls ? counts.walls : counts.furniture);
  }
  return out;
}

// The grid of cell centres (i + 1/2, j + 1/2) * kCell.
struct FreeGrid {
  int nx = 0, ny = 0;
  std::vector<char> passable, placeable;
  Vec2 centre(int c) const { return {(c % nx + 0.5) * kCell, (c / nx + 0.5) * kCell}; }
};

// The cells whose centres lie in [lo, hi] along one axis of `n` cells, as [first, last].
std::pair<int, int> cells_within(double lo, double hi, int n) {
  return {std::max(0, static_cast<int>(std::ceil(lo / kCell - 0.5))),
          std::min(n - 1, static_cast<int>(std::floor(hi / kCell - 0.5)))};
}

// Marks false in `cells` every centre within `margin` of a wall or inside a box grown by it.
void mark_blocked(const Scene& s, double margin, const FreeGrid& g, std::vector<char>& cells) {
  cells.assign(static_cast<size_t>(g.nx) * static_cast<size_t>(g.ny), 0);
  const auto [fi, li] = cells_within(margin, s.width - margin, g.nx);
  const auto [fj, lj] = cells_within(margin, s.height - margin, g.ny);
  for (int j = fj; j <= lj; ++j)
    for (int i = fi; i <= li; ++i) cells[static_cast<size_t>(j * g.nx + i)] = 1;
  for (const Obstacle& o : s.obstacles) {
    if (o.yaw_deg == 0.0) {  // the cells of the grown rectangle, without a test each
      const auto [i0, i1] = cells_within(o.center[0] - 0.5 * o.size[0] - margin, o.center[0] + 0.5 * o.size[0] + margin, g.nx);
      const auto [j0, j1] = cells_within(o.center[1] - 0.5 * o.size[1] - margin, o.center[1] + 0.5 * o.size[1] + margin, g.ny);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) cells[static_cast<size_t>(j * g.nx + i)] = 0;
      continue;
    }
    const double a = deg_to_rad(o.yaw_deg), c = std::abs(std::cos(a)), sn = std::abs(std::sin(a));
    const double hx = 0.5 * (c * o.size[0] + sn * o.size[1]) + margin, hy = 0.5 * (sn * o.size[0] + c * o.size[1]) + margin;
    const auto [i0, i1] = cells_within(o.center[0] - hx, o.center[0] + hx, g.nx);
    const auto [j0, j1] = cells_within(o.center[1] - hy, o.center[1] + hy, g.ny);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const size_t cell = static_cast<size_t>(j * g.nx + i);
        if (cells[cell] && obstacle_contains(o, {(i + 0.5) * kCell, (j + 0.5) * kCell}, margin)) cells[cell] = 0;
      }
  }
}

// Each passable cell's region (-1 for the others), and the largest region (the first found, in
// row order, of equal ones); 4-connected.
int largest_region(const FreeGrid& g, std::vector<int>& label, size_t& cells) {
  label.assign(g.passable.size(), -1);
  std::vector<int> stack;
  int next = 0, best = -1;
  cells = 0;
  for (int start = 0; start < g.nx * g.ny; ++start) {
    if (!g.passable[start] || label[start] >= 0) continue;
    size_t size = 0;
    stack.assign(1, start);
    label[start] = next;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      ++size;
      const int i = c % g.nx, j = c / g.nx;
      const int around[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& n : around) {
        if (n[0] < 0 || n[0] >= g.nx || n[1] < 0 || n[1] >= g.ny) continue;
        const int k = n[1] * g.nx + n[0];
        if (g.passable[k] && label[k] < 0) {
          label[k] = next;
          stack.push_back(k);
        }
      }
    }
    if (size > cells) cells = size, best = next;
    ++next;
  }
  return best;
}

}  // namespace

ImportedScene floorplan_to_scene(const FloorPlan& plan, const Config& config, const FloorPlanOptions& options,
                                 const PlacementOptions& placement, const std::string& source) {
  using io::format_short;
  const double width = mm(plan.x1 - plan.x0), height = mm(plan.y1 - plan.y0);
  if (width > SceneLimits::kMaxRoomSide || height > SceneLimits::kMaxRoomSide) {
    throw InputError(source + ": the plan is " + format_short(width) + " x " + format_short(height) +
                     " m; a room is at most " + format_short(SceneLimits::kMaxRoomSide) +
                     " m a side (check the scale: --px-per-m, --door-width)");
  }
  ImportedScene out;
  Scene& s = out.scene;
  s.width = width;
  s.height = height;
  s.wall_thickness = options.wall_thickness;
  s.wall_height = options.wall_height;
  s.obstacles = room_boxes(plan, width, height, out);
  if (s.obstacles.size() > static_cast<size_t>(SceneLimits::kMaxObstacles)) {
    throw InputError(source + ": " + std::to_string(s.obstacles.size()) + " boxes; a scene holds at most " +
                     std::to_string(SceneLimits::kMaxObstacles) +
                     (plan.slanted_edges > 0 ? " (slanted walls: a coarser --step makes fewer)" : ""));
  }

  const double radius = config.robot.radius;
  const double margin = radius + config.task.jitter + placement.clearance;
  FreeGrid g;
  g.nx = std::max(1, static_cast<int>(std::floor(width / kCell)));
  g.ny = std::max(1, static_cast<int>(std::floor(height / kCell)));
  mark_blocked(s, radius, g, g.passable);
  mark_blocked(s, margin, g, g.placeable);
  std::vector<int> label;
  size_t region_cells = 0;
  const int region = largest_region(g, label, region_cells);
  out.free_area = static_cast<double>(region_cells) * kCell * kCell;
  std::vector<int> places;
  for (int c = 0; c < g.nx * g.ny; ++c)
    if (g.placeable[c] && label[c] == region) places.push_back(c);
  if (places.empty()) {
    throw InputError(source + ": no place for home and the object: the largest free region (" +
                     format_short(mm(out.free_area)) + " m^2) has no point " + format_short(margin) +
                     " m (robot.radius + task.jitter + clearance) from every wall");
  }

  const Oracle oracle(s, radius);
  Rng rng(placement.seed ^ kPlacementStream);
  double longest = 0.0;
  int queries = 0;
  for (int draw = 0; draw < kDraws && queries < kOracleQueries; ++draw) {
    const Vec2 h = g.centre(places[rng.next_u64() % places.size()]);
    const Vec2 o = g.centre(places[rng.next_u64() % places.size()]);
    // The path is never shorter than the straight line: only pairs that far apart are asked about.
    if (distance(h, o) < placement.min_path) {
      longest = std::max(longest, distance(h, o));
      continue;
    }
    ++queries;
    const OraclePath path = oracle.shortest_path(h, o);
    if (!path.reachable) continue;
    longest = std::max(longest, path.length);
    if (path.length < placement.min_path) continue;
    s.home = {mm(h.x), mm(h.y)};
    s.object = {mm(o.x), mm(o.y)};
    out.path_length = path.length;
    validate_scene(s, config, source);
    return out;
  }
  throw InputError(source + ": no home and object a path of --min-path " + format_short(placement.min_path) +
                   " m apart in the largest free region (" + format_short(mm(out.free_area)) +
                   " m^2; the longest drawn: " + format_short(mm(longest)) + " m)");
}

FloorPlan read_floorplan(FloorPlanFormat format, const std::string& text, const std::string& source,
                         const FloorPlanOptions& options) {
  return format == FloorPlanFormat::kHouseExpo ? read_houseexpo(text, source, options)
                                               : read_r2v(text, source, options);
}

}  // namespace aif
