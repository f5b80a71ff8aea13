#include "solver/geometry/pose.hpp"

namespace ssfsrvm::geometry {

Eigen::Matrix3d FloatingPosition::rotation() const {
  return (Eigen::AngleAxisd(trim, Vec3::UnitY()) * Eigen::AngleAxisd(heel, Vec3::UnitX())).toRotationMatrix();
}

Vec3 FloatingPosition::toEarth(const Vec3& p) const {
  const Vec3 c(x_ref, 0.0, draft);
  return rotation() * (p - c) + Vec3(x_ref, 0.0, 0.0);
}

Vec3 FloatingPosition::toHull(const Vec3& pe) const {
  const Vec3 c(x_ref, 0.0, draft);
  return rotation().transpose() * (pe - Vec3(x_ref, 0.0, 0.0)) + c;
}

TriMesh toEarth(const TriMesh& mesh, const FloatingPosition& pos) {
  TriMesh out = mesh;
  const Eigen::Matrix3d r = pos.rotation();
  const Vec3 c(pos.x_ref, 0.0, pos.draft), shift(pos.x_ref, 0.0, 0.0);
  for (auto& v : out.vertices) v = r * (v - c) + shift;
  return out;
}

}  // namespace ssfsrvm::geometry
