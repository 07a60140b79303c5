// The part of a long static box that one motion sweep can reach, for Bullet's convex sweep.
//
// Bullet (Debian's build is single precision) loses long boxes: GJK's simplex of the robot's
// capsule against a box whose corners lie tens of metres away degenerates in float, its
// separating axis tilts (1.7 degrees on a 60 m wall), and the sanity check that follows GJK
// (btGjkPairDetector compares the support points along the axis and its opposite) then reads the
// far corners through the tilt and flips the normal into the box. btContinuousConvexCollision
// takes the flipped normal for a motion away from the wall and reports no hit: in rooms of 60 m
// and more the robot drove into and through the walls. On boxes up to 16 m (the longest box of
// the frozen suite's rooms is 12.2 m) GJK's distance error stays within 1.5e-6 m and its tilt
// within 0.22 degrees (300,000 placements beside a face at each of 6.2, 8, 12.2 and 16 m), and
// the flip test cannot misread that: it flips only when tilt x the lateral offset from the box's
// centre (at most 8 m) exceeds the capsule's distance from that centre along the normal (at
// least its 0.2 m radius), and 0.0038 rad x 8 m is 0.03 m.
//
// So a box side longer than kLongBoxSide is cut, for each sweep, to the stretch the swept shape
// can reach: along that axis the box keeps [min - pad, max + pad] of the sweep's path (pad: the
// shape's bounding radius and some slack), clamped to the box. Every point of the swept shape
// has its closest point on the box inside that stretch (the box is convex and the cut runs
// across the axis), so the window is the same obstacle to the sweep, only short. The faces that
// remain keep the box's own numbers (its implicit half extents, its margin, its rotation), so a
// wall's face stays where the whole wall had it.
#pragma once

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>

namespace aif::world_detail {

// A box side longer than this (m) is cut to its reachable stretch for a sweep.
inline constexpr double kLongBoxSide = 16.0;
// Beyond the swept shape's bounding radius, the stretch a window keeps either side (m): far
// more than the float error of the projection, so the cut faces are never within reach.
inline constexpr double kWindowSlack = 0.25;

// Does this box need windows (a side longer than kLongBoxSide)?
inline bool is_long_box(const btBoxShape& box) {
  const btVector3 h = box.getHalfExtentsWithMargin();
  return 2.0 * double(std::max({h.x(), h.y(), h.z()})) > kLongBoxSide;
}

// A long box as one sweep sees it: `shape` at `transform`, or `reachable` false when the sweep
// cannot come near it. Built on the stack per sweep (a btBoxShape holds no heap memory).
struct BoxWindow {
  btBoxShape shape{btVector3(1, 1, 1)};
  btTransform transform;
  bool reachable = true;

  // `box` at `box_transform`; the sweep moves a shape of bounding radius `reach` (m) from the
  // origin of `from` to that of `to` (a translation).
  BoxWindow(const btBoxShape& box, const btTransform& box_transform, const btTransform& from,
            const btTransform& to, double reach) {
    const btMatrix3x3& basis = box_transform.getBasis();
    const btVector3& centre = box_transform.getOrigin();
    const btVector3 half = box.getHalfExtentsWithMargin();
    const btVector3 implicit = box.getImplicitShapeDimensions();
    const double margin = double(box.getMargin());
    const double pad = reach + kWindowSlack;
    // The path's ends in the box's frame (double: the window's placement, not its faces).
    double p0[3], p1[3];
    for (int k = 0; k < 3; ++k) {
      const btVector3 axis = basis.getColumn(k);
      p0[k] = 0.0;
      p1[k] = 0.0;
      for (int j = 0; j < 3; ++j) {
        p0[k] += double(axis[j]) * (double(from.getOrigin()[j]) - double(centre[j]));
        p1[k] += double(axis[j]) * (double(to.getOrigin()[j]) - double(centre[j]));
      }
    }
    btVector3 window_implicit = implicit;
    double shift[3] = {0.0, 0.0, 0.0};  // the window's centre in the box's frame
    for (int k = 0; k < 3; ++k) {
      const double h = double(half[k]);
      if (2.0 * h <= kLongBoxSide) continue;
      const double lo = std::max(-h, std::min(p0[k], p1[k]) - pad);
      const double hi = std::min(h, std::max(p0[k], p1[k]) + pad);
      if (!(lo < hi)) {
        reachable = false;
        return;
      }
      shift[k] = 0.5 * (lo + hi);
      window_implicit[k] = btScalar(0.5 * (hi - lo) - margin);
    }
    shape.setMargin(box.getMargin());
    shape.setImplicitShapeDimensions(window_implicit);
    double origin[3];
    for (int j = 0; j < 3; ++j) {
      origin[j] = double(centre[j]);
      for (int k = 0; k < 3; ++k) origin[j] += double(basis[j][k]) * shift[k];
    }
    transform = btTransform(basis, btVector3(btScalar(origin[0]), btScalar(origin[1]),
                                             btScalar(origin[2])));
  }
};

}  // namespace aif::world_detail
