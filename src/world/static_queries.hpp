// Bullet queries (rays and convex sweeps) against the room's static geometry: walls and
// furniture, the only things the range sensor and the motion check see (sec 4.2, sec 5).
//
// A btCollisionWorld would find the candidate objects by walking its broadphase tree and then
// run Bullet's per-shape test (btCollisionWorld::rayTestSingle / objectQuerySingle) on each.
// The room holds about ten static boxes, so a flat list of their AABBs is cheaper than the tree;
// candidates are tested nearest-first and the scan stops once the next AABB starts beyond the
// closest hit so far. The per-shape tests are Bullet's own, so the results equal those of a
// btCollisionWorld holding the same objects (tests/world_test.cpp checks this bit for bit).
//
// Rays meet each box as its 12 triangles (BoxRayProxy) rather than as a btBoxShape. Bullet 3.24
// casts rays against convex shapes with btSubsimplexConvexCast, which on rotated boxes reports
// hits up to several centimetres short, misses some and invents others; its GJK alternative
// (kF_UseGjkConvexCastRaytest) stops up to 1 mm short and costs about 1 us per box. Bullet's
// ray-triangle test is exact to float precision and several times faster. The motion sweep
// keeps the btBoxShape bodies (btContinuousConvexCollision, the same as convexSweepTest), and
// meets a box longer than kLongBoxSide as the stretch of it within the sweep's reach
// (box_window.hpp: Bullet's float GJK loses long boxes).
#pragma once

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "world/box_window.hpp"

namespace aif::world_detail {

// The 12 triangles of a box with half extents `half`, in the box's own frame.
inline std::unique_ptr<btTriangleMesh> box_triangle_mesh(const btVector3& half) {
  auto mesh = std::make_unique<btTriangleMesh>();
  btVector3 c[8];
  for (int i = 0; i < 8; ++i)
    c[i] = btVector3((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                     (i & 4) ? half.z() : -half.z());
  static constexpr int kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : kFaces) {
    mesh->addTriangle(c[f[0]], c[f[1]], c[f[2]]);
    mesh->addTriangle(c[f[0]], c[f[2]], c[f[3]]);
  }
  return mesh;
}

// A ray-only twin of a static box body: the same box (full extents, margin included) as a
// triangle mesh at the same transform. Not part of any world.
struct BoxRayProxy {
  std::unique_ptr<btTriangleMesh> mesh;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  btCollisionObject object;

  explicit BoxRayProxy(const btCollisionObject& box_body) {
    const auto* box = static_cast<const btBoxShape*>(box_body.getCollisionShape());
    mesh = box_triangle_mesh(box->getHalfExtentsWithMargin());
    shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
    object.setCollisionShape(shape.get());
    object.setWorldTransform(box_body.getWorldTransform());
  }
};

// The padded world AABBs of static objects, in registration order, and the ray pass over them
// that StaticQueries and FlatBulletRays share.
class AabbList {
 public:
  void add(const btCollisionObject& object) {
    Bounds b;
    object.getCollisionShape()->getAabb(object.getWorldTransform(), b.corner[0], b.corner[1]);
    // Grow a little so that float rounding in the slab test never drops a grazing candidate;
    // a superset of candidates cannot change the closest hit.
    const btVector3 pad(kAabbPad, kAabbPad, kAabbPad);
    b.corner[0] -= pad;
    b.corner[1] += pad;
    bounds_.push_back(b);
  }

  std::size_t size() const { return bounds_.size(); }

  // Whether the AABB of entry i overlaps the box lo .. hi.
  bool overlaps(std::size_t i, const btVector3& lo, const btVector3& hi) const {
    return TestAabbAgainstAabb2(lo, hi, bounds_[i].corner[0], bounds_[i].corner[1]);
  }

  // Calls visit(i) for every entry whose AABB the segment from -> to crosses, nearest AABB
  // first, until the next AABB starts at or beyond closest() (the closest hit fraction so far:
  // a hit inside an AABB lies at or beyond its entry, so nothing further can win).
  //
  // `relative`, when given, holds relative_corners(from): the corners less the ray's start,
  // which a fan of rays from one start shares (the same differences visit_ray forms otherwise).
  struct Bounds {
    btVector3 corner[2];  // min, max (as btRayAabb2 wants them)
  };
  void relative_corners(const btVector3& from, Bounds* out) const {
    for (std::size_t i = 0; i < bounds_.size(); ++i)
      out[i] = {{bounds_[i].corner[0] - from, bounds_[i].corner[1] - from}};
  }
  template <class Closest, class Visit>
  void visit_ray(const btVector3& from, const btVector3& to, Closest closest, Visit visit,
                 const Bounds* relative = nullptr) const {
    const btVector3 d = to - from;
    if (d.fuzzyZero()) return;
    btVector3 inv;
    unsigned int sign[3];
    for (int k = 0; k < 3; ++k) {
      inv[k] = d[k] == btScalar(0) ? btScalar(BT_LARGE_FLOAT) : btScalar(1) / d[k];
      sign[k] = inv[k] < btScalar(0) ? 1u : 0u;
    }
    // Candidates (entry fraction, index), kept sorted by insertion; the list is short.
    Candidate stack_buf[kStackCandidates];
    std::vector<Candidate> heap_buf;
    Candidate* cand = stack_buf;
    if (bounds_.size() > kStackCandidates) {
      heap_buf.resize(bounds_.size());
      cand = heap_buf.data();
    }
    std::size_t n = 0;
    for (std::size_t i = 0; i < bounds_.size(); ++i) {
      btScalar t_enter;
      Bounds own;
      if (!relative) own = {{bounds_[i].corner[0] - from, bounds_[i].corner[1] - from}};
      if (!ray_crosses(relative ? relative[i].corner : own.corner, inv, sign, t_enter)) continue;
      t_enter = std::max(t_enter, btScalar(0));
      std::size_t j = n++;
      while (j > 0 && cand[j - 1].first > t_enter) {
        cand[j] = cand[j - 1];
        --j;
      }
      cand[j] = {t_enter, i};
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (cand[k].first >= closest()) break;
      visit(cand[k].second);
    }
  }

 private:
  // btRayAabb2(from, inv, sign, bounds, t_enter, 0, 1), the same operations in the same order,
  // but with its two early returns folded into the result: a ray's fan meets the boxes in no
  // pattern a branch predictor learns. `relative` is the bounds less `from` (btRayAabb2's first
  // operation). Where btRayAabb2 returns true, t_enter is its tmin.
  static bool ray_crosses(const btVector3 relative[2], const btVector3& inv,
                          const unsigned int sign[3], btScalar& t_enter) {
    btScalar tmin = relative[sign[0]].getX() * inv.getX();
    btScalar tmax = relative[1 - sign[0]].getX() * inv.getX();
    const btScalar tymin = relative[sign[1]].getY() * inv.getY();
    const btScalar tymax = relative[1 - sign[1]].getY() * inv.getY();
    bool crosses = !(tmin > tymax) & !(tymin > tmax);
    tmin = tymin > tmin ? tymin : tmin;
    tmax = tymax < tmax ? tymax : tmax;
    const btScalar tzmin = relative[sign[2]].getZ() * inv.getZ();
    const btScalar tzmax = relative[1 - sign[2]].getZ() * inv.getZ();
    crosses = crosses & !(tmin > tzmax) & !(tzmin > tmax);
    tmin = tzmin > tmin ? tzmin : tmin;
    tmax = tzmax < tmax ? tzmax : tmax;
    crosses = crosses & (tmin < btScalar(1)) & (tmax > btScalar(0));
    t_enter = tmin;
    return crosses;
  }

  static constexpr btScalar kAabbPad = btScalar(1e-3);  // (m)
  static constexpr std::size_t kStackCandidates = 32;
  // A plain struct, not a std::pair: a pair's default constructor zeroes, and the stack buffer
  // of 32 would be cleared for every ray.
  struct Candidate {
    btScalar first;
    std::size_t second;
  };

  std::vector<Bounds> bounds_;
};

class StaticQueries {
 public:
  // Registers a static object (its transform and shape must not change afterwards).
  void add(btCollisionObject* object) {
    bounds_.add(*object);
    objects_.push_back(object);
    const btCollisionShape* shape = object->getCollisionShape();
    long_boxes_.push_back(shape->getShapeType() == BOX_SHAPE_PROXYTYPE &&
                          is_long_box(*static_cast<const btBoxShape*>(shape)));
  }

  std::size_t size() const { return objects_.size(); }

  // Closest hit fraction in [0, 1] of the segment from -> to (1 when nothing is hit), from
  // Bullet's ray-vs-shape test.
  btScalar ray_fraction(const btVector3& from, const btVector3& to) const {
    btCollisionWorld::ClosestRayResultCallback hit(from, to);
    cast_ray(from, to, hit);
    return hit.hasHit() ? hit.m_closestHitFraction : btScalar(1);
  }

  // Runs Bullet's ray test on every static object whose AABB the segment crosses, nearest AABB
  // first, until the next AABB starts beyond the callback's closest hit.
  void cast_ray(const btVector3& from, const btVector3& to,
                btCollisionWorld::RayResultCallback& callback) const {
    btTransform from_t, to_t;
    from_t.setIdentity();
    from_t.setOrigin(from);
    to_t.setIdentity();
    to_t.setOrigin(to);
    // rayTestSingle only reports fractions below the closest so far.
    bounds_.visit_ray(
        from, to, [&] { return callback.m_closestHitFraction; },
        [&](std::size_t i) {
          btCollisionObject* o = objects_[i];
          btCollisionWorld::rayTestSingle(from_t, to_t, o, o->getCollisionShape(),
                                          o->getWorldTransform(), callback);
        });
  }

  // Bullet's convex sweep (btContinuousConvexCollision, as in btCollisionWorld::convexSweepTest)
  // of `shape` from `from` to `to` (pure translation) against every static object whose AABB the
  // swept AABB overlaps; a long box is met as its window (BoxWindow), reported as the box.
  void sweep(const btConvexShape& shape, const btTransform& from, const btTransform& to,
             btCollisionWorld::ConvexResultCallback& callback) const {
    btVector3 lo0, hi0, lo1, hi1;
    shape.getAabb(from, lo0, hi0);
    shape.getAabb(to, lo1, hi1);
    lo0.setMin(lo1);
    hi0.setMax(hi1);
    double reach = -1.0;  // the shape's bounding radius, once a long box needs it
    for (std::size_t i = 0; i < objects_.size(); ++i) {
      if (!bounds_.overlaps(i, lo0, hi0)) continue;
      btCollisionObject* o = objects_[i];
      if (long_boxes_[i]) {
        if (reach < 0.0) {
          btVector3 centre;
          btScalar radius;
          shape.getBoundingSphere(centre, radius);
          reach = double(radius) + double(centre.length());
        }
        const BoxWindow window(*static_cast<const btBoxShape*>(o->getCollisionShape()),
                               o->getWorldTransform(), from, to, reach);
        if (window.reachable)
          btCollisionWorld::objectQuerySingle(&shape, from, to, o, &window.shape,
                                              window.transform, callback, btScalar(0));
        continue;
      }
      btCollisionWorld::objectQuerySingle(&shape, from, to, o, o->getCollisionShape(),
                                          o->getWorldTransform(), callback, btScalar(0));
    }
  }

 private:
  AabbList bounds_;
  std::vector<btCollisionObject*> objects_;
  std::vector<bool> long_boxes_;  // a box with a side longer than kLongBoxSide
};

}  // namespace aif::world_detail
