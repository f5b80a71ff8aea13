#pragma once
// Triangle meshes of hulls in the hull frame (see solver/common/conventions.hpp).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

namespace ssfsrvm::geometry {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Triangle = std::array<std::uint32_t, 3>;

struct Box3 {
  Vec3 lo{Vec3::Constant(std::numeric_limits<double>::infinity())};
  Vec3 hi{Vec3::Constant(-std::numeric_limits<double>::infinity())};
  void extend(const Vec3& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  Vec3 size() const { return hi - lo; }
  double diagonal() const { return size().norm(); }
};

struct TriMesh {
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
  std::string name;  // file name or generator, for messages

  Box3 bounds() const;
  Vec3 corner(std::size_t tri, int k) const { return vertices[triangles[tri][k]]; }
  double area() const;
};

// Key of an undirected edge: its two vertex indices, the smaller in the high half.
inline std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}
inline std::array<std::uint32_t, 2> edgeVertices(std::uint64_t key) {
  return {static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key & 0xffffffffu)};
}
// How many triangles use each edge (1: open there, 2: manifold, more: non-manifold).
std::unordered_map<std::uint64_t, int> edgeUse(const TriMesh& mesh);
// The edges used by one triangle only.
std::vector<std::array<std::uint32_t, 2>> openEdges(const TriMesh& mesh);

// Appends b to a (vertex indices of b shifted).
void append(TriMesh& a, const TriMesh& b);

// Merges vertices closer than `tolerance` and drops triangles that collapse.
// Returns the number of vertices removed.
std::size_t weldVertices(TriMesh& mesh, double tolerance);

// Makes the orientation of each connected component consistent across its manifold edges,
// then turns every component outward (positive enclosed volume, measured with the missing lid
// of an open deck closed at the component's top). Returns the number of triangles flipped.
std::size_t orientOutward(TriMesh& mesh);

// Signed volume enclosed by the mesh by the divergence theorem; for a closed, outward mesh
// this is its volume.
double signedVolume(const TriMesh& mesh);

// Mirrors a half hull about y = 0 and welds the centre-plane seam.
void mirrorAboutCentrePlane(TriMesh& mesh, double seam_tolerance);

}  // namespace ssfsrvm::geometry
