#include "solver/geometry/slicing.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <unordered_map>

#include "solver/common/error.hpp"

namespace ssfsrvm::geometry {

double Contour::signedArea() const {
  double a = 0;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = points[i];
    const Vec2& q = points[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

double Contour::length() const {
  double l = 0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) l += (points[i + 1] - points[i]).norm();
  if (closed && points.size() > 1) l += (points.front() - points.back()).norm();
  return l;
}

namespace {

template <class TriangleRange>
std::vector<Contour> sliceTriangles(const TriMesh& mesh, const TriangleRange& triangles, double x_cut);

}  // namespace

std::vector<Contour> sliceMesh(const TriMesh& mesh, double x_cut) {
  struct All {
    std::size_t n;
    struct It {
      std::uint32_t i;
      std::uint32_t operator*() const { return i; }
      It& operator++() { ++i; return *this; }
      bool operator!=(const It& o) const { return i != o.i; }
    };
    It begin() const { return {0}; }
    It end() const { return {static_cast<std::uint32_t>(n)}; }
  };
  return sliceTriangles(mesh, All{mesh.triangles.size()}, x_cut);
}

MeshSlicer::MeshSlicer(const TriMesh& mesh) : mesh_(mesh) {
  const Box3 box = mesh.bounds();
  const std::size_t n = mesh.triangles.size();
  const std::size_t nbins = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(n))));
  x0_ = box.lo.x();
  bin_ = std::max(box.size().x(), 1e-300) / static_cast<double>(nbins);
  bins_.assign(nbins, {});
  auto binOf = [&](double x) {
    const double f = std::floor((x - x0_) / bin_);
    return static_cast<std::size_t>(std::clamp(f, 0.0, static_cast<double>(nbins - 1)));
  };
  for (std::uint32_t t = 0; t < n; ++t) {
    const auto& tr = mesh.triangles[t];
    const double lo = std::min({mesh.vertices[tr[0]].x(), mesh.vertices[tr[1]].x(), mesh.vertices[tr[2]].x()});
    const double hi = std::max({mesh.vertices[tr[0]].x(), mesh.vertices[tr[1]].x(), mesh.vertices[tr[2]].x()});
    for (std::size_t b = binOf(lo); b <= binOf(hi); ++b) bins_[b].push_back(t);
  }
}

std::vector<Contour> MeshSlicer::at(double x_cut) const {
  if (x_cut < x0_ || x_cut > x0_ + bin_ * static_cast<double>(bins_.size())) return {};
  const double f = std::floor((x_cut - x0_) / bin_);
  const auto b = static_cast<std::size_t>(std::clamp(f, 0.0, static_cast<double>(bins_.size() - 1)));
  return sliceTriangles(mesh_, bins_[b], x_cut);
}

namespace {

template <class TriangleRange>
std::vector<Contour> sliceTriangles(const TriMesh& mesh, const TriangleRange& triangles, double x_cut) {
  // A vertex exactly on the plane counts as ahead of it (symbolic perturbation), so every
  // crossing lies strictly inside an edge and the cut is a set of simple chains.
  auto ahead = [&](std::uint32_t v) { return mesh.vertices[v].x() >= x_cut; };
  std::unordered_map<std::uint64_t, Vec2> node_point;
  std::unordered_map<std::uint64_t, std::vector<std::uint64_t>> links;
  for (const std::uint32_t ti : triangles) {
    const auto& t = mesh.triangles[ti];
    std::uint64_t hit[2];
    int n = 0;
    for (int k = 0; k < 3 && n < 2; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (ahead(a) == ahead(b)) continue;
      const std::uint64_t key = edgeKey(a, b);
      if (!node_point.count(key)) {
        const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);  // same point from both triangles
        const Vec3& p = mesh.vertices[lo];
        const Vec3& q = mesh.vertices[hi];
        const double s = (x_cut - p.x()) / (q.x() - p.x());
        node_point.emplace(key, Vec2(p.y() + s * (q.y() - p.y()), p.z() + s * (q.z() - p.z())));
      }
      hit[n++] = key;
    }
    if (n == 2) {
      links[hit[0]].push_back(hit[1]);
      links[hit[1]].push_back(hit[0]);
    }
  }

  std::vector<Contour> out;
  std::unordered_map<std::uint64_t, char> visited;
  auto walk = [&](std::uint64_t start, bool closed_hint) {
    Contour c;
    std::uint64_t prev = start, cur = start;
    visited[cur] = 1;
    c.points.push_back(node_point[cur]);
    while (true) {
      std::uint64_t next = 0;
      bool found = false;
      for (auto nb : links[cur])
        if (!visited.count(nb)) { next = nb; found = true; break; }
      if (!found) {
        // Closed when we are back next to the start.
        const auto& l = links[cur];
        c.closed = closed_hint && std::find(l.begin(), l.end(), start) != l.end() && cur != start;
        break;
      }
      prev = cur;
      cur = next;
      visited[cur] = 1;
      c.points.push_back(node_point[cur]);
    }
    (void)prev;
    return c;
  };
  // Open chains first, from their ends (degree one), then the remaining closed loops.
  std::vector<std::uint64_t> keys;
  keys.reserve(links.size());
  for (const auto& kv : links) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end());  // deterministic order
  for (auto k : keys)
    if (links[k].size() == 1 && !visited.count(k)) out.push_back(walk(k, false));
  for (auto k : keys)
    if (!visited.count(k)) out.push_back(walk(k, true));

  for (auto& c : out) {
    if (c.points.size() < 2) continue;
    if (c.closed) {
      if (c.signedArea() < 0) std::reverse(c.points.begin(), c.points.end());
    } else if (c.points.front().x() > c.points.back().x()) {
      std::reverse(c.points.begin(), c.points.end());  // starboard (-y) end first
    }
  }
  std::erase_if(out, [](const Contour& c) { return c.points.size() < 3 && c.closed; });
  std::sort(out.begin(), out.end(),
            [](const Contour& a, const Contour& b) { return std::abs(a.signedArea()) > std::abs(b.signedArea()); });
  return out;
}

}  // namespace

double areaBelow(const Contour& loop, double z_surface) {
  // Clip the polygon by the half plane z <= z_surface and take the shoelace area.
  std::vector<Vec2> clipped;
  const std::size_t n = loop.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = loop.points[i];
    const Vec2& q = loop.points[(i + 1) % n];
    const bool pin = p.y() <= z_surface, qin = q.y() <= z_surface;
    if (pin) clipped.push_back(p);
    if (pin != qin) {
      const double s = (z_surface - p.y()) / (q.y() - p.y());
      clipped.emplace_back(p.x() + s * (q.x() - p.x()), z_surface);
    }
  }
  Contour c{clipped, true};
  return c.signedArea();
}

std::vector<Contour> wettedChains(const Contour& loop, double z_surface) {
  std::vector<Contour> chains;
  const std::size_t n = loop.points.size();
  if (n < 3) return chains;
  // Start the walk at a dry point so that every wet stretch is found whole.
  std::size_t start = n;
  for (std::size_t i = 0; i < n; ++i)
    if (loop.points[i].y() > z_surface) { start = i; break; }
  if (start == n) return chains;  // entirely under water: no waterline, a submerged body
  Contour cur;
  cur.closed = false;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& p = loop.points[(start + k) % n];
    const Vec2& q = loop.points[(start + k + 1) % n];
    const bool pin = p.y() <= z_surface, qin = q.y() <= z_surface;
    if (pin) cur.points.push_back(p);
    if (pin != qin) {
      const double s = (z_surface - p.y()) / (q.y() - p.y());
      cur.points.emplace_back(p.x() + s * (q.x() - p.x()), z_surface);
      if (pin) {  // leaving the water: the chain is complete
        chains.push_back(std::move(cur));
        cur = Contour{};
        cur.closed = false;
      }
    }
  }
  return chains;
}

StationLayout layStations(int count, double x_aft, double x_fwd, Spacing spacing) {
  if (count < 1) throw InputError("--stations", fmt::format("need at least one station, got {}", count));
  if (!(x_fwd > x_aft)) throw InputError("stations", fmt::format("empty range x = {} .. {}", x_aft, x_fwd));
  StationLayout s;
  std::vector<double> edge(count + 1);
  for (int k = 0; k <= count; ++k) {
    const double f = static_cast<double>(k) / count;
    edge[k] = spacing == Spacing::Uniform ? x_aft + f * (x_fwd - x_aft)
                                          : 0.5 * (x_aft + x_fwd) - 0.5 * (x_fwd - x_aft) * std::cos(M_PI * f);
  }
  for (int k = 0; k < count; ++k) {
    s.x.push_back(0.5 * (edge[k] + edge[k + 1]));
    s.width.push_back(edge[k + 1] - edge[k]);
  }
  return s;
}

double Station::areaBelowSurface() const {
  double a = 0;
  // An open chain (deck left open) is closed by a straight lid above the water, which adds nothing.
  for (const auto& l : loops) a += areaBelow(l, 0.0);
  return a;
}

std::vector<Station> sliceStations(const TriMesh& hull, const FloatingPosition& pos, const StationLayout& layout) {
  const TriMesh earth = toEarth(hull, pos);
  const MeshSlicer slicer(earth);
  std::vector<Station> out;
  for (std::size_t i = 0; i < layout.x.size(); ++i)
    out.push_back({layout.x[i], layout.width[i], slicer.at(layout.x[i])});
  return out;
}

}  // namespace ssfsrvm::geometry
