// Segments and convex polygons in the plane: the geometry the footprints (footprint.cpp) and the
// oracle's path search (oracle.cpp) share.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "aif/math.hpp"

namespace aif::polygon {

inline constexpr double kInsideEps = 1e-7;  // a point this close to a polygon's edge is on it (m)

inline double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// The parameter t in [lo, hi] of the point of segment a + t (b - a) nearest to p.
inline double nearest_parameter(Vec2 p, Vec2 a, Vec2 b, double lo = 0.0, double hi = 1.0) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  return std::clamp(t, lo, hi);
}

inline Vec2 at_parameter(Vec2 a, Vec2 b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; }

inline double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  return distance(p, at_parameter(a, b, nearest_parameter(p, a, b)));
}

// Projections of a polygon on an axis.
inline std::pair<double, double> project(const std::array<Vec2, 4>& poly, Vec2 axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec2& v : poly) {
    const double s = v.x * axis.x + v.y * axis.y;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return {lo, hi};
}

// The parameters [t0, t1] (within [0, 1]) of the part of segment a + t (b - a) inside the
// convex CCW polygon shrunk by `shrink` (Cyrus-Beck clipping); t0 > t1 when there is none.
// normal(i) is the outward unit normal of edge i (from vertex i), or nothing for an edge that
// does not count (of no length).
template <class Normal>
std::pair<double, double> cyrus_beck(std::span<const Vec2> poly, Vec2 a, Vec2 b, double shrink, Normal&& normal) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d{b.x - a.x, b.y - a.y};
  for (size_t i = 0; i < poly.size(); ++i) {
    const std::optional<Vec2> nrm = normal(i);
    if (!nrm) continue;
    const Vec2 v = poly[i];
    const double num = nrm->x * (a.x - v.x) + nrm->y * (a.y - v.y) + shrink;
    const double den = nrm->x * d.x + nrm->y * d.y;
    if (den == 0.0) {
      if (num >= 0.0) return {1.0, 0.0};
      continue;
    }
    const double t = -num / den;
    if (den < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 >= t1) return {1.0, 0.0};
  }
  return {t0, t1};
}

// cyrus_beck with the edges' normals computed on the way.
inline std::pair<double, double> clip_segment(std::span<const Vec2> poly, Vec2 a, Vec2 b, double shrink) {
  return cyrus_beck(poly, a, b, shrink, [poly](size_t i) -> std::optional<Vec2> {
    const Vec2 v = poly[i], w = poly[(i + 1) % poly.size()];
    const double len = distance(v, w);
    if (len <= 0.0) return std::nullopt;
    // Outward unit normal of edge v->w of a CCW polygon.
    return Vec2{(w.y - v.y) / len, -(w.x - v.x) / len};
  });
}

// Does the segment a-b run through the interior of the convex CCW polygon (clipping against
// the polygon shrunk by kInsideEps)? Grazing an edge or a vertex is not a crossing.
inline bool segment_crosses(std::span<const Vec2> poly, Vec2 a, Vec2 b) {
  const auto [t0, t1] = clip_segment(poly, a, b, kInsideEps);
  return t1 - t0 > 1e-12;
}

// Removes the open interval (lo, hi) from a list of closed intervals.
inline void subtract(std::vector<std::pair<double, double>>& pieces, double lo, double hi) {
  std::vector<std::pair<double, double>> out;
  for (const auto& [a, b] : pieces) {
    if (hi <= a || lo >= b) {
      out.push_back({a, b});
      continue;
    }
    if (lo > a) out.push_back({a, lo});
    if (hi < b) out.push_back({hi, b});
  }
  pieces = std::move(out);
}

}  // namespace aif::polygon
