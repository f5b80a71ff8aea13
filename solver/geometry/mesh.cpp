#include "solver/geometry/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

namespace ssfsrvm::geometry {

Box3 TriMesh::bounds() const {
  Box3 box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

double TriMesh::area() const {
  double a = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    a += 0.5 * (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0)).norm();
  return a;
}

std::unordered_map<std::uint64_t, int> edgeUse(const TriMesh& mesh) {
  std::unordered_map<std::uint64_t, int> use;
  use.reserve(mesh.triangles.size() * 2);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++use[edgeKey(t[k], t[(k + 1) % 3])];
  return use;
}

std::vector<std::array<std::uint32_t, 2>> openEdges(const TriMesh& mesh) {
  std::vector<std::array<std::uint32_t, 2>> open;
  for (const auto& [key, n] : edgeUse(mesh))
    if (n == 1) open.push_back(edgeVertices(key));
  return open;
}

void append(TriMesh& a, const TriMesh& b) {
  const auto base = static_cast<std::uint32_t>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

namespace {

struct CellKey {
  std::int64_t i, j, k;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& c) const {
    // Unsigned arithmetic: the products wrap by definition (signed overflow would be undefined).
    const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v); };
    return static_cast<std::size_t>(u(c.i) * 73856093u ^ u(c.j) * 19349663u ^ u(c.k) * 83492791u);
  }
};


}  // namespace

std::size_t weldVertices(TriMesh& mesh, double tolerance) {
  if (mesh.vertices.empty()) return 0;
  // A cell no smaller than round-off of the coordinates keeps the integer keys in range.
  const double cell = std::max(tolerance, mesh.bounds().diagonal() * 1e-12 + 1e-300);
  std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> grid;
  std::vector<std::uint32_t> remap(mesh.vertices.size());
  std::vector<Vec3> kept;
  kept.reserve(mesh.vertices.size());
  const double tol2 = tolerance * tolerance;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3& p = mesh.vertices[v];
    const CellKey c{static_cast<std::int64_t>(std::floor(p.x() / cell)),
                    static_cast<std::int64_t>(std::floor(p.y() / cell)),
                    static_cast<std::int64_t>(std::floor(p.z() / cell))};
    std::int64_t found = -1;
    for (std::int64_t di = -1; di <= 1 && found < 0; ++di)
      for (std::int64_t dj = -1; dj <= 1 && found < 0; ++dj)
        for (std::int64_t dk = -1; dk <= 1 && found < 0; ++dk) {
          auto it = grid.find({c.i + di, c.j + dj, c.k + dk});
          if (it == grid.end()) continue;
          for (auto idx : it->second)
            if ((kept[idx] - p).squaredNorm() <= tol2) { found = idx; break; }
        }
    if (found < 0) {
      found = static_cast<std::int64_t>(kept.size());
      kept.push_back(p);
      grid[c].push_back(static_cast<std::uint32_t>(found));
    }
    remap[v] = static_cast<std::uint32_t>(found);
  }
  const std::size_t removed = mesh.vertices.size() - kept.size();
  mesh.vertices = std::move(kept);
  std::vector<Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (auto t : mesh.triangles) {
    for (auto& i : t) i = remap[i];
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) tris.push_back(t);
  }
  mesh.triangles = std::move(tris);
  return removed;
}

double signedVolume(const TriMesh& mesh) {
  double v6 = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    v6 += mesh.corner(t, 0).dot(mesh.corner(t, 1).cross(mesh.corner(t, 2)));
  return v6 / 6.0;
}

std::size_t orientOutward(TriMesh& mesh) {
  const std::size_t n = mesh.triangles.size();
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> edge_tris;
  edge_tris.reserve(n * 2);
  for (std::uint32_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k)
      edge_tris[edgeKey(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3])].push_back(t);

  // True when triangle t walks the edge a->b in its own order.
  auto walks = [&](std::uint32_t t, std::uint32_t a, std::uint32_t b) {
    const auto& tr = mesh.triangles[t];
    for (int k = 0; k < 3; ++k)
      if (tr[k] == a && tr[(k + 1) % 3] == b) return true;
    return false;
  };

  std::vector<int> component(n, -1);
  std::vector<char> flip(n, 0);
  int ncomp = 0;
  for (std::uint32_t seed = 0; seed < n; ++seed) {
    if (component[seed] >= 0) continue;
    std::queue<std::uint32_t> queue;
    component[seed] = ncomp;
    queue.push(seed);
    while (!queue.empty()) {
      const auto t = queue.front();
      queue.pop();
      for (int k = 0; k < 3; ++k) {
        std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
        if (flip[t]) std::swap(a, b);  // the direction t will have after its flip
        const auto& users = edge_tris[edgeKey(a, b)];
        if (users.size() != 2) continue;  // orientation does not propagate over open or non-manifold edges
        const auto u = users[0] == t ? users[1] : users[0];
        if (component[u] >= 0) continue;
        component[u] = ncomp;
        // A consistent neighbour walks the shared edge the other way.
        flip[u] = walks(u, a, b) ? 1 : 0;
        queue.push(u);
      }
    }
    ++ncomp;
  }
  for (std::size_t t = 0; t < n; ++t)
    if (flip[t]) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);

  // Sign of each component: volume with the surface closed by a lid at its top (z_top),
  // which is exact for closed components and right for hulls open at the deck.
  std::vector<double> ztop(ncomp, -std::numeric_limits<double>::infinity()), vol(ncomp, 0.0);
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) ztop[component[t]] = std::max(ztop[component[t]], mesh.corner(t, k).z());
  for (std::size_t t = 0; t < n; ++t) {
    const Vec3 a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    const double nz_area = 0.5 * (b - a).cross(c - a).z();
    const double zmean = (a.z() + b.z() + c.z()) / 3.0 - ztop[component[t]];
    vol[component[t]] += zmean * nz_area;
  }
  std::size_t flipped = 0;
  for (std::size_t t = 0; t < n; ++t) {
    const bool turn = vol[component[t]] < 0;
    if (turn) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
    if (turn != static_cast<bool>(flip[t])) ++flipped;
  }
  return flipped;
}

void mirrorAboutCentrePlane(TriMesh& mesh, double seam_tolerance) {
  // Snap the seam onto y = 0 first, so that the welded seam is exactly on the centre plane.
  for (auto& v : mesh.vertices)
    if (std::abs(v.y()) <= seam_tolerance) v.y() = 0.0;
  TriMesh other = mesh;
  for (auto& v : other.vertices) v.y() = -v.y();
  for (auto& t : other.triangles) std::swap(t[1], t[2]);
  append(mesh, other);
  weldVertices(mesh, seam_tolerance * 0.5);
}

}  // namespace ssfsrvm::geometry
