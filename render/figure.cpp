#include "render/figure.hpp"

#include "render/detail/math.hpp"

#include <algorithm>
#include <cmath>

namespace ssfsrvm::render {

void Bounds3::expand(const Vec3f& p) {
  if (!valid) {
    min = max = p;
    valid = true;
    return;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    min[i] = std::min(min[i], p[i]);
    max[i] = std::max(max[i], p[i]);
  }
}

Bounds3 figureBounds(const HullFigure& figure) {
  Bounds3 b;
  auto addPoints = [&b](const std::vector<float>& xyz) {
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) b.expand({xyz[i], xyz[i + 1], xyz[i + 2]});
  };
  for (const TriangleMesh& m : figure.meshes) addPoints(m.xyz);
  for (const Polyline3& l : figure.lines) addPoints(l.xyz);
  for (const StationPlane& s : figure.stations) {
    b.expand({s.x, s.y_min, s.z_min});
    b.expand({s.x, s.y_max, s.z_max});
  }
  for (const Label3& l : figure.labels) b.expand(l.position);
  return b;
}

OrbitCamera fitCamera(const OrbitCamera& camera, const Bounds3& bounds, float aspect, float margin) {
  OrbitCamera c = camera;
  if (!bounds.valid) return c;
  for (std::size_t i = 0; i < 3; ++i) c.target[i] = 0.5f * (bounds.min[i] + bounds.max[i]);
  c.distance = 1.f;
  const detail::CameraFrame f = detail::cameraFrame(c);  // only the directions are used
  const float ty = std::tan(detail::radians(c.fov_y_deg) * 0.5f) * margin;
  const float tx = ty * std::max(aspect, 1e-3f);
  float d = 0.f;
  for (int k = 0; k < 8; ++k) {
    const Vec3f corner{(k & 1) ? bounds.max[0] : bounds.min[0], (k & 2) ? bounds.max[1] : bounds.min[1],
                       (k & 4) ? bounds.max[2] : bounds.min[2]};
    const Vec3f p = detail::sub(corner, c.target);
    // The corner's depth in front of the eye is d - dot(p, forward); it must satisfy
    // |x| <= tx * depth and |y| <= ty * depth.
    const float ahead = detail::dot(p, f.forward);
    d = std::max(d, std::abs(detail::dot(p, f.right)) / tx + ahead);
    d = std::max(d, std::abs(detail::dot(p, f.up)) / ty + ahead);
  }
  const float extent = detail::length(detail::sub(bounds.max, bounds.min));
  c.distance = std::max(d, 0.05f * extent + 1e-3f);
  return c;
}

}  // namespace ssfsrvm::render
