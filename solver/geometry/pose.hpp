#pragma once
// Floating position of a hull relative to the calm free surface (z_e = 0). The mapping is
// stated in solver/common/conventions.hpp.
#include <Eigen/Geometry>

#include "solver/geometry/mesh.hpp"

namespace ssfsrvm::geometry {

struct FloatingPosition {
  double draft = 0;  // m, height of the water surface above the baseline at x_ref on the centre plane
  double heel = 0;   // rad, positive: starboard down
  double trim = 0;   // rad, positive: bow down
  double x_ref = 0;  // m, hull-frame x of the point about which the hull heels and trims

  Eigen::Matrix3d rotation() const;  // R_y(trim) * R_x(heel)
  Vec3 toEarth(const Vec3& hull_point) const;
  Vec3 toHull(const Vec3& earth_point) const;
  Vec3 directionToEarth(const Vec3& hull_direction) const { return rotation() * hull_direction; }
};

// The mesh with every vertex mapped to the earth frame.
TriMesh toEarth(const TriMesh& mesh, const FloatingPosition& pos);

}  // namespace ssfsrvm::geometry
