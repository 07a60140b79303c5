// The few 3D types the renderer needs: float vectors and column-major 4x4 matrices (OpenGL's
// layout), with the usual look-at, perspective and orthographic constructions. World frame is
// the room's: x, y on the floor, z up, metres.
#pragma once

#include <array>
#include <cmath>

namespace aif::render {

struct Vec3f {
  float x = 0.0f, y = 0.0f, z = 0.0f;
};

inline Vec3f operator+(Vec3f a, Vec3f b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3f operator-(Vec3f a, Vec3f b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3f operator*(Vec3f a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline float dot(Vec3f a, Vec3f b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3f cross(Vec3f a, Vec3f b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float length(Vec3f a) { return std::sqrt(dot(a, a)); }
inline Vec3f normalize(Vec3f a) {
  const float l = length(a);
  return l > 0.0f ? a * (1.0f / l) : a;
}
inline Vec3f lerp(Vec3f a, Vec3f b, float t) { return a + (b - a) * t; }

struct Rgba {
  float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;
};

// Column-major: m[col * 4 + row].
struct Mat4 {
  std::array<float, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

  float& at(int row, int col) { return m[static_cast<size_t>(col * 4 + row)]; }
  float at(int row, int col) const { return m[static_cast<size_t>(col * 4 + row)]; }
  const float* data() const { return m.data(); }

  static Mat4 identity() { return {}; }
  static Mat4 translation(Vec3f t) {
    Mat4 r;
    r.at(0, 3) = t.x;
    r.at(1, 3) = t.y;
    r.at(2, 3) = t.z;
    return r;
  }
  static Mat4 scale(Vec3f s) {
    Mat4 r;
    r.at(0, 0) = s.x;
    r.at(1, 1) = s.y;
    r.at(2, 2) = s.z;
    return r;
  }
  static Mat4 rotation_z(float a) {
    Mat4 r;
    const float c = std::cos(a), s = std::sin(a);
    r.at(0, 0) = c;
    r.at(0, 1) = -s;
    r.at(1, 0) = s;
    r.at(1, 1) = c;
    return r;
  }
  static Mat4 rotation_x(float a) {
    Mat4 r;
    const float c = std::cos(a), s = std::sin(a);
    r.at(1, 1) = c;
    r.at(1, 2) = -s;
    r.at(2, 1) = s;
    r.at(2, 2) = c;
    return r;
  }
  // Right-handed view matrix looking from `eye` at `target`.
  static Mat4 look_at(Vec3f eye, Vec3f target, Vec3f up) {
    const Vec3f f = normalize(target - eye);
    const Vec3f s = normalize(cross(f, up));
    const Vec3f u = cross(s, f);
    Mat4 r;
    r.at(0, 0) = s.x, r.at(0, 1) = s.y, r.at(0, 2) = s.z;
    r.at(1, 0) = u.x, r.at(1, 1) = u.y, r.at(1, 2) = u.z;
    r.at(2, 0) = -f.x, r.at(2, 1) = -f.y, r.at(2, 2) = -f.z;
    r.at(0, 3) = -dot(s, eye);
    r.at(1, 3) = -dot(u, eye);
    r.at(2, 3) = dot(f, eye);
    return r;
  }
  // OpenGL clip space (z in [-w, w]); fovy in radians.
  static Mat4 perspective(float fovy, float aspect, float znear, float zfar) {
    Mat4 r;
    const float f = 1.0f / std::tan(0.5f * fovy);
    r.m.fill(0.0f);
    r.at(0, 0) = f / aspect;
    r.at(1, 1) = f;
    r.at(2, 2) = (zfar + znear) / (znear - zfar);
    r.at(2, 3) = 2.0f * zfar * znear / (znear - zfar);
    r.at(3, 2) = -1.0f;
    return r;
  }
  static Mat4 ortho(float l, float r_, float b, float t, float n, float f) {
    Mat4 r;
    r.at(0, 0) = 2.0f / (r_ - l);
    r.at(1, 1) = 2.0f / (t - b);
    r.at(2, 2) = -2.0f / (f - n);
    r.at(0, 3) = -(r_ + l) / (r_ - l);
    r.at(1, 3) = -(t + b) / (t - b);
    r.at(2, 3) = -(f + n) / (f - n);
    return r;
  }
};

inline Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      float s = 0.0f;
      for (int k = 0; k < 4; ++k) s += a.at(i, k) * b.at(k, j);
      r.at(i, j) = s;
    }
  return r;
}

// Homogeneous transform of a point; returns clip coordinates (x, y, z, w).
inline std::array<float, 4> transform(const Mat4& m, Vec3f p) {
  std::array<float, 4> r{};
  for (int i = 0; i < 4; ++i)
    r[static_cast<size_t>(i)] = m.at(i, 0) * p.x + m.at(i, 1) * p.y + m.at(i, 2) * p.z + m.at(i, 3);
  return r;
}

}  // namespace aif::render
