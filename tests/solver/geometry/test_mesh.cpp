// Mesh utilities: welding, orientation, mirroring, topology checks.
#include <gtest/gtest.h>

#include "solver/common/error.hpp"
#include "solver/geometry/mesh.hpp"
#include "solver/geometry/mesh_check.hpp"
#include "solver/geometry/shapes.hpp"

using namespace ssfsrvm::geometry;

namespace {
TriMesh unitCube() {
  TriMesh m;
  m.name = "cube";
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  // Outward faces of the unit cube, two triangles each.
  const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& q : f) {
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  return m;
}
}  // namespace

TEST(Mesh, CubeVolumeAndClosedTopology) {
  const TriMesh m = unitCube();
  EXPECT_NEAR(signedVolume(m), 1.0, 1e-14);
  const MeshReport r = checkMesh(m);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Mesh, OrientOutwardRepairsFlippedTriangles) {
  TriMesh m = unitCube();
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  std::swap(m.triangles[7][1], m.triangles[7][2]);
  for (auto& t : m.triangles) std::swap(t[0], t[1]);  // and everything inside out
  orientOutward(m);
  EXPECT_NEAR(signedVolume(m), 1.0, 1e-14);
}

TEST(Mesh, OrientOutwardHandlesAnOpenDeck) {
  TriMesh m = unitCube();
  m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4);  // remove the top face (z = 1)
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  orientOutward(m);
  // Bottom face normal must point down.
  const Vec3 n = (m.corner(0, 1) - m.corner(0, 0)).cross(m.corner(0, 2) - m.corner(0, 0));
  EXPECT_LT(n.z(), 0);
  EXPECT_EQ(checkMesh(m).boundary_edges, 4u);
}

TEST(Mesh, WeldMergesDuplicatesAndDropsCollapsedTriangles) {
  TriMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 1e-12}, {1, 1, 0}};
  m.triangles = {{0, 1, 2}, {3, 4, 2}, {1, 3, 2}};
  EXPECT_EQ(weldVertices(m, 1e-9), 1u);
  EXPECT_EQ(m.vertices.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 2u);  // {1,3,2} collapsed
}

TEST(Mesh, MirrorClosesAHalfHullAtTheCentrePlane) {
  // Half box: y in [0, 1] without the face at y = 0.
  TriMesh m = unitCube();
  std::erase_if(m.triangles, [&](const Triangle& t) {
    return m.vertices[t[0]].y() == 0 && m.vertices[t[1]].y() == 0 && m.vertices[t[2]].y() == 0;
  });
  EXPECT_EQ(checkMesh(m).boundary_edges, 4u);
  mirrorAboutCentrePlane(m, 1e-9);
  const MeshReport r = checkMesh(m);
  // The two halves share the seam; faces in the seam plane remain only as edges.
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_NEAR(signedVolume(m), 2.0, 1e-13);
}

TEST(Mesh, CheckRejectsEmptyAndNonFiniteMeshes) {
  TriMesh empty;
  empty.name = "empty.stl";
  EXPECT_THROW(checkMesh(empty), ssfsrvm::InputError);
  TriMesh m = unitCube();
  m.vertices[5].x() = std::numeric_limits<double>::quiet_NaN();
  try {
    checkMesh(m);
    FAIL() << "NaN vertex accepted";
  } catch (const ssfsrvm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cube"), std::string::npos) << e.what();
  }
}

TEST(Mesh, GeneratedShapesAreClosedAndManifold) {
  for (const TriMesh& m : {boxHull(2, 1, 0.5), cylinderHull(3, 0.5, 0.5, 64), wigleyHull(4, 0.4, 0.25, 0.4, 41, 15)}) {
    const MeshReport r = checkMesh(m);
    EXPECT_EQ(r.boundary_edges, 0u) << m.name;
    EXPECT_EQ(r.non_manifold_edges, 0u) << m.name;
    EXPECT_EQ(r.components, 1u) << m.name;
    EXPECT_GT(signedVolume(m), 0) << m.name;
  }
}
