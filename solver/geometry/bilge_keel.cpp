#include "solver/geometry/bilge_keel.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "solver/common/error.hpp"

namespace ssfsrvm::geometry {

namespace {

std::vector<double> arcLengths(const std::vector<Vec2>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  return s;
}

Vec2 pointAt(const std::vector<Vec2>& p, const std::vector<double>& s, double at) {
  if (at <= s.front()) return p.front();
  if (at >= s.back()) return p.back();
  const auto it = std::upper_bound(s.begin(), s.end(), at);
  const std::size_t i = static_cast<std::size_t>(it - s.begin()) - 1;
  const double f = (at - s[i]) / std::max(s[i + 1] - s[i], 1e-300);
  return p[i] + f * (p[i + 1] - p[i]);
}

// Unit tangent averaged over a window of arc length around `at` (chord of the window).
Vec2 tangentAt(const std::vector<Vec2>& p, const std::vector<double>& s, double at, double half_window) {
  Vec2 t = pointAt(p, s, at + half_window) - pointAt(p, s, at - half_window);
  if (t.norm() == 0) t = p.back() - p.front();
  return t.normalized();
}

}  // namespace

Contour portHalfWetted(const std::vector<Contour>& loops, double z_surface) {
  // The main loop is the one with the largest immersed area.
  const Contour* best = nullptr;
  double best_area = 0;
  for (const auto& l : loops) {
    const double a = areaBelow(l, z_surface);
    if (a > best_area) { best_area = a; best = &l; }
  }
  Contour half;
  half.closed = false;
  if (!best) return half;
  for (const auto& chain : wettedChains(*best, z_surface)) {
    const auto& p = chain.points;
    if (p.size() < 2 || p.front().x() > 0 || p.back().x() < 0) continue;  // must cross the centre plane
    // Walk starboard -> port; start where the chain crosses y = 0 for the last time.
    std::size_t i0 = 0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
      if (p[i].x() <= 0 && p[i + 1].x() > 0) i0 = i;
    const double f = -p[i0].x() / (p[i0 + 1].x() - p[i0].x());
    half.points.push_back(p[i0] + f * (p[i0 + 1] - p[i0]));
    half.points.insert(half.points.end(), p.begin() + static_cast<std::ptrdiff_t>(i0) + 1, p.end());
    return half;
  }
  return half;
}

double bilgeTurnGirthFraction(const Contour& port_half) {
  const auto& p = port_half.points;
  if (p.size() < 3) return 0.5;
  const auto s = arcLengths(p);
  const double girth = s.back();
  // Turning of the tangent over a window a tenth of the girth wide, sampled finely; faceting
  // noise averages out and the peak sits at the middle of the bilge radius.
  const double w = 0.05 * girth;
  const int n = 400;
  std::vector<double> turn(n + 1, -1.0);
  int arg = -1;
  for (int k = 1; k < n; ++k) {
    const double at = girth * k / n;
    if (at - w < 0 || at + w > girth) continue;
    const Vec2 t0 = tangentAt(p, s, at - w, 0.25 * w), t1 = tangentAt(p, s, at + w, 0.25 * w);
    turn[k] = std::abs(std::atan2(t0.x() * t1.y() - t0.y() * t1.x(), t0.dot(t1)));
    if (arg < 0 || turn[k] > turn[arg]) arg = k;
  }
  if (arg < 0) return 0.5;
  // A circular bilge turns evenly: take the middle of the plateau around the peak.
  int lo = arg, hi = arg;
  while (lo > 1 && turn[lo - 1] >= 0.98 * turn[arg]) --lo;
  while (hi < n - 1 && turn[hi + 1] >= 0.98 * turn[arg]) ++hi;
  const double best_f = 0.5 * (lo + hi) / n;
  return best_f;
}

BilgeKeel layBilgeKeel(const TriMesh& hull, const BilgeKeelSpec& spec) {
  if (!(spec.span > 0)) throw InputError("bilge_keel.span", fmt::format("must be positive, got {} m", spec.span));
  if (!(spec.thickness > 0))
    throw InputError("bilge_keel.thickness", fmt::format("must be positive, got {} m", spec.thickness));
  if (!(spec.x_end > spec.x_start))
    throw InputError("bilge_keel", fmt::format("x_end ({} m) must lie ahead of x_start ({} m)", spec.x_end,
                                               spec.x_start));
  if (spec.girth_fraction && !(*spec.girth_fraction > 0 && *spec.girth_fraction < 1))
    throw InputError("bilge_keel.girth", fmt::format("must lie in (0, 1), got {}", *spec.girth_fraction));
  if (spec.samples < 2) throw InputError("bilge_keel.samples", "need at least 2");

  FloatingPosition upright;
  upright.draft = spec.design_draft;
  const TriMesh earth = toEarth(hull, upright);
  BilgeKeel keel;
  keel.spec = spec;
  std::vector<Contour> halves;
  std::vector<double> xs;
  for (int k = 0; k < spec.samples; ++k) {
    const double x = spec.x_start + (spec.x_end - spec.x_start) * k / (spec.samples - 1);
    Contour half = portHalfWetted(sliceMesh(earth, x), 0.0);
    if (half.points.size() < 3)
      throw InputError("bilge_keel", fmt::format("the hull has no wetted section at x = {:.4g} m, inside the keel's "
                                                 "extent {:.4g} .. {:.4g} m",
                                                 x, spec.x_start, spec.x_end));
    keel.girth_fraction.push_back(spec.girth_fraction ? *spec.girth_fraction : bilgeTurnGirthFraction(half));
    halves.push_back(std::move(half));
    xs.push_back(x);
  }
  if (!spec.girth_fraction) {
    // A keel is a fair line: smooth the girth position along the length (moving average).
    std::vector<double> g = keel.girth_fraction;
    const int r = std::max(1, spec.samples / 8);
    for (int k = 0; k < spec.samples; ++k) {
      double sum = 0;
      int cnt = 0;
      for (int j = std::max(0, k - r); j <= std::min(spec.samples - 1, k + r); ++j) { sum += keel.girth_fraction[j]; ++cnt; }
      g[k] = sum / cnt;
    }
    keel.girth_fraction = g;
  }
  for (int k = 0; k < spec.samples; ++k) {
    const auto& p = halves[k].points;
    const auto s = arcLengths(p);
    const double at = keel.girth_fraction[k] * s.back();
    const Vec2 r = pointAt(p, s, at);
    const Vec2 t = tangentAt(p, s, at, std::max(0.5 * spec.span, 0.01 * s.back()));
    const Vec2 out(t.y(), -t.x());  // the half runs keel -> waterline counter-clockwise: fluid on the right
    keel.root.push_back(upright.toHull(Vec3(xs[k], r.x(), r.y())));
    keel.direction.push_back(Vec3(0, out.x(), out.y()).normalized());
  }
  return keel;
}

TriMesh bilgeKeelMesh(const BilgeKeel& keel) {
  TriMesh m;
  m.name = "bilge keel";
  for (double side : {1.0, -1.0}) {
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    for (std::size_t k = 0; k < keel.root.size(); ++k) {
      Vec3 r = keel.root[k], d = keel.direction[k];
      r.y() *= side;
      d.y() *= side;
      m.vertices.push_back(r);
      m.vertices.push_back(r + keel.spec.span * d);
    }
    for (std::uint32_t k = 0; k + 1 < keel.root.size(); ++k) {
      const std::uint32_t a = base + 2 * k, b = a + 1, c = a + 2, e = a + 3;
      m.triangles.push_back({a, c, b});
      m.triangles.push_back({b, c, e});
    }
  }
  return m;
}

namespace {

// Root point and direction of the keel where it crosses the earth plane x_e = x, if it does.
bool keelCrossing(const BilgeKeel& keel, double side, const FloatingPosition& pos, double x, Vec2& root) {
  std::vector<Vec3> e(keel.root.size());
  for (std::size_t k = 0; k < e.size(); ++k) {
    Vec3 r = keel.root[k];
    r.y() *= side;
    e[k] = pos.toEarth(r);
  }
  for (std::size_t k = 0; k + 1 < e.size(); ++k) {
    const double a = e[k].x(), b = e[k + 1].x();
    if ((x - a) * (x - b) > 0 || a == b) continue;
    const double f = (x - a) / (b - a);
    const Vec3 p = e[k] + f * (e[k + 1] - e[k]);
    root = Vec2(p.y(), p.z());
    return true;
  }
  return false;
}

// Inserts a plate of the given span and thickness into a contour at its point nearest to `root`,
// normal to the contour there and pointing into the fluid. Closed loops run counter-clockwise and
// open chains starboard -> bottom -> port, so in both the fluid lies to the right.
void insertPlate(Contour& loop, const Vec2& root, double span, double thickness) {
  std::vector<Vec2> q = loop.points;
  if (loop.closed) {
    // Start the loop far from the root so that the root lies inside the polyline.
    std::size_t far = 0;
    for (std::size_t i = 0; i < q.size(); ++i)
      if ((q[i] - root).squaredNorm() > (q[far] - root).squaredNorm()) far = i;
    std::rotate(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(far), q.end());
    q.push_back(q.front());
  }
  const auto s = arcLengths(q);
  double best = INFINITY, s_root = 0;
  for (std::size_t i = 0; i + 1 < q.size(); ++i) {
    const Vec2 ab = q[i + 1] - q[i];
    const double f = std::clamp((root - q[i]).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    const double d = (q[i] + f * ab - root).squaredNorm();
    if (d < best) { best = d; s_root = s[i] + f * (s[i + 1] - s[i]); }
  }
  const double half = 0.5 * thickness;
  const double w = std::max(span, 2 * thickness);
  const Vec2 t = (pointAt(q, s, s_root + w) - pointAt(q, s, s_root - w)).normalized();
  const Vec2 out(t.y(), -t.x());
  const Vec2 before = pointAt(q, s, s_root - half), after = pointAt(q, s, s_root + half);
  std::vector<Vec2> r;
  r.reserve(q.size() + 4);
  std::size_t i = 0;
  for (; i < q.size() && s[i] < s_root - half; ++i) r.push_back(q[i]);
  r.push_back(before);
  r.push_back(before + span * out);
  r.push_back(after + span * out);
  r.push_back(after);
  for (; i < q.size(); ++i)
    if (s[i] > s_root + half) r.push_back(q[i]);
  if (loop.closed) r.pop_back();  // the repeated first point
  loop.points = std::move(r);
}

}  // namespace

void addBilgeKeels(Station& station, const std::vector<BilgeKeel>& keels, const FloatingPosition& pos) {
  for (const auto& keel : keels)
    for (double side : {1.0, -1.0}) {
      Vec2 root;
      if (!keelCrossing(keel, side, pos, station.x, root)) continue;
      // The keel belongs to the loop that passes nearest to its root.
      Contour* target = nullptr;
      double best = INFINITY;
      for (auto& loop : station.loops) {
        for (const auto& q : loop.points) {
          const double d = (q - root).squaredNorm();
          if (d < best) { best = d; target = &loop; }
        }
      }
      if (target) insertPlate(*target, root, keel.spec.span, keel.spec.thickness);
    }
}

}  // namespace ssfsrvm::geometry
