// The furnished family: one room of random_scene.width x height with home and the object at
// least min_separation apart, `dead_ends` U-shaped traps across the way between them, then
// `obstacles` furniture boxes covering `clutter` of the floor, largest first, some flush against
// a wall, `narrow_gaps` of them a narrow_gap from a neighbour. The draws and their order are
// those of the generator before families existed, so every seed gives the room it always gave.
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "aif/oracle.hpp"
#include "world/families/family.hpp"

namespace aif::families {

namespace {

class Furnished {
 public:
  explicit Furnished(RoomDraw& d) : d_(d), p_(d.p) {}

  bool run() {
    if (!draw_home_and_object()) return false;
    for (int k = 0; k < p_.dead_ends; ++k)
      if (!draw_dead_end(k)) return false;
    // Then random_scene() checks that the robot, grown by the clearance, gets from home to the
    // object.
    return draw_furniture();
  }

 private:
  bool draw_home_and_object() {
    const Vec2 home = d_.random_point(d_.room(), d_.wall_margin);
    for (int t = 0; t < 100; ++t) {
      const Vec2 object = d_.random_point(d_.room(), d_.wall_margin);
      if (distance(home, object) >= p_.min_separation) {
        d_.set_home_and_object(home, object);
        return true;
      }
    }
    return false;
  }

  // A U of three thin walls, opening toward home, centred on the way home -> object.
  bool draw_dead_end(int k) {
    const Vec2 home = d_.home, object = d_.object;
    const double lo = 0.3 + 0.4 * k / std::max(1, p_.dead_ends);
    const double hi = 0.3 + 0.4 * (k + 1) / std::max(1, p_.dead_ends);
    for (int t = 0; t < kPlacementTries; ++t) {
      const double f = d_.rng.uniform(lo, hi);
      const double inner = round_to(d_.rng.uniform(0.8, 1.2), 500.0);   // opening width
      const double depth = round_to(d_.rng.uniform(0.7, 1.1), 500.0);   // arm length
      const double wall = round_to(d_.rng.uniform(0.08, 0.14), 250.0);  // thickness
      const Vec2 c{home.x + f * (object.x - home.x), home.y + f * (object.y - home.y)};
      // Axis u points from the U's centre toward home; the back wall lies on the object's side.
      const double axis = std::atan2(home.y - c.y, home.x - c.x) + d_.rng.uniform(-0.3, 0.3);
      const double yaw_deg = round_to(rad_to_deg(axis), 10.0);
      const std::vector<Obstacle> parts = u_walls(c, yaw_deg, inner, depth, wall);
      const int group = d_.next_group;
      bool ok = true;
      for (const Obstacle& o : parts) ok = ok && d_.acceptable(o, group);
      // A rejected U still uses up its group number (as it always did).
      ++d_.next_group;
      if (!ok) continue;
      for (const Obstacle& o : parts) d_.placed.push_back({o, group});
      return true;
    }
    return false;
  }

  bool draw_furniture() {
    const int n = p_.obstacles;
    if (n == 0) return true;
    std::vector<double> weights(static_cast<size_t>(n));
    double sum = 0.0;
    for (double& w : weights) sum += (w = d_.rng.uniform(0.5, 1.5));
    // Largest first: they are the hardest to fit. A box that finds no place in a round of
    // tries is shrunk (its area by a fifth) and tried again, a few times.
    std::sort(weights.begin(), weights.end(), std::greater<>());
    const double total = d_.clutter * d_.width() * d_.height();
    for (int k = 0; k < n; ++k) {
      double area = total * weights[static_cast<size_t>(k)] / sum;
      Obstacle o = d_.furniture_box(area);
      const bool narrow = k < p_.narrow_gaps;
      bool placed = false;
      for (int t = 0; t < kPlacementTries * kShrinkRounds && !placed; ++t) {
        if (t > 0 && t % kPlacementTries == 0) o = d_.furniture_box(area *= 0.8);
        int narrow_with = -1;
        bool narrow_wall = false;
        if (narrow) {
          placed = place_narrow(o, narrow_with, narrow_wall);
        } else if (d_.rng.uniform01() < p_.flush_fraction) {
          d_.place_flush(o, d_.room());
          placed = true;
        } else {
          o.yaw_deg = round_to(d_.rng.uniform(0.0, 180.0), 10.0);
          o.center = {mm(d_.rng.uniform(0.0, d_.width())), mm(d_.rng.uniform(0.0, d_.height()))};
          placed = true;
        }
        placed = placed && d_.acceptable(o, d_.next_group, narrow_with, narrow_wall);
      }
      if (!placed) return false;
      d_.add_group({o});
    }
    return true;
  }

  // Beside a random earlier box (same yaw, a narrow_gap away across one of its sides) or, with
  // none yet, parallel to a wall a narrow_gap away from it.
  bool place_narrow(Obstacle& o, int& narrow_with, bool& narrow_wall) {
    const std::vector<Placed>& placed = d_.placed;
    std::vector<int> candidates;
    for (size_t i = 0; i < placed.size(); ++i) candidates.push_back(static_cast<int>(i));
    if (candidates.empty() || d_.rng.uniform01() < 0.25) {
      d_.place_flush(o, d_.room());
      // Move it off the wall by the gap.
      const auto d = footprint_wall_distances(o, d_.width(), d_.height());
      if (std::abs(d[0]) <= kFlushTol) o.center[0] = mm(o.center[0] + p_.narrow_gap);
      else if (std::abs(d[1]) <= kFlushTol) o.center[0] = mm(o.center[0] - p_.narrow_gap);
      else if (std::abs(d[2]) <= kFlushTol) o.center[1] = mm(o.center[1] + p_.narrow_gap);
      else o.center[1] = mm(o.center[1] - p_.narrow_gap);
      narrow_wall = true;
      return true;
    }
    narrow_with = candidates[static_cast<size_t>(d_.rng.uniform01() * candidates.size()) % candidates.size()];
    const Obstacle& n = placed[static_cast<size_t>(narrow_with)].box;
    o.yaw_deg = n.yaw_deg;
    const int side = static_cast<int>(d_.rng.uniform01() * 4.0) % 4;
    const double ca = std::cos(deg_to_rad(n.yaw_deg)), sa = std::sin(deg_to_rad(n.yaw_deg));
    double u = 0.0, v = 0.0;
    if (side < 2) {
      u = (side == 0 ? 1.0 : -1.0) * (0.5 * (n.size[0] + o.size[0]) + p_.narrow_gap);
      v = d_.rng.uniform(-0.5, 0.5) * n.size[1];
    } else {
      v = (side == 2 ? 1.0 : -1.0) * (0.5 * (n.size[1] + o.size[1]) + p_.narrow_gap);
      u = d_.rng.uniform(-0.5, 0.5) * n.size[0];
    }
    o.center = {mm(n.center[0] + ca * u - sa * v), mm(n.center[1] + sa * u + ca * v)};
    return true;
  }

  RoomDraw& d_;
  const RandomSceneConfig& p_;
};

}  // namespace

bool draw_furnished(RoomDraw& d) { return Furnished(d).run(); }

}  // namespace aif::families
