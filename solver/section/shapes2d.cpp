#include "solver/section/shapes2d.hpp"

#include <cmath>
#include <fmt/format.h>

#include "solver/common/error.hpp"

namespace ssfsrvm::section {

Contour circleSection(double radius, double z_centre, int points) {
  if (!(radius > 0)) throw InputError("--radius", fmt::format("must be positive, got {}", radius));
  Contour c;
  // Start at the top so that no point sits exactly on the waterline of a half-immersed circle
  // other than by the cut itself.
  for (int i = 0; i < points; ++i) {
    const double t = M_PI / 2 + 2 * M_PI * (i + 0.5) / points;
    c.points.emplace_back(radius * std::cos(t), z_centre + radius * std::sin(t));
  }
  return c;  // counter-clockwise
}

Contour rectangleSection(double beam, double draft, double r, double freeboard, int n_bilge) {
  if (!(beam > 0)) throw InputError("--beam", fmt::format("must be positive, got {}", beam));
  if (!(draft > 0)) throw InputError("--draft", fmt::format("must be positive, got {}", draft));
  if (!(r >= 0) || r > 0.5 * beam || r > draft)
    throw InputError("--bilge-radius", fmt::format("must lie in [0, min(B/2, T)], got {}", r));
  if (!(freeboard > 0)) throw InputError("--freeboard", fmt::format("must be positive, got {}", freeboard));
  const double h = 0.5 * beam;
  Contour c;
  // Counter-clockwise: starboard deck edge, down the starboard side, the keel, up the port side.
  c.points.emplace_back(-h, freeboard);
  if (r > 0) {
    for (int i = 0; i <= n_bilge; ++i) {  // starboard bilge: centre (-h + r, -T + r), angle pi .. 3pi/2
      const double t = M_PI + 0.5 * M_PI * i / n_bilge;
      c.points.emplace_back(-h + r + r * std::cos(t), -draft + r + r * std::sin(t));
    }
    for (int i = 0; i <= n_bilge; ++i) {  // port bilge: 3pi/2 .. 2pi
      const double t = 1.5 * M_PI + 0.5 * M_PI * i / n_bilge;
      c.points.emplace_back(h - r + r * std::cos(t), -draft + r + r * std::sin(t));
    }
  } else {
    c.points.emplace_back(-h, -draft);
    c.points.emplace_back(h, -draft);
  }
  c.points.emplace_back(h, freeboard);
  return c;
}

LewisCoefficients lewisFromBeamDraftArea(double beam, double draft, double sigma) {
  if (!(beam > 0) || !(draft > 0)) throw InputError("lewis", "beam and draft must be positive");
  // H = B / (2T); with C1 = (3 + 4 sigma / pi) + (1 - 4 sigma / pi) ((H - 1) / (H + 1))^2,
  // a3 = (-C1 + 3 + sqrt(9 - 2 C1)) / C1 and a1 = (1 + a3) (H - 1) / (H + 1).
  const double H = beam / (2 * draft);
  const double q = (H - 1) / (H + 1);
  const double c1 = (3 + 4 * sigma / M_PI) + (1 - 4 * sigma / M_PI) * q * q;
  if (9 - 2 * c1 < 0) throw InputError("--sigma", fmt::format("no Lewis form for sigma {} at B/2T {}", sigma, H));
  LewisCoefficients c;
  c.a3 = (-c1 + 3 + std::sqrt(9 - 2 * c1)) / c1;
  c.a1 = (1 + c.a3) * q;
  c.scale = 0.5 * beam / (1 + c.a1 + c.a3);
  // Beyond the valid range the map folds over (its derivative vanishes on the circle): the form
  // then intersects itself.
  try {
    checkSection(lewisSection(c, 0.5 * draft, 512), "lewis");
  } catch (const InputError&) {
    throw InputError("--sigma", fmt::format("no valid Lewis form for sigma {} at B/2T {} (a1 {:.3f}, a3 {:.3f})", sigma, H, c.a1, c.a3));
  }
  return c;
}

LewisCoefficients lewisFromBeam(double beam, double a1, double a3) {
  if (!(beam > 0)) throw InputError("--beam", fmt::format("must be positive, got {}", beam));
  if (!(1 + a1 + a3 > 0) || !(1 - a1 + a3 > 0)) throw InputError("--a1", "a1, a3 give no positive beam and draft");
  return {a1, a3, 0.5 * beam / (1 + a1 + a3)};
}

Contour lewisSection(const LewisCoefficients& k, double freeboard, int points) {
  Contour c;
  const double M = k.scale;
  const double half = M * (1 + k.a1 + k.a3);
  c.points.emplace_back(-half, freeboard);
  // theta from -pi/2 (starboard waterline) through 0 (keel) to pi/2 (port waterline).
  for (int i = 0; i <= points; ++i) {
    const double t = -0.5 * M_PI + M_PI * i / points;
    c.points.emplace_back(M * ((1 + k.a1) * std::sin(t) - k.a3 * std::sin(3 * t)),
                          -M * ((1 - k.a1) * std::cos(t) + k.a3 * std::cos(3 * t)));
  }
  c.points.emplace_back(half, freeboard);
  if (c.signedArea() <= 0) throw InputError("lewis", "the Lewis form is not a simple contour for these a1, a3");
  return c;
}

double lewisHeaveAddedMassInfinite(const LewisCoefficients& c, double rho) {
  return 0.5 * rho * M_PI * c.scale * c.scale * ((1 + c.a1) * (1 + c.a1) + 3 * c.a3 * c.a3);
}

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segmentsCross(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
  const double d1 = cross(p2 - p1, q1 - p1), d2 = cross(p2 - p1, q2 - p1);
  const double d3 = cross(q2 - q1, p1 - q1), d4 = cross(q2 - q1, p2 - q1);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

}  // namespace

void checkSection(const Contour& loop, const std::string& where) {
  const std::size_t n = loop.points.size();
  if (n < 3) throw InputError(where, "the section contour needs at least 3 points");
  for (const auto& p : loop.points)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) throw InputError(where, "the section has non-finite coordinates");
  // Self-intersection: every pair of non-adjacent edges (sections have at most a few thousand points;
  // a bounding-box reject keeps this cheap).
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = loop.points[i];
    const Vec2& b = loop.points[(i + 1) % n];
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      const Vec2& c = loop.points[j];
      const Vec2& d = loop.points[(j + 1) % n];
      if (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) || std::max(c.x(), d.x()) < std::min(a.x(), b.x()) ||
          std::max(a.y(), b.y()) < std::min(c.y(), d.y()) || std::max(c.y(), d.y()) < std::min(a.y(), b.y()))
        continue;
      if (segmentsCross(a, b, c, d))
        throw InputError(where, fmt::format("the section contour intersects itself (edges {} and {})", i, j));
    }
  }
  double zmin = loop.points[0].y(), zmax = zmin;
  for (const auto& p : loop.points) zmin = std::min(zmin, p.y()), zmax = std::max(zmax, p.y());
  if (!(zmin < 0)) throw InputError(where, "the body does not reach below the free surface (z = 0)");
  if (!(zmax > 0)) throw InputError(where, "the body does not pierce the free surface: it lies entirely under water");
  const auto chains = geometry::wettedChains(loop, 0.0);
  if (chains.size() != 1)
    throw InputError(where, fmt::format("the section has {} separate wetted parts; one is supported", chains.size()));
}

Contour moved(const Contour& loop, const Vec2& centre, double roll, double dy, double dz) {
  const double c = std::cos(roll), s = std::sin(roll);
  Contour out = loop;
  for (auto& p : out.points) {
    const Vec2 r = p - centre;
    p = centre + Vec2(c * r.x() - s * r.y() + dy, s * r.x() + c * r.y() + dz);
  }
  return out;
}

}  // namespace ssfsrvm::section
