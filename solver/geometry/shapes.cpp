#include "solver/geometry/shapes.hpp"

#include <cmath>
#include <fmt/format.h>

#include "solver/common/error.hpp"

namespace ssfsrvm::geometry {

std::vector<double> cosineSpaced(double a, double b, int n) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = 0.5 * (a + b) - 0.5 * (b - a) * std::cos(M_PI * i / (n - 1));
  return x;
}

TriMesh hullFromSections(const std::vector<double>& xs, const HalfSection& section, const std::string& name) {
  TriMesh half;
  half.name = name;
  std::vector<std::vector<Vec2>> sec;
  for (double x : xs) sec.push_back(section(x));
  const std::size_t m = sec.front().size();
  for (const auto& s : sec)
    if (s.size() != m || m < 2) throw InputError(name, "every half section needs the same number (>= 2) of points");
  const double deck = sec.front().back().y();
  auto add = [&](const Vec3& p) {
    half.vertices.push_back(p);
    return static_cast<std::uint32_t>(half.vertices.size() - 1);
  };
  // Half surface, index (i, j) = i * m + j; faces seen from outside (+y side) run counter-clockwise.
  for (std::size_t i = 0; i < xs.size(); ++i)
    for (std::size_t j = 0; j < m; ++j) add(Vec3(xs[i], sec[i][j].x(), sec[i][j].y()));
  auto id = [&](std::size_t i, std::size_t j) { return static_cast<std::uint32_t>(i * m + j); };
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    for (std::size_t j = 0; j + 1 < m; ++j) {
      half.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      half.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  // Deck: strip from the deck edge to the centre plane.
  std::vector<std::uint32_t> deck_centre;
  for (std::size_t i = 0; i < xs.size(); ++i) deck_centre.push_back(add(Vec3(xs[i], 0.0, deck)));
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    half.triangles.push_back({id(i, m - 1), id(i + 1, m - 1), deck_centre[i + 1]});
    half.triangles.push_back({id(i, m - 1), deck_centre[i + 1], deck_centre[i]});
  }
  // End caps: a fan from the deck centre over the end section (the generated sections are convex,
  // so every section point sees it). Using every section point avoids T-junctions with the hull.
  for (int end = 0; end < 2; ++end) {
    const std::size_t i = end == 0 ? 0 : xs.size() - 1;
    double breadth = 0;
    for (const auto& p : sec[i]) breadth = std::max(breadth, p.x());
    if (breadth <= 0) continue;
    for (std::size_t j = 0; j + 1 < m; ++j) half.triangles.push_back({deck_centre[i], id(i, j), id(i, j + 1)});
  }
  const double diag = half.bounds().diagonal();
  weldVertices(half, 1e-12 * diag);
  // Drop zero-area triangles, and those lying in the centre plane (where a section has shrunk to
  // a line, e.g. at a stem): mirrored they would meet their own copy inside the hull.
  std::erase_if(half.triangles, [&](const Triangle& t) {
    const Vec3 a = half.vertices[t[0]], b = half.vertices[t[1]], cc = half.vertices[t[2]];
    const bool in_centre_plane = a.y() == 0 && b.y() == 0 && cc.y() == 0;
    return in_centre_plane || (b - a).cross(cc - a).norm() <= 1e-14 * diag * diag;
  });
  mirrorAboutCentrePlane(half, 1e-9 * diag);
  orientOutward(half);
  return half;
}

TriMesh boxHull(double length, double beam, double depth, int nx, int nz) {
  std::vector<double> xs(nx + 1);
  for (int i = 0; i <= nx; ++i) xs[i] = length * i / nx;
  return hullFromSections(
      xs,
      [&](double) {
        std::vector<Vec2> p;
        const int ny = nz / 2 + 1;
        for (int k = 0; k < ny; ++k) p.emplace_back(0.5 * beam * k / ny, 0.0);
        for (int k = 0; k <= nz; ++k) p.emplace_back(0.5 * beam, depth * k / nz);
        return p;
      },
      fmt::format("box {}x{}x{}", length, beam, depth));
}

TriMesh cylinderHull(double length, double radius, double z_axis, int facets, int nx) {
  std::vector<double> xs(nx + 1);
  for (int i = 0; i <= nx; ++i) xs[i] = length * i / nx;
  const int half = facets / 2;
  return hullFromSections(
      xs,
      [&](double) {
        std::vector<Vec2> p;
        for (int k = 0; k <= half; ++k) {
          const double th = M_PI * k / half;
          p.emplace_back(radius * std::sin(th), z_axis - radius * std::cos(th));
        }
        p.back().x() = 0.0;
        return p;
      },
      fmt::format("cylinder R={} L={}", radius, length));
}

TriMesh wigleyHull(double length, double beam, double draft, double depth, int nx, int nz) {
  const auto xs = cosineSpaced(0.0, length, nx);
  const int above = 6;
  return hullFromSections(
      xs,
      [&](double x) {
        const double xi = 2.0 * (x - 0.5 * length) / length;
        const double bx = 0.5 * beam * std::max(0.0, 1.0 - xi * xi);
        std::vector<Vec2> p;
        // Cosine spacing in z resolves the keel, where the section is sharpest.
        for (int k = 0; k < nz; ++k) {
          const double zeta = std::cos(0.5 * M_PI * k / (nz - 1));  // 1 at the keel -> 0 at the waterline
          p.emplace_back(bx * (1.0 - zeta * zeta), draft * (1.0 - zeta));
        }
        p.back() = Vec2(bx, draft);
        for (int k = 1; k <= above; ++k) p.emplace_back(bx, draft + (depth - draft) * k / above);
        return p;
      },
      fmt::format("Wigley L={} B={} T={}", length, beam, draft));
}

}  // namespace ssfsrvm::geometry
