#pragma once
// Topology and sanity checks of an imported hull mesh.
#include "solver/geometry/mesh.hpp"

namespace ssfsrvm::geometry {

struct MeshReport {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  std::size_t boundary_edges = 0;      // edges used by one triangle (open mesh)
  std::size_t non_manifold_edges = 0;  // edges used by more than two triangles
  std::size_t degenerate_triangles = 0;
  std::size_t components = 0;
  bool mirrored = false;
  std::size_t flipped_triangles = 0;
  Box3 bounds;
  double boundary_lowest_z = 0;  // lowest z of an open edge, the height up to which the hull is closed
  std::vector<std::string> warnings;
};

// Counts the edges and flags problems. Throws InputError (naming mesh.name and the element)
// for what cannot be used: no triangles, a vertex with a NaN or infinite coordinate.
MeshReport checkMesh(const TriMesh& mesh);

// Removes zero-area triangles (they carry no surface); returns how many.
std::size_t removeDegenerateTriangles(TriMesh& mesh);

}  // namespace ssfsrvm::geometry
