// Bullet 3.24's ray test on a box's triangle twin, flattened (see flat_bullet_rays.hpp). The
// Bullet functions each part follows are named beside it; the operations and their order are
// theirs.
#include "world/flat_bullet_rays.hpp"

namespace aif::world_detail {

void FlatBulletRays::add(const BoxRayProxy& proxy) {
  Box box;
  box.world_to_local = proxy.object.getWorldTransform().inverse();
  const btQuantizedBvh* tree = proxy.shape->getOptimizedBvh();
  box.tree = tree;
  box.first_leaf = leaves_.size();

  // The mesh's float vertices, as MyNodeOverlapCallback::processNode
  // (btBvhTriangleMeshShape::performRaycast) reads them: index triples into 4-float vertices,
  // times the mesh scaling.
  const btStridingMeshInterface* mesh = proxy.shape->getMeshInterface();
  const unsigned char* vertex_base = nullptr;
  const unsigned char* index_base = nullptr;
  int vertex_count = 0, vertex_stride = 0, index_stride = 0, face_count = 0;
  PHY_ScalarType vertex_type, index_type;
  mesh->getLockedReadOnlyVertexIndexBase(&vertex_base, vertex_count, vertex_type, vertex_stride,
                                         &index_base, index_stride, face_count, index_type, 0);
  const btVector3& scaling = mesh->getScaling();

  // The tree's leaves in its own order; the walk visits them in this order too.
  btQuantizedBvh& mutable_tree = *proxy.shape->getOptimizedBvh();
  const auto& nodes = mutable_tree.getQuantizedNodeArray();
  for (int n = 0; n < nodes.size(); ++n) {
    const btQuantizedBvhNode& node = nodes[n];
    if (!node.isLeafNode()) continue;
    Leaf leaf;
    for (int k = 0; k < 3; ++k) {
      leaf.quantized_min[k] = node.m_quantizedAabbMin[k];
      leaf.quantized_max[k] = node.m_quantizedAabbMax[k];
    }
    leaf.bounds[0] = tree->unQuantize(node.m_quantizedAabbMin);
    leaf.bounds[1] = tree->unQuantize(node.m_quantizedAabbMax);
    const auto* indices =
        reinterpret_cast<const unsigned int*>(index_base + node.getTriangleIndex() * index_stride);
    for (int j = 2; j >= 0; --j) {
      const auto* v = reinterpret_cast<const float*>(vertex_base + indices[j] * vertex_stride);
      leaf.vertex[j] = btVector3(v[0] * scaling.getX(), v[1] * scaling.getY(),
                                 v[2] * scaling.getZ());
    }
    // btTriangleRaycastCallback::processTriangle, the part that depends on the triangle alone.
    btVector3 v10;
    v10 = leaf.vertex[1] - leaf.vertex[0];
    btVector3 v20;
    v20 = leaf.vertex[2] - leaf.vertex[0];
    leaf.normal = v10.cross(v20);
    leaf.plane = leaf.vertex[0].dot(leaf.normal);
    btScalar edge_tolerance = leaf.normal.length2();
    edge_tolerance *= btScalar(-0.0001);
    leaf.edge_tolerance = edge_tolerance;
    leaves_.push_back(leaf);
  }
  mesh->unLockReadOnlyVertexBase(0);
  box.leaf_count = leaves_.size() - box.first_leaf;
  boxes_.push_back(box);
  bounds_.add(proxy.object);
}

// btTriangleRaycastCallback::processTriangle (flags 0, as ClosestRayResultCallback's), with
// reportHit's effect: the closest fraction becomes the hit's.
btScalar FlatBulletRays::triangle_hit(const Leaf& leaf, const btVector3& from,
                                      const btVector3& to, btScalar hit_fraction) {
  const btVector3& normal = leaf.normal;
  btScalar dist_a = normal.dot(from);
  dist_a -= leaf.plane;
  btScalar dist_b = normal.dot(to);
  dist_b -= leaf.plane;
  if (dist_a * dist_b >= btScalar(0.0)) return hit_fraction;  // same side of the plane
  const btScalar proj_length = dist_a - dist_b;
  const btScalar distance = (dist_a) / (proj_length);
  if (!(distance < hit_fraction)) return hit_fraction;
  btVector3 point;
  point.setInterpolate3(from, to, distance);
  btVector3 v0p;
  v0p = leaf.vertex[0] - point;
  btVector3 v1p;
  v1p = leaf.vertex[1] - point;
  btVector3 cp0;
  cp0 = v0p.cross(v1p);
  if (!(btScalar(cp0.dot(normal)) >= leaf.edge_tolerance)) return hit_fraction;
  btVector3 v2p;
  v2p = leaf.vertex[2] - point;
  btVector3 cp1;
  cp1 = v1p.cross(v2p);
  if (!(btScalar(cp1.dot(normal)) >= leaf.edge_tolerance)) return hit_fraction;
  btVector3 cp2;
  cp2 = v2p.cross(v0p);
  if (!(btScalar(cp2.dot(normal)) >= leaf.edge_tolerance)) return hit_fraction;
  return distance;
}

// btCollisionWorld::rayTestSingleInternal's concave branch for a btBvhTriangleMeshShape, then
// btQuantizedBvh::walkStacklessQuantizedTreeAgainstRay (box-cast extents zero) on the leaves.
btScalar FlatBulletRays::box_hit(const Box& box, const btVector3& ray_source,
                                 const btVector3& to, btScalar hit_fraction) const {
  const btVector3 ray_target = box.world_to_local * to;

  btVector3 ray_direction = (ray_target - ray_source);
  ray_direction.safeNormalize();
  const btScalar lambda_max = ray_direction.dot(ray_target - ray_source);
  for (int k = 0; k < 3; ++k)
    ray_direction[k] = ray_direction[k] == btScalar(0.0) ? btScalar(BT_LARGE_FLOAT)
                                                         : btScalar(1.0) / ray_direction[k];
  const unsigned int sign[3] = {ray_direction[0] < 0.0, ray_direction[1] < 0.0,
                                ray_direction[2] < 0.0};
  btVector3 ray_aabb_min = ray_source;
  btVector3 ray_aabb_max = ray_source;
  ray_aabb_min.setMin(ray_target);
  ray_aabb_max.setMax(ray_target);
  // (Bullet adds the box-cast extents here, zero for a ray: x + 0 is x, and -0 + 0 = +0
  // quantises the same.)
  unsigned short query_min[3];
  unsigned short query_max[3];
  box.tree->quantizeWithClamp(query_min, ray_aabb_min, 0);
  box.tree->quantizeWithClamp(query_max, ray_aabb_max, 1);

  const Leaf* leaf = leaves_.data() + box.first_leaf;
  for (std::size_t i = 0; i < box.leaf_count; ++i, ++leaf) {
    if (!testQuantizedAabbAgainstQuantizedAabb(query_min, query_max, leaf->quantized_min,
                                               leaf->quantized_max))
      continue;
    btScalar param = 1.0;
    if (!btRayAabb2(ray_source, ray_direction, sign, leaf->bounds, param, 0.0f, lambda_max))
      continue;
    hit_fraction = triangle_hit(*leaf, ray_source, ray_target, hit_fraction);
  }
  return hit_fraction;
}

btScalar FlatBulletRays::ray_fraction(const btVector3& from, const btVector3& to) const {
  btScalar closest = 1;  // ClosestRayResultCallback's m_closestHitFraction
  bounds_.visit_ray(
      from, to, [&] { return closest; },
      [&](std::size_t i) {
        closest = box_hit(boxes_[i], boxes_[i].world_to_local * from, to, closest);
      });
  return closest;
}

void FlatBulletRays::fan_fractions(const btVector3& from, std::span<const btVector3> to,
                                   std::span<btScalar> out) const {
  if (boxes_.size() > kFanBoxes) {
    for (std::size_t r = 0; r < to.size(); ++r) out[r] = ray_fraction(from, to[r]);
    return;
  }
  // The start in each box's frame, and the boxes' AABBs less the start: the same products and
  // differences rayTestSingle and the AABB pass form for every ray.
  btVector3 source[kFanBoxes];
  AabbList::Bounds relative[kFanBoxes];
  for (std::size_t i = 0; i < boxes_.size(); ++i) source[i] = boxes_[i].world_to_local * from;
  bounds_.relative_corners(from, relative);
  for (std::size_t r = 0; r < to.size(); ++r) {
    btScalar closest = 1;
    bounds_.visit_ray(
        from, to[r], [&] { return closest; },
        [&](std::size_t i) { closest = box_hit(boxes_[i], source[i], to[r], closest); },
        relative);
    out[r] = closest;
  }
}

}  // namespace aif::world_detail
