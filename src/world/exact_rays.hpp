// The range sensor's default backend (world.rays: exact): horizontal rays against the static
// boxes (walls and furniture) in double precision, without Bullet. Bullet's ray test on the
// boxes' triangle twins (static_queries.hpp) stays the reference; this one answers the same
// question the same way, only exactly:
//   - each box is seen as its four vertical faces (a horizontal ray never crosses the top or
//     the bottom: Bullet skips a triangle whose plane the ray does not cross strictly);
//   - a face is hit where the segment crosses its plane strictly between its ends (Bullet's
//     dist_a * dist_b < 0), so a ray starting on a face does not hit that face, and a ray
//     starting inside a box reports where it leaves it (Bullet's triangles are double-sided);
//   - the crossing counts if it lies on the face grown by Bullet's edge tolerance (below).
// Rays are the segment from -> to at one height z; the answer is the fraction of the segment
// to the nearest hit, 1 when nothing is hit (Bullet's ClosestRayResultCallback).
//
// Per box the 2D frame is precomputed (centre, cos and sin of the yaw, half extents); a ray is
// moved into each box's frame, where the faces are the lines x = +-hx and y = +-hy, and all
// four are tested without branches. There is no allocation and no bounding-volume tree: a room
// has about ten boxes, and the face test costs little more than a bounding-box test would. The
// sensor's fan shares its start: each box's frame is entered once per fan, the rays' frame
// (their reciprocals and slopes) is formed once per rotation the boxes share, the boxes wholly
// outside the fan's wedge are skipped, and the rays go through the box two at a time
// (docs/benchmarks.md, "Ray backends", has the costs and the agreement with Bullet).
#pragma once

#include <span>
#include <vector>

#include "aif/math.hpp"

namespace aif::world_detail {

// Bullet's btTriangleRaycastCallback accepts a crossing up to 1e-4 |n|^2 / (|edge| |n|) outside
// each edge of a triangle, |n| being twice its area. A box face is two right triangles with the
// face's sides a, b as legs, so an edge of length a is widened by 1e-4 a b / a = 1e-4 b: the
// face accepts crossings up to 2e-4 of its own half extent beyond each side, in both of its
// directions (0.2 mm beyond the end of a 2 m wall is a hit). Matching that keeps the backends
// equal for most rays that graze a box's vertical edge; Bullet's quantised bounding-box tree
// cuts its own tolerance short on most boxes, so some such rays still differ. (Near where a
// diagonal of a face meets a corner Bullet's two triangles accept a little more; that matters
// only for a ray within 2e-4 hz of a box's top or bottom, never at the default sensor height.)
inline constexpr double kBulletEdgeTolerance = 2e-4;

// Bullet skips a ray shorter than its float epsilon (btVector3::fuzzyZero): the fraction is 1.
inline constexpr double kMinRayLength = 1.1920928955078125e-7;  // FLT_EPSILON (m)

class ExactRayTargets {
 public:
  // A box with footprint centre (cx, cy), full sizes (sx, sy) along its own axes, rotated by
  // `yaw` (rad) about z, spanning z0 .. z0 + sz.
  void add_box(double cx, double cy, double z0, double sx, double sy, double sz, double yaw);

  // Fraction in [0, 1] of the horizontal segment from -> to at height z to its nearest hit on
  // a box; 1 when none is hit (or the segment is shorter than kMinRayLength).
  double ray_fraction(Vec2 from, Vec2 to, double z) const;

  // The same for rays sharing one start (the sensor's fan): fractions_out[i] is exactly
  // ray_fraction(from, to[i], z), but each box's frame is entered once per fan, the rays' frame
  // formed once per rotation, boxes outside a fan's wedge skipped, and the rays tested side by
  // side (the loop is vectorised).
  void fan_fractions(Vec2 from, std::span<const Vec2> to, double z,
                     std::span<double> fractions_out) const;

  // One box as add_box precomputes it.
  struct Box {
    double cx, cy;  // footprint centre (m)
    double c, s;    // cos, sin of the yaw: local = R(-yaw) (world - centre)
    double hx, hy;  // half extents: the faces are local x = +-hx and y = +-hy (m)
    double hx_grown, hy_grown;  // half extents grown by the edge tolerance (m)
    double cz, hz_grown;        // the z centre, and the half height grown by the tolerance (m)
  };

 private:
  std::vector<Box> boxes_;
};

}  // namespace aif::world_detail
