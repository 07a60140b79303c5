// The range sensor's Bullet backend (world.rays: bullet, the paper preset's): Bullet's own ray
// test against the static boxes' triangle twins (static_queries.hpp), evaluated by a flat loop
// instead of Bullet's generic machinery, and bit-identical to it.
//
// btCollisionWorld::rayTestSingle on a btBvhTriangleMeshShape does, per ray and box: move the
// ray into the box's frame, walk the mesh's quantised bounding-volume tree (a quantised
// box-box test, then btRayAabb2, per node), and run btTriangleRaycastCallback::processTriangle
// on each leaf that passes. Most of its cost is the walk's set-up, virtual calls and the
// per-triangle fetch from the striding mesh interface, not arithmetic. This class copies, once
// per box, what that test reads (the box's inverse transform, each leaf's quantised and
// unquantised bounds, each triangle's float vertices and the products of processTriangle that
// depend only on the triangle), and then per ray performs the same float operations in the same
// order, calling Bullet's inline helpers where Bullet does (btTransform, btVector3,
// quantizeWithClamp, testQuantizedAabbAgainstQuantizedAabb, btRayAabb2). So the fraction it
// returns is Bullet's to the last bit; tests/flat_bullet_rays_test.cpp checks that with ==
// on 10^5 rays and more, and world.rays: bullet-api runs Bullet's own path for comparison.
//
// Two facts make testing only the leaves enough. A parent's quantised box contains its
// children's (Bullet merges them by min/max of re-quantised bounds, which only grows), and both
// of the walk's tests are monotone in the box, so a leaf that passes has ancestors that pass:
// the walk would reach it. And the closest hit is the minimum over the accepted triangles
// whatever the order, because processTriangle keeps a hit only if it is strictly closer.
//
// Bit-identity assumes this file and Bullet are compiled to the same IEEE single-precision
// operations: x86-64 SSE scalar floats, no fused multiply-add contraction, no -ffast-math
// (Debian's libbullet and our Release build both are; Bullet's SIMD API is off on Linux).
#pragma once

#include <btBulletCollisionCommon.h>

#include <cstddef>
#include <span>
#include <vector>

#include "world/static_queries.hpp"

namespace aif::world_detail {

class FlatBulletRays {
 public:
  // Registers a box's ray twin. The twin (its mesh and tree) must outlive this object; its
  // transform and shape must not change.
  void add(const BoxRayProxy& proxy);

  std::size_t size() const { return boxes_.size(); }

  // Closest hit fraction in [0, 1] of the segment from -> to over every registered box, 1 when
  // nothing is hit: exactly StaticQueries::ray_fraction over the same twins.
  btScalar ray_fraction(const btVector3& from, const btVector3& to) const;

  // ray_fraction(from, to[r]) for every r, bit for bit: a fan of rays from one point (the range
  // sensor's), which enters each box's frame once for all its rays rather than once per ray
  // and box. out.size() must equal to.size().
  void fan_fractions(const btVector3& from, std::span<const btVector3> to,
                     std::span<btScalar> out) const;
  // Fans in rooms of at most this many boxes keep the starts on the stack; larger rooms go ray
  // by ray.
  static constexpr std::size_t kFanBoxes = 64;

 private:
  // One leaf of a box's tree: its triangle and the tree's bounds for it.
  struct Leaf {
    unsigned short quantized_min[3];
    unsigned short quantized_max[3];
    btVector3 bounds[2];  // unQuantize of the above (btRayAabb2's box)
    btVector3 vertex[3];  // as the striding mesh hands them to processTriangle
    btVector3 normal;     // (v1 - v0) x (v2 - v0), not normalised
    btScalar plane;       // v0 . normal
    btScalar edge_tolerance;  // -1e-4 |normal|^2
  };

  struct Box {
    btTransform world_to_local;   // the inverse rayTestSingle computes per call
    const btQuantizedBvh* tree;   // for quantizeWithClamp (its range and scale)
    std::size_t first_leaf, leaf_count;
  };

  // processTriangle on one leaf: the new closest fraction.
  static btScalar triangle_hit(const Leaf& leaf, const btVector3& from, const btVector3& to,
                               btScalar hit_fraction);
  // rayTestSingle on one box, with the callback's closest fraction so far; ray_source is
  // box.world_to_local * from, the ray's start in the box's frame.
  btScalar box_hit(const Box& box, const btVector3& ray_source, const btVector3& to,
                   btScalar hit_fraction) const;

  std::vector<Box> boxes_;
  std::vector<Leaf> leaves_;
  AabbList bounds_;  // the boxes' padded AABBs, as StaticQueries keeps them
};

}  // namespace aif::world_detail
