// HouseExpo plans (github.com/TeaganLi/HouseExpo): JSON with "verts", the outline of the house's
// free space as one polygon in metres (the dataset's own simulator fills it as the floor), and
// "id", "room_num", "bbox", "room_category" (room labels and their bounding boxes), which a
// scene has no use for. Interior walls are notches of the polygon; a doorway is where a notch
// stops short of the opposite wall. So the floor is the polygon's inside as drawn, and the walls
// are what lies outside it within its bounding box: cut into the cells of a grid whose lines
// pass through every corner (exact for walls along the axes), and the wall cells of each row
// merged with the same run of the row below into boxes.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/error.hpp"
#include "aif/floorplan.hpp"
#include "aif/math.hpp"
#include "io/yaml_read.hpp"

namespace aif {

namespace {

// An edge whose ends differ by no more than this across an axis runs along it: it needs no
// staircase (the grid cell it leaves between its two ends is wall) (m).
constexpr double kAxisTolerance = 0.02;
// The side test of an edge of no thickness, this far off its middle (m).
constexpr double kSideProbe = 1e-4;

using Polygon = std::vector<Vec2>;

Polygon read_verts(const std::string& text, const std::string& source) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
      throw InputError(source + ": empty file (expected a HouseExpo plan: a JSON object with verts)");
    std::string why = e.what();
    if (const size_t at = why.find("] "); at != std::string::npos) why = why.substr(at + 2);
    throw InputError(source + ": not JSON: " + why);
  }
  if (!doc.is_object() || !doc.contains("verts"))
    throw InputError(source + ": expected a HouseExpo plan (a JSON object with verts), got no verts");
  const nlohmann::json& verts = doc["verts"];
  if (!verts.is_array()) throw InputError(source + ": verts: expected a list of [x, y] in metres");
  Polygon p;
  for (size_t i = 0; i < verts.size(); ++i) {
    const nlohmann::json& v = verts[i];
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      throw InputError(source + ": verts[" + std::to_string(i) + "]: expected [x, y] in metres, got " + v.dump());
    const Vec2 q{v[0].get<double>(), v[1].get<double>()};
    if (!std::isfinite(q.x) || !std::isfinite(q.y))
      throw InputError(source + ": verts[" + std::to_string(i) + "]: expected finite numbers, got " + v.dump());
    // A corner given twice in a row (the closing corner too) adds an edge of no length.
    if (!p.empty() && p.back().x == q.x && p.back().y == q.y) continue;
    p.push_back(q);
  }
  if (p.size() > 1 && p.front().x == p.back().x && p.front().y == p.back().y) p.pop_back();
  if (p.size() < 3)
    throw InputError(source + ": verts: a polygon needs 3 corners or more, got " + std::to_string(p.size()));
  return p;
}

// Even-odd rule: is p inside the polygon?
bool inside(const Polygon& poly, Vec2 p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

// Does the segment a-b pass through the inside of the rectangle (not only touch its sides)?
bool crosses_inside(Vec2 a, Vec2 b, double x0, double y0, double x1, double y1) {
  // Liang-Barsky clipping against the rectangle shrunk by a hair.
  const double e = 1e-9;
  x0 += e, y0 += e, x1 -= e, y1 -= e;
  if (x0 >= x1 || y0 >= y1) return false;
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return true;
}

bool slanted(Vec2 a, Vec2 b) {
  return std::abs(b.x - a.x) > kAxisTolerance && std::abs(b.y - a.y) > kAxisTolerance;
}

// Sorted, each value once.
std::vector<double> grid_lines(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return b - a <= 1e-9; }), v.end());
  return v;
}

}  // namespace

FloorPlan read_houseexpo(const std::string& text, const std::string& source, const FloorPlanOptions& o) {
  const Polygon poly = read_verts(text, source);
  FloorPlan plan;
  std::vector<double> xs, ys;
  for (const Vec2& v : poly) xs.push_back(v.x), ys.push_back(v.y);
  plan.x0 = *std::min_element(xs.begin(), xs.end());
  plan.x1 = *std::max_element(xs.begin(), xs.end());
  plan.y0 = *std::min_element(ys.begin(), ys.end());
  plan.y1 = *std::max_element(ys.begin(), ys.end());
  if (plan.x1 - plan.x0 > 1000.0 || plan.y1 - plan.y0 > 1000.0) {
    // Refused before the grid is made: no room is this large (the converter says why).
    return plan;
  }
  // A slanted edge gets grid lines at most `step` apart along its extent: a staircase.
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    if (!slanted(a, b)) continue;
    ++plan.slanted_edges;
    const int nx = static_cast<int>(std::ceil(std::abs(b.x - a.x) / o.step));
    const int ny = static_cast<int>(std::ceil(std::abs(b.y - a.y) / o.step));
    // Refused by the converter's box count long before; keeps the grid bounded meanwhile.
    if (nx > 100000 || ny > 100000) throw InputError(source + ": --step " + io::format_short(o.step) + " is too fine for this plan");
    for (int k = 1; k < nx; ++k) xs.push_back(a.x + (b.x - a.x) * k / nx);
    for (int k = 1; k < ny; ++k) ys.push_back(a.y + (b.y - a.y) * k / ny);
  }
  xs = grid_lines(std::move(xs));
  ys = grid_lines(std::move(ys));
  const size_t nx = xs.size() - 1, ny = ys.size() - 1;

  // wall[j * nx + i]: the cell [xs[i], xs[i+1]] x [ys[j], ys[j+1]] is outside the floor.
  std::vector<char> wall(nx * ny, 0);
  std::vector<double> crossings;
  for (size_t j = 0; j < ny; ++j) {
    const double yc = 0.5 * (ys[j] + ys[j + 1]);
    crossings.clear();
    for (size_t k = 0, m = poly.size() - 1; k < poly.size(); m = k++) {
      const Vec2 a = poly[k], b = poly[m];
      if ((a.y > yc) != (b.y > yc)) crossings.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(crossings.begin(), crossings.end());
    size_t c = 0;
    for (size_t i = 0; i < nx; ++i) {
      const double xc = 0.5 * (xs[i] + xs[i + 1]);
      while (c < crossings.size() && crossings[c] < xc) ++c;
      wall[j * nx + i] = (c % 2 == 0) ? 1 : 0;
    }
  }
  // A cell that a slanted edge passes through is wall: the staircase keeps to the wall's side.
  const auto first_above = [](const std::vector<double>& v, double x) {
    return static_cast<size_t>(std::upper_bound(v.begin(), v.end(), x) - v.begin());
  };
  for (size_t k = 0; k < poly.size(); ++k) {
    const Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
    if (a.x == b.x || a.y == b.y) continue;
    const size_t i0 = first_above(xs, std::min(a.x, b.x)) - 1, i1 = std::min(nx, first_above(xs, std::max(a.x, b.x)));
    const size_t j0 = first_above(ys, std::min(a.y, b.y)) - 1, j1 = std::min(ny, first_above(ys, std::max(a.y, b.y)));
    for (size_t j = j0; j < j1; ++j)
      for (size_t i = i0; i < i1; ++i)
        if (crosses_inside(a, b, xs[i], ys[j], xs[i + 1], ys[j + 1])) wall[j * nx + i] = 1;
  }

  // Runs of wall cells, each carried up while the next row has the very same run.
  struct Open {
    size_t i0, i1, j0;
  };
  const auto emit = [&](const Open& r, size_t j_end) {
    Obstacle box;
    box.center = {0.5 * (xs[r.i0] + xs[r.i1]), 0.5 * (ys[r.j0] + ys[j_end])};
    box.size = {xs[r.i1] - xs[r.i0], ys[j_end] - ys[r.j0]};
    box.height = o.wall_height;
    plan.boxes.push_back(box);
    ++plan.walls;
  };
  std::vector<Open> open, next;
  for (size_t j = 0; j <= ny; ++j) {
    next.clear();
    if (j < ny) {
      for (size_t i = 0; i < nx;) {
        if (!wall[j * nx + i]) {
          ++i;
          continue;
        }
        size_t e = i;
        while (e < nx && wall[j * nx + e]) ++e;
        next.push_back({i, e, j});
        i = e;
      }
    }
    for (const Open& r : open) {
      auto same = std::find_if(next.begin(), next.end(), [&](const Open& n) { return n.i0 == r.i0 && n.i1 == r.i1; });
      if (same != next.end()) same->j0 = r.j0;
      else emit(r, j);
    }
    open.swap(next);
  }

  // An edge with floor on both sides is a wall of no thickness (the polygon runs out along it and
  // back): it gets the wall thickness, centred on it, once however often the polygon runs along it.
  std::map<std::tuple<double, double, double, double>, bool> seen;
  for (size_t k = 0; k < poly.size(); ++k) {
    Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
    const double len = distance(a, b);
    const Vec2 n{-(b.y - a.y) / len, (b.x - a.x) / len}, m{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
    if (!inside(poly, {m.x + kSideProbe * n.x, m.y + kSideProbe * n.y}) ||
        !inside(poly, {m.x - kSideProbe * n.x, m.y - kSideProbe * n.y}))
      continue;
    if (std::tie(b.x, b.y) < std::tie(a.x, a.y)) std::swap(a, b);
    if (!seen.emplace(std::make_tuple(a.x, a.y, b.x, b.y), true).second) continue;
    Obstacle box;
    box.center = {m.x, m.y};
    box.height = o.wall_height;
    if (std::abs(b.y - a.y) <= kAxisTolerance) {
      box.size = {len + o.wall_thickness, o.wall_thickness};
    } else if (std::abs(b.x - a.x) <= kAxisTolerance) {
      box.size = {o.wall_thickness, len + o.wall_thickness};
    } else {
      box.size = {len + o.wall_thickness, o.wall_thickness};
      box.yaw_deg = rad_to_deg(std::atan2(b.y - a.y, b.x - a.x));
    }
    plan.boxes.push_back(box);
    ++plan.walls;
  }
  return plan;
}

}  // namespace aif
