// R2V annotations (the FloorplanTransformation repository's data/): one element a line,
// "x1 y1 x2 y2 category dummy dummy", separated by tabs or spaces, in pixels with y down. Walls
// and doors are centre lines (a door lies on its wall); icons are rectangles; room labels mark
// a point of a room. Walls drawn along one line in several pieces (split at every junction, and
// a door may span the split) are merged before the doors are cut out, so a door leaves one clean
// opening whatever the pieces.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "aif/error.hpp"
#include "aif/floorplan.hpp"
#include "aif/math.hpp"
#include "io/yaml_read.hpp"

namespace aif {

namespace {

// Two segments within this of one line are on it; a segment whose ends differ by no more than
// this across an axis is along that axis (annotation jitter of a pixel or two) (m).
constexpr double kLineTolerance = 0.05;
// Two slanted segments this close in direction are parallel (deg).
constexpr double kAngleToleranceDeg = 1.0;
// Pieces shorter than this are dropped (m): the scene's smallest length.
constexpr double kShortest = 0.001;

const std::vector<std::string_view> kIcons = {"bathtub", "cooking_counter", "toilet", "washing_basin",
                                              "special", "stairs"};
// "entrance" marks the entrance hall's floor, not a thing standing on it.
const std::vector<std::string_view> kFloorMarks = {"entrance"};
const std::vector<std::string_view> kRooms = {"living_room", "kitchen", "bedroom", "bathroom", "restroom",
                                              "washing_room", "office", "closet", "balcony", "corridor",
                                              "dining_room", "laundry_room", "PS"};

bool one_of(const std::vector<std::string_view>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

struct Element {
  double x1, y1, x2, y2;  // (px)
  std::string category;
  int line;
};

std::vector<Element> parse_elements(const std::string& text, const std::string& source) {
  std::vector<Element> out;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string w; fields >> w;) f.push_back(w);
    if (f.empty()) continue;
    const std::string where = source + ":" + std::to_string(number);
    if (f.size() < 5)
      throw InputError(where + ": expected x1 y1 x2 y2 category (and two numbers), got \"" + line + "\"");
    Element e{0, 0, 0, 0, f[4], number};
    double* coords[] = {&e.x1, &e.y1, &e.x2, &e.y2};
    for (int i = 0; i < 4; ++i) {
      const std::string& w = f[static_cast<size_t>(i)];
      const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), *coords[i]);
      if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(*coords[i]))
        throw InputError(where + ": expected a number of pixels for " + (i % 2 == 0 ? "x" : "y") +
                         std::to_string(i / 2 + 1) + ", got \"" + w + "\"");
    }
    if (e.category != "wall" && e.category != "door" && !one_of(kIcons, e.category) &&
        !one_of(kFloorMarks, e.category) && !one_of(kRooms, e.category)) {
      throw InputError(where + ": unknown category \"" + e.category +
                       "\" (expected wall, door, an icon: bathtub, cooking_counter, toilet, washing_basin, "
                       "special, stairs, entrance, or a room label)");
    }
    out.push_back(std::move(e));
  }
  return out;
}

// A segment on its line: the line's direction (0 along x, 90 along y, else slanted, in
// [0, 180) degrees), its offset along the normal, and the interval it covers along the line.
struct OnLine {
  bool slanted = false;
  double angle_deg = 0.0;
  double offset = 0.0;
  double s0 = 0.0, s1 = 0.0;
};

// nullopt-like: `ok` false for a segment of no length.
bool on_line(Vec2 a, Vec2 b, OnLine& out) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (std::abs(dx) <= kLineTolerance && std::abs(dy) <= kLineTolerance) return false;
  if (std::abs(dy) <= kLineTolerance) {
    out = {false, 0.0, 0.5 * (a.y + b.y), std::min(a.x, b.x), std::max(a.x, b.x)};
  } else if (std::abs(dx) <= kLineTolerance) {
    out = {false, 90.0, 0.5 * (a.x + b.x), std::min(a.y, b.y), std::max(a.y, b.y)};
  } else {
    double angle = std::atan2(dy, dx);
    if (angle < 0.0) angle += kPi;
    if (angle >= kPi) angle -= kPi;
    const double c = std::cos(angle), s = std::sin(angle);
    const double sa = c * a.x + s * a.y, sb = c * b.x + s * b.y;
    out = {true, rad_to_deg(angle), -s * a.x + c * a.y, std::min(sa, sb), std::max(sa, sb)};
  }
  return true;
}

struct Interval {
  double lo, hi;
};

// The walls along one line: their merged intervals and the doors cut out of them.
struct WallLine {
  OnLine line;  // angle and offset of the first wall on it
  std::vector<Interval> walls, doors;
};

bool same_line(const OnLine& a, const OnLine& b) {
  if (a.slanted != b.slanted) return false;
  if (!a.slanted && a.angle_deg != b.angle_deg) return false;
  if (a.slanted && std::abs(a.angle_deg - b.angle_deg) > kAngleToleranceDeg) return false;
  return std::abs(a.offset - b.offset) <= kLineTolerance;
}

std::vector<Interval> merged(std::vector<Interval> v) {
  std::sort(v.begin(), v.end(), [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  std::vector<Interval> out;
  for (const Interval& i : v) {
    if (!out.empty() && i.lo <= out.back().hi + kLineTolerance) {
      out.back().hi = std::max(out.back().hi, i.hi);
    } else {
      out.push_back(i);
    }
  }
  return out;
}

// `wall` without the `cuts` (sorted, merged).
std::vector<Interval> without(Interval wall, const std::vector<Interval>& cuts) {
  std::vector<Interval> out;
  double from = wall.lo;
  for (const Interval& c : cuts) {
    if (c.hi <= from || c.lo >= wall.hi) continue;
    if (c.lo - from >= kShortest) out.push_back({from, c.lo});
    from = std::max(from, c.hi);
  }
  if (wall.hi - from >= kShortest) out.push_back({from, wall.hi});
  return out;
}

Obstacle wall_box(const OnLine& line, Interval piece, const FloorPlanOptions& o) {
  Obstacle box;
  box.height = o.wall_height;
  const double mid = 0.5 * (piece.lo + piece.hi), length = piece.hi - piece.lo;
  if (!line.slanted && line.angle_deg == 0.0) {
    box.center = {mid, line.offset};
    box.size = {length, o.wall_thickness};
  } else if (!line.slanted) {
    box.center = {line.offset, mid};
    box.size = {o.wall_thickness, length};
  } else {
    const double a = deg_to_rad(line.angle_deg), c = std::cos(a), s = std::sin(a);
    box.center = {c * mid - s * line.offset, s * mid + c * line.offset};
    box.size = {length, o.wall_thickness};
    box.yaw_deg = line.angle_deg;
  }
  return box;
}

// The outside of a plan whose outline is not a rectangle: the cells of a grid through every wall's
// faces that are reached from beyond the outer walls without crossing a wall (the doors shut, so
// the entrance lets nothing in), merged row by row into boxes. Left as floor when a wall is
// slanted (the grid follows the axes) or when the outside would reach more than half the floor
// (an outline drawn open): the boxes then stand for nothing real. Returns the boxes.
std::vector<Obstacle> outside_boxes(const std::vector<WallLine>& lines, double width, double height,
                                    const FloorPlanOptions& o) {
  const double half = 0.5 * o.wall_thickness;
  struct Rect {
    double x0, y0, x1, y1;
  };
  std::vector<Rect> walls;
  std::vector<double> xs = {-2.0 * half, width + 2.0 * half}, ys = {-2.0 * half, height + 2.0 * half};
  for (const WallLine& w : lines) {
    if (w.line.slanted) return {};
    for (const Interval& i : w.walls) {
      const Rect r = w.line.angle_deg == 0.0
                         ? Rect{i.lo - half, w.line.offset - half, i.hi + half, w.line.offset + half}
                         : Rect{w.line.offset - half, i.lo - half, w.line.offset + half, i.hi + half};
      walls.push_back(r);
      xs.push_back(r.x0), xs.push_back(r.x1), ys.push_back(r.y0), ys.push_back(r.y1);
    }
  }
  const auto lines_of = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return b - a <= 1e-9; }), v.end());
    return v;
  };
  xs = lines_of(std::move(xs));
  ys = lines_of(std::move(ys));
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(ys.size()) - 1;
  std::vector<char> blocked(static_cast<size_t>(nx) * static_cast<size_t>(ny), 0), out(blocked.size(), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = 0.5 * (xs[i] + xs[i + 1]), y = 0.5 * (ys[j] + ys[j + 1]);
      for (const Rect& r : walls)
        if (x > r.x0 && x < r.x1 && y > r.y0 && y < r.y1) {
          blocked[static_cast<size_t>(j * nx + i)] = 1;
          break;
        }
    }
  std::vector<int> stack;
  for (int i = 0; i < nx; ++i) stack.push_back(i), stack.push_back((ny - 1) * nx + i);
  for (int j = 0; j < ny; ++j) stack.push_back(j * nx), stack.push_back(j * nx + nx - 1);
  double floor_area = 0.0, outside_area = 0.0;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    if (blocked[static_cast<size_t>(c)] || out[static_cast<size_t>(c)]) continue;
    out[static_cast<size_t>(c)] = 1;
    const int i = c % nx, j = c / nx;
    if (i > 0) stack.push_back(c - 1);
    if (i + 1 < nx) stack.push_back(c + 1);
    if (j > 0) stack.push_back(c - nx);
    if (j + 1 < ny) stack.push_back(c + nx);
  }
  // Only the part inside the outer walls' inner faces counts (the converter clips to it).
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double cx = 0.5 * (xs[i] + xs[i + 1]), cy = 0.5 * (ys[j] + ys[j + 1]);
      if (cx < half || cx > width - half || cy < half || cy > height - half) continue;
      const double a = (xs[i + 1] - xs[i]) * (ys[j + 1] - ys[j]);
      floor_area += a;
      if (out[static_cast<size_t>(j * nx + i)]) outside_area += a;
    }
  if (outside_area > 0.5 * floor_area) return {};
  std::vector<Obstacle> boxes;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx;) {
      if (!out[static_cast<size_t>(j * nx + i)]) {
        ++i;
        continue;
      }
      int e = i;
      while (e < nx && out[static_cast<size_t>(j * nx + e)]) ++e;
      // Carried up while the rows above have the very same run.
      int top = j + 1;
      const auto same_run = [&](int row) {
        if (i > 0 && out[static_cast<size_t>(row * nx + i - 1)]) return false;
        if (e < nx && out[static_cast<size_t>(row * nx + e)]) return false;
        for (int k = i; k < e; ++k)
          if (!out[static_cast<size_t>(row * nx + k)]) return false;
        return true;
      };
      while (top < ny && same_run(top)) {
        for (int k = i; k < e; ++k) out[static_cast<size_t>(top * nx + k)] = 0;
        ++top;
      }
      Obstacle b;
      b.center = {0.5 * (xs[i] + xs[e]), 0.5 * (ys[j] + ys[top])};
      b.size = {xs[e] - xs[i], ys[top] - ys[j]};
      b.height = o.wall_height;
      boxes.push_back(b);
      i = e;
    }
  return boxes;
}

}  // namespace

FloorPlan read_r2v(const std::string& text, const std::string& source, const FloorPlanOptions& o) {
  const std::vector<Element> elements = parse_elements(text, source);
  // The scale: given, or from the doors' median length.
  std::vector<double> door_px;
  double minx = 0.0, maxx = 0.0, miny = 0.0, maxy = 0.0;
  bool any_wall = false;
  for (const Element& e : elements) {
    if (e.category == "door") door_px.push_back(std::hypot(e.x2 - e.x1, e.y2 - e.y1));
    if (e.category != "wall") continue;
    if (!any_wall) minx = maxx = e.x1, miny = maxy = e.y1;
    any_wall = true;
    minx = std::min({minx, e.x1, e.x2}), maxx = std::max({maxx, e.x1, e.x2});
    miny = std::min({miny, e.y1, e.y2}), maxy = std::max({maxy, e.y1, e.y2});
  }
  if (!any_wall) throw InputError(source + ": no walls (expected lines \"x1 y1 x2 y2 wall 1 1\")");
  double ppm = o.px_per_m;
  if (ppm <= 0.0) {
    if (door_px.empty())
      throw InputError(source + ": no doors to take the scale from (--door-width); give --px-per-m");
    std::sort(door_px.begin(), door_px.end());
    const size_t n = door_px.size();
    const double median = n % 2 == 1 ? door_px[n / 2] : 0.5 * (door_px[n / 2 - 1] + door_px[n / 2]);
    if (median <= 0.0) throw InputError(source + ": the doors have no length to take the scale from; give --px-per-m");
    ppm = median / o.door_width;
  }
  // Metres with y up, the walls' centre lines from (0, 0).
  const auto metres = [&](double x, double y) { return Vec2{(x - minx) / ppm, (maxy - y) / ppm}; };

  FloorPlan plan;
  const double half = 0.5 * o.wall_thickness;
  // The room is the outline's inside: the outermost walls' inner faces.
  plan.x0 = half;
  plan.y0 = half;
  plan.x1 = (maxx - minx) / ppm - half;
  plan.y1 = (maxy - miny) / ppm - half;
  if (plan.x1 - plan.x0 < kShortest || plan.y1 - plan.y0 < kShortest) {
    throw InputError(source + ": the walls span " + io::format_short((maxx - minx) / ppm) + " x " +
                     io::format_short((maxy - miny) / ppm) + " m, no room inside walls " +
                     io::format_short(o.wall_thickness) + " m thick (check the scale: --px-per-m)");
  }

  std::vector<WallLine> lines;
  for (const Element& e : elements) {
    if (e.category != "wall") continue;
    OnLine l;
    if (!on_line(metres(e.x1, e.y1), metres(e.x2, e.y2), l)) continue;  // a wall of no length
    auto it = std::find_if(lines.begin(), lines.end(), [&](const WallLine& w) { return same_line(w.line, l); });
    if (it == lines.end()) {
      lines.push_back({l, {}, {}});
      it = lines.end() - 1;
      if (l.slanted) ++plan.slanted_edges;
    }
    it->walls.push_back({l.s0, l.s1});
  }
  for (WallLine& w : lines) w.walls = merged(std::move(w.walls));

  for (const Element& e : elements) {
    if (e.category != "door") continue;
    OnLine l;
    if (!on_line(metres(e.x1, e.y1), metres(e.x2, e.y2), l)) continue;
    // A door on no wall is an opening already.
    auto it = std::find_if(lines.begin(), lines.end(), [&](const WallLine& w) {
      if (!same_line(w.line, l)) return false;
      return std::any_of(w.walls.begin(), w.walls.end(),
                         [&](const Interval& i) { return l.s0 < i.hi && l.s1 > i.lo; });
    });
    if (it == lines.end()) continue;
    const double width = l.s1 - l.s0;
    if (width < o.robot_diameter) {
      if (o.narrow_doors == NarrowDoors::kRefuse) {
        throw InputError(source + ":" + std::to_string(e.line) + ": a door " + io::format_short(width) +
                         " m wide, narrower than the robot (" + io::format_short(o.robot_diameter) +
                         " m); --narrow-doors close leaves such doors shut");
      }
      ++plan.narrow_doors_closed;
      continue;
    }
    it->doors.push_back({l.s0, l.s1});
    ++plan.doors;
  }

  for (WallLine& w : lines) {
    const std::vector<Interval> cuts = merged(w.doors);
    for (const Interval& i : w.walls) {
      // Each wall reaches half its thickness past its ends, so corners close.
      for (const Interval& piece : without({i.lo - half, i.hi + half}, cuts)) {
        plan.boxes.push_back(wall_box(w.line, piece, o));
        ++plan.walls;
      }
    }
  }
  for (const Obstacle& b : outside_boxes(lines, (maxx - minx) / ppm, (maxy - miny) / ppm, o)) {
    plan.boxes.push_back(b);
    ++plan.walls;
  }
  for (const Element& e : elements) {
    if (!one_of(kIcons, e.category)) continue;
    const Vec2 a = metres(e.x1, e.y1), b = metres(e.x2, e.y2);
    Obstacle box;
    box.center = {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
    box.size = {std::abs(b.x - a.x), std::abs(b.y - a.y)};
    box.height = o.furniture_height;
    if (box.size[0] < kShortest || box.size[1] < kShortest) continue;  // an icon of no area
    plan.boxes.push_back(box);
    ++plan.furniture;
  }
  return plan;
}

}  // namespace aif
