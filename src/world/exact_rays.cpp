#include "world/exact_rays.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace aif::world_detail {

namespace {

// A NaN with every bit set: "no hit" for a face, and a select against it is a bitwise or.
const double kNoHit = std::bit_cast<double>(~0ull);
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A box as one ray start sees it: the start in the box's frame, and the offsets from it to the
// face lines along each axis (the numerators of the crossing fractions). A fan shares them.
struct StartInBox {
  double px, py;    // the start, box frame
  double nx0, nx1;  // -hx - px, hx - px
  double ny0, ny1;  // -hy - py, hy - py
};

StartInBox start_in_box(const ExactRayTargets::Box& b, Vec2 from) {
  const double ox = from.x - b.cx, oy = from.y - b.cy;
  StartInBox s;
  s.px = b.c * ox + b.s * oy;
  s.py = b.c * oy - b.s * ox;
  s.nx0 = -b.hx - s.px;
  s.nx1 = b.hx - s.px;
  s.ny0 = -b.hy - s.py;
  s.ny1 = b.hy - s.py;
  return s;
}

// Does a ray at height z meet the box at all? (Its height is the same all along.)
bool spans_height(const ExactRayTargets::Box& b, double z) {
  return std::abs(z - b.cz) <= b.hz_grown;
}

// The segment's crossing t = n / q_u with a face line u = const, if it lies ahead of the start
// (t > 0) and on the face grown by the tolerance (|v| <= v_limit there, v = p_v + t q_v);
// kNoHit otherwise. A segment parallel to the face (q_u = 0, inv = +-inf) gives t = +-inf or
// NaN and v = +-inf or NaN, which fail the tests: Bullet skips a plane the ray does not cross.
inline double face_crossing(double n, double inv, double slope, double p_v, double v_limit) {
  const double t = n * inv;
  const double v = p_v + n * slope;
  const bool miss = (t <= 0.0) | !(std::abs(v) <= v_limit);
  return miss ? kNoHit : t;
}

// t if it is nearer than best, else best (also for t = NaN): SSE2's minpd.
inline double nearer(double t, double best) { return t < best ? t : best; }

// A ray as boxes of one rotation (cos c, sin sn) see it: the reciprocals of its displacement
// in their frame, and the slopes dv/du along each face's normal.
struct RayInFrame {
  double inv_x, inv_y, slope_x, slope_y;
};

inline RayInFrame ray_in_frame(double c, double sn, double dx, double dy) {
  const double qx = c * dx + sn * dy, qy = c * dy - sn * dx;  // displacement, box frame
  const double inv_x = 1.0 / qx, inv_y = 1.0 / qy;
  return {inv_x, inv_y, qy * inv_x, qx * inv_y};
}

// The nearest fraction below `best` at which the ray meets the box, or `best`. Every face line
// the segment crosses is tested, as Bullet tests every triangle, and the nearest crossing wins:
// from outside the box that is where the ray enters (or grazes a face's tolerance zone), from
// inside where it leaves. No branches.
inline double face_fraction(const ExactRayTargets::Box& b, const StartInBox& s,
                            const RayInFrame& r, double best) {
  best = nearer(face_crossing(s.nx0, r.inv_x, r.slope_x, s.py, b.hy_grown), best);
  best = nearer(face_crossing(s.nx1, r.inv_x, r.slope_x, s.py, b.hy_grown), best);
  best = nearer(face_crossing(s.ny0, r.inv_y, r.slope_y, s.px, b.hx_grown), best);
  return nearer(face_crossing(s.ny1, r.inv_y, r.slope_y, s.px, b.hx_grown), best);
}

// The same for the segment along the world displacement (dx, dy) from the start.
inline double box_fraction(const ExactRayTargets::Box& b, const StartInBox& s, double dx,
                           double dy, double best) {
  return face_fraction(b, s, ray_in_frame(b.c, b.s, dx, dy), best);
}

// The rays of a fan as boxes of one rotation see them (ray_in_frame for each, one array per
// quantity, so that two rays load side by side). Boxes of the same yaw
// (most rooms have every wall and most furniture at yaw 0) form the same numbers from the same
// operands, so a fan forms them once per rotation, not once per box.
struct FanInFrame {
  static constexpr std::size_t kLanes = 32;
  double inv_x[kLanes], inv_y[kLanes], slope_x[kLanes], slope_y[kLanes];
};

// With SSE2 two rays go side by side through the very same operations as box_fraction's (the
// same IEEE results: the compiler does not fuse or reorder them), as the compiler does not find
// minpd and the or-select by itself.
void fan_in_frame(double c, double sn, const double* dx, const double* dy, std::size_t m,
                  FanInFrame& f) {
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128d cv = _mm_set1_pd(c), sv = _mm_set1_pd(sn), one = _mm_set1_pd(1.0);
  for (; i + 2 <= m; i += 2) {
    const __m128d x = _mm_loadu_pd(dx + i), y = _mm_loadu_pd(dy + i);
    const __m128d qx = _mm_add_pd(_mm_mul_pd(cv, x), _mm_mul_pd(sv, y));
    const __m128d qy = _mm_sub_pd(_mm_mul_pd(cv, y), _mm_mul_pd(sv, x));
    const __m128d inv_x = _mm_div_pd(one, qx), inv_y = _mm_div_pd(one, qy);
    _mm_storeu_pd(f.inv_x + i, inv_x);
    _mm_storeu_pd(f.inv_y + i, inv_y);
    _mm_storeu_pd(f.slope_x + i, _mm_mul_pd(qy, inv_x));
    _mm_storeu_pd(f.slope_y + i, _mm_mul_pd(qx, inv_y));
  }
#endif
  for (; i < m; ++i) {
    const RayInFrame r = ray_in_frame(c, sn, dx[i], dy[i]);
    f.inv_x[i] = r.inv_x;
    f.inv_y[i] = r.inv_y;
    f.slope_x[i] = r.slope_x;
    f.slope_y[i] = r.slope_y;
  }
}

// face_fraction for rays i = 0 .. m-1 of a fan, the rays in the box's frame given.
void fan_box_fractions(const ExactRayTargets::Box& b, const StartInBox& s, const FanInFrame& f,
                       double* best, std::size_t m) {
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  const __m128d magnitude = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffll));
  const __m128d px = _mm_set1_pd(s.px), py = _mm_set1_pd(s.py);
  const __m128d lim_x = _mm_set1_pd(b.hx_grown), lim_y = _mm_set1_pd(b.hy_grown);
  const __m128d nx0 = _mm_set1_pd(s.nx0), nx1 = _mm_set1_pd(s.nx1);
  const __m128d ny0 = _mm_set1_pd(s.ny0), ny1 = _mm_set1_pd(s.ny1);
  const auto crossing = [&](__m128d n, __m128d inv, __m128d slope, __m128d p_v, __m128d v_limit,
                            __m128d nearest) {
    const __m128d t = _mm_mul_pd(n, inv);
    const __m128d v = _mm_add_pd(p_v, _mm_mul_pd(n, slope));
    const __m128d miss =
        _mm_or_pd(_mm_cmple_pd(t, zero), _mm_cmpnle_pd(_mm_and_pd(v, magnitude), v_limit));
    return _mm_min_pd(_mm_or_pd(t, miss), nearest);  // minpd returns `nearest` for a NaN
  };
  for (; i + 2 <= m; i += 2) {
    const __m128d inv_x = _mm_loadu_pd(f.inv_x + i), inv_y = _mm_loadu_pd(f.inv_y + i);
    const __m128d slope_x = _mm_loadu_pd(f.slope_x + i), slope_y = _mm_loadu_pd(f.slope_y + i);
    __m128d nearest = _mm_loadu_pd(best + i);
    nearest = crossing(nx0, inv_x, slope_x, py, lim_y, nearest);
    nearest = crossing(nx1, inv_x, slope_x, py, lim_y, nearest);
    nearest = crossing(ny0, inv_y, slope_y, px, lim_x, nearest);
    nearest = crossing(ny1, inv_y, slope_y, px, lim_x, nearest);
    _mm_storeu_pd(best + i, nearest);
  }
#endif
  for (; i < m; ++i)
    best[i] = face_fraction(b, s, {f.inv_x[i], f.inv_y[i], f.slope_x[i], f.slope_y[i]}, best[i]);
}

// The wedge a fan's rays span, when they span one of less than about 174 degrees: three lines
// through the start (the first and last rays' and the one across their bisector h) such that
// every ray's displacement d, as computed, lies on the inner side of each (n . d >= 0 for the
// three inward normals n, within a slack far below the margin; checked ray by ray, so rounding
// cannot let a ray through that points elsewhere). A box wholly beyond one of the lines cannot be met by any ray of the fan: every
// point of every segment lies on the inner side, and a crossing the face test accepts lies on
// the box grown by the tolerance. "Wholly beyond" is asked of the grown box's support along the
// line's normal, less a margin far beyond the rounding of these products at the box's and the
// rays' scale: the rays met and their fractions are exactly those of testing every box. Rays
// shorter than kMinRayLength are answered 1 whatever the boxes, and are not asked.
struct FanWedge {
  bool valid = false;
  // The three lines' inward normals n (unit): a ray's point q has n . (q - from) >= 0.
  double nx[3] = {0.0, 0.0, 0.0}, ny[3] = {0.0, 0.0, 0.0};
  double scale = 0.0;  // the longest ray's |dx| + |dy| (m), for the margin
};

constexpr double kWedgeMargin = 1e-6;         // m, absolute
constexpr double kWedgeMarginRelative = 1e-9;  // of the box's distance, its size and the rays'
constexpr double kWedgeSlack = 1e-12;          // a ray's n . d may fall below 0 by this x |d|

bool too_short(double dx, double dy) {
  return !(dx * dx + dy * dy >= kMinRayLength * kMinRayLength);
}

FanWedge fan_wedge(const double* dx, const double* dy, std::size_t m) {
  FanWedge w;
  if (m < 2 || too_short(dx[0], dy[0]) || too_short(dx[m - 1], dy[m - 1])) return w;
  // Not too short, so the squares do not underflow; past ~1e154 m they overflow: no wedge.
  const double la = std::sqrt(dx[0] * dx[0] + dy[0] * dy[0]);
  const double lb = std::sqrt(dx[m - 1] * dx[m - 1] + dy[m - 1] * dy[m - 1]);
  if (!(la < kInfinity && lb < kInfinity)) return w;
  double ax = dx[0] / la, ay = dy[0] / la, bx = dx[m - 1] / lb, by = dy[m - 1] / lb;
  const double turn = ax * by - ay * bx;
  if (!(turn != 0.0)) return w;  // parallel (or NaN): no wedge below 180 degrees
  if (turn < 0.0) {
    std::swap(ax, bx);
    std::swap(ay, by);
  }
  // |h| = 2 cos(half the wedge's angle): near 180 degrees h is the rounding of a difference, and
  // its direction means little. The sensor's 90 degrees give 1.41.
  const double hx = ax + bx, hy = ay + by, lh = std::sqrt(hx * hx + hy * hy);
  if (!(lh >= 0.1)) return w;
  w.nx[0] = -ay, w.ny[0] = ax;  // n . d = cross(a, d)
  w.nx[1] = by, w.ny[1] = -bx;  // n . d = cross(d, b)
  w.nx[2] = hx / lh, w.ny[2] = hy / lh;
  for (std::size_t i = 0; i < m; ++i) {
    if (too_short(dx[i], dy[i])) continue;
    // The edge rays themselves give n . d of the order of their rounding, either sign: a ray
    // counts as inside within kWedgeSlack of its length, a thousandth of the margin's part
    // for the rays' scale (a ray pointing elsewhere misses by far more).
    const double length = std::abs(dx[i]) + std::abs(dy[i]);
    for (int k = 0; k < 3; ++k)
      if (!(w.nx[k] * dx[i] + w.ny[k] * dy[i] >= -kWedgeSlack * length)) return w;
    w.scale = std::max(w.scale, length);
  }
  w.valid = w.scale < kInfinity;
  return w;
}

// Is the box (grown by the tolerance and the margin) wholly beyond one of the wedge's lines?
bool outside_wedge(const FanWedge& w, const ExactRayTargets::Box& b, Vec2 from) {
  if (!w.valid) return false;
  const double px = b.cx - from.x, py = b.cy - from.y;
  const double size = b.hx_grown + b.hy_grown;
  const double margin =
      kWedgeMargin + kWedgeMarginRelative * (std::abs(px) + std::abs(py) + size + w.scale);
  if (!(margin < kInfinity)) return false;
  for (int k = 0; k < 3; ++k) {
    // The box's axes are u = (c, s) and v = (-s, c): its farthest point along n lies
    // hx |n . u| + hy |n . v| beyond its centre.
    const double nu = w.nx[k] * b.c + w.ny[k] * b.s, nv = w.ny[k] * b.c - w.nx[k] * b.s;
    const double reach = b.hx_grown * std::abs(nu) + b.hy_grown * std::abs(nv) + margin;
    if (w.nx[k] * px + w.ny[k] * py < -reach) return true;
  }
  return false;
}

bool same_rotation(const ExactRayTargets::Box& a, const ExactRayTargets::Box& b) {
  return std::bit_cast<unsigned long long>(a.c) == std::bit_cast<unsigned long long>(b.c) &&
         std::bit_cast<unsigned long long>(a.s) == std::bit_cast<unsigned long long>(b.s);
}


}  // namespace

void ExactRayTargets::add_box(double cx, double cy, double z0, double sx, double sy, double sz,
                              double yaw) {
  Box b;
  b.cx = cx;
  b.cy = cy;
  b.c = std::cos(yaw);
  b.s = std::sin(yaw);
  b.hx = 0.5 * sx;
  b.hy = 0.5 * sy;
  b.hx_grown = b.hx * (1.0 + kBulletEdgeTolerance);
  b.hy_grown = b.hy * (1.0 + kBulletEdgeTolerance);
  b.cz = z0 + 0.5 * sz;
  b.hz_grown = 0.5 * sz * (1.0 + kBulletEdgeTolerance);
  // Boxes of one rotation stay together (a box joins the last of its rotation; the first of a
  // rotation goes to the front), so that a fan forms its rays' frame once per rotation. The
  // order of the boxes changes no answer: the nearest crossing is a minimum.
  auto last_same = std::find_if(boxes_.rbegin(), boxes_.rend(),
                                [&](const Box& other) { return same_rotation(other, b); });
  boxes_.insert(last_same.base(), b);
}

double ExactRayTargets::ray_fraction(Vec2 from, Vec2 to, double z) const {
  const double dx = to.x - from.x, dy = to.y - from.y;
  if (too_short(dx, dy)) return 1.0;
  double best = 1.0;
  for (const Box& b : boxes_)
    if (spans_height(b, z)) best = box_fraction(b, start_in_box(b, from), dx, dy, best);
  return best;
}

void ExactRayTargets::fan_fractions(Vec2 from, std::span<const Vec2> to, double z,
                                    std::span<double> fractions_out) const {
  const std::size_t n = std::min(to.size(), fractions_out.size());
  // Chunks of a fixed size keep the displacements on the stack, one array per coordinate. An
  // odd chunk gets a zero displacement as its last lane, so that the rays go in pairs (the
  // tests fail for it without a trap: IEEE infinities and NaNs).
  constexpr std::size_t kChunk = FanInFrame::kLanes;
  double dx[kChunk], dy[kChunk], best[kChunk];
  FanInFrame frame;
  for (std::size_t first = 0; first < n; first += kChunk) {
    const std::size_t m = std::min(kChunk, n - first), lanes = (m + 1) & ~std::size_t{1};
    for (std::size_t i = 0; i < lanes; ++i) {
      dx[i] = i < m ? to[first + i].x - from.x : 0.0;
      dy[i] = i < m ? to[first + i].y - from.y : 0.0;
      best[i] = 1.0;
    }
    const FanWedge wedge = fan_wedge(dx, dy, m);
    const Box* framed = nullptr;  // the box whose rotation `frame` holds
    for (const Box& b : boxes_) {
      if (!spans_height(b, z) || outside_wedge(wedge, b, from)) continue;
      if (framed == nullptr || !same_rotation(*framed, b)) fan_in_frame(b.c, b.s, dx, dy, lanes, frame);
      framed = &b;
      fan_box_fractions(b, start_in_box(b, from), frame, best, lanes);
    }
    for (std::size_t i = 0; i < m; ++i)
      fractions_out[first + i] = too_short(dx[i], dy[i]) ? 1.0 : best[i];
  }
}

}  // namespace aif::world_detail
