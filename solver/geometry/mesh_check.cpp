#include "solver/geometry/mesh_check.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numeric>

#include "solver/common/error.hpp"

namespace ssfsrvm::geometry {

namespace {

std::size_t find(std::vector<std::size_t>& parent, std::size_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}
}  // namespace

MeshReport checkMesh(const TriMesh& mesh) {
  MeshReport r;
  r.vertices = mesh.vertices.size();
  r.triangles = mesh.triangles.size();
  if (mesh.triangles.empty()) throw InputError(mesh.name, "the mesh has no triangles");
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!mesh.vertices[v].allFinite())
      throw InputError(mesh.name, fmt::format("vertex {} has a non-finite coordinate ({}, {}, {})", v,
                                              mesh.vertices[v].x(), mesh.vertices[v].y(), mesh.vertices[v].z()));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (auto i : mesh.triangles[t])
      if (i >= mesh.vertices.size())
        throw InputError(mesh.name, fmt::format("triangle {} refers to vertex {} of {}", t, i, mesh.vertices.size()));
  r.bounds = mesh.bounds();
  const double scale = r.bounds.diagonal();
  if (!(scale > 0)) throw InputError(mesh.name, "all vertices coincide: the mesh has no extent");

  std::vector<std::size_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tr = mesh.triangles[t];
    const double a2 = (mesh.corner(t, 1) - mesh.corner(t, 0)).cross(mesh.corner(t, 2) - mesh.corner(t, 0)).norm();
    if (a2 <= 1e-14 * scale * scale) ++r.degenerate_triangles;
    for (int k = 0; k < 3; ++k) {
      parent[find(parent, tr[k])] = find(parent, tr[(k + 1) % 3]);
    }
  }
  r.boundary_lowest_z = std::numeric_limits<double>::infinity();
  for (const auto& [key, uses] : edgeUse(mesh)) {
    if (uses == 1) {
      ++r.boundary_edges;
      const auto [a, b] = edgeVertices(key);
      r.boundary_lowest_z = std::min({r.boundary_lowest_z, mesh.vertices[a].z(), mesh.vertices[b].z()});
    } else if (uses > 2) {
      ++r.non_manifold_edges;
    }
  }
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const auto& tr : mesh.triangles)
    for (auto i : tr) used[i] = 1;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (used[v] && find(parent, v) == v) ++r.components;

  if (r.boundary_edges > 0)
    r.warnings.push_back(fmt::format(
        "{}: the mesh is open ({} boundary edges, lowest at z = {:.4g} m); hydrostatics are valid for "
        "waterlines below that height",
        mesh.name, r.boundary_edges, r.boundary_lowest_z));
  if (r.non_manifold_edges > 0)
    r.warnings.push_back(fmt::format("{}: {} non-manifold edges (used by more than two triangles)", mesh.name,
                                     r.non_manifold_edges));
  if (r.degenerate_triangles > 0)
    r.warnings.push_back(fmt::format("{}: {} degenerate (zero-area) triangles ignored", mesh.name,
                                     r.degenerate_triangles));
  return r;
}

std::size_t removeDegenerateTriangles(TriMesh& mesh) {
  const double scale = mesh.bounds().diagonal();
  const std::size_t before = mesh.triangles.size();
  std::erase_if(mesh.triangles, [&](const Triangle& tr) {
    const Vec3 a = mesh.vertices[tr[0]], b = mesh.vertices[tr[1]], c = mesh.vertices[tr[2]];
    return (b - a).cross(c - a).norm() <= 1e-14 * scale * scale;
  });
  return before - mesh.triangles.size();
}

}  // namespace ssfsrvm::geometry
