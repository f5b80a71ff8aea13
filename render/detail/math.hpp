#pragma once
// Small column-major 4x4 float matrices for the 3-D view (internal to render/).

#include "render/figure.hpp"

#include <array>
#include <cmath>

namespace ssfsrvm::render::detail {

constexpr float kPi = 3.14159265358979323846f;
inline float radians(float deg) { return deg * kPi / 180.f; }

inline Vec3f add(const Vec3f& a, const Vec3f& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3f sub(const Vec3f& a, const Vec3f& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3f scale(const Vec3f& a, float s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline float dot(const Vec3f& a, const Vec3f& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3f cross(const Vec3f& a, const Vec3f& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline float length(const Vec3f& a) { return std::sqrt(dot(a, a)); }
inline Vec3f normalize(const Vec3f& a) {
  const float l = length(a);
  return l > 0.f ? scale(a, 1.f / l) : Vec3f{0.f, 0.f, 0.f};
}

/// Column-major: m[col * 4 + row].
struct Mat4 {
  std::array<float, 16> m{};
  static Mat4 identity() {
    Mat4 r;
    r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1.f;
    return r;
  }
  float& operator()(int row, int col) { return m[static_cast<std::size_t>(col * 4 + row)]; }
  float operator()(int row, int col) const { return m[static_cast<std::size_t>(col * 4 + row)]; }
};

inline Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int c = 0; c < 4; ++c)
    for (int rr = 0; rr < 4; ++rr) {
      float s = 0.f;
      for (int k = 0; k < 4; ++k) s += a(rr, k) * b(k, c);
      r(rr, c) = s;
    }
  return r;
}

inline std::array<float, 4> transform(const Mat4& a, const Vec3f& p, float w = 1.f) {
  std::array<float, 4> r{};
  for (int rr = 0; rr < 4; ++rr)
    r[static_cast<std::size_t>(rr)] = a(rr, 0) * p[0] + a(rr, 1) * p[1] + a(rr, 2) * p[2] + a(rr, 3) * w;
  return r;
}

/// Camera basis: right, up and forward (from the eye toward the target), all unit vectors.
struct CameraFrame {
  Vec3f eye, right, up, forward;
};

inline CameraFrame cameraFrame(const OrbitCamera& c) {
  const float az = radians(c.azimuth_deg);
  const float el = radians(c.elevation_deg);
  const Vec3f dir{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  CameraFrame f{};
  f.eye = add(c.target, scale(dir, c.distance));
  f.forward = scale(dir, -1.f);
  Vec3f r = cross(f.forward, Vec3f{0.f, 0.f, 1.f});
  if (length(r) < 1e-6f) r = Vec3f{0.f, -1.f, 0.f};  // looking straight up or down
  f.right = normalize(r);
  f.up = cross(f.right, f.forward);
  return f;
}

inline Mat4 viewMatrix(const CameraFrame& f) {
  Mat4 v = Mat4::identity();
  for (int i = 0; i < 3; ++i) {
    const auto c = static_cast<std::size_t>(i);
    v(0, i) = f.right[c];
    v(1, i) = f.up[c];
    v(2, i) = -f.forward[c];
  }
  v(0, 3) = -dot(f.right, f.eye);
  v(1, 3) = -dot(f.up, f.eye);
  v(2, 3) = dot(f.forward, f.eye);
  return v;
}

inline Mat4 perspective(float fovYDeg, float aspect, float zNear, float zFar) {
  const float t = 1.f / std::tan(radians(fovYDeg) * 0.5f);
  Mat4 p;
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (zFar + zNear) / (zNear - zFar);
  p(2, 3) = 2.f * zFar * zNear / (zNear - zFar);
  p(3, 2) = -1.f;
  return p;
}

}  // namespace ssfsrvm::render::detail
