// Bilge keels: root at the turn of the bilge, plates normal to the hull in every station they cross.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/common/error.hpp"
#include "solver/geometry/bilge_keel.hpp"
#include "solver/geometry/shapes.hpp"

using namespace ssfsrvm::geometry;

namespace {
// A rectangle with rounded bilges: flat bottom, quarter circle of radius r, vertical side.
TriMesh roundedBox(double L, double B, double D, double r) {
  std::vector<double> xs;
  for (int i = 0; i <= 10; ++i) xs.push_back(L * i / 10);
  return hullFromSections(
      xs,
      [&](double) {
        std::vector<Vec2> p;
        for (int k = 0; k < 10; ++k) p.emplace_back((B / 2 - r) * k / 10, 0.0);
        for (int k = 0; k <= 60; ++k) {
          const double a = 0.5 * M_PI * k / 60;
          p.emplace_back(B / 2 - r + r * std::sin(a), r - r * std::cos(a));
        }
        for (int k = 1; k <= 10; ++k) p.emplace_back(B / 2, r + (D - r) * k / 10);
        return p;
      },
      "rounded box");
}
constexpr double L = 2.0, B = 0.4, D = 0.3, R = 0.05, T = 0.2;
}  // namespace

TEST(BilgeKeel, RootAtTheMiddleOfTheBilgeRadius) {
  const TriMesh hull = roundedBox(L, B, D, R);
  BilgeKeelSpec spec;
  spec.x_start = 0.5;
  spec.x_end = 1.5;
  spec.span = 0.02;
  spec.thickness = 0.002;
  spec.design_draft = T;
  const BilgeKeel keel = layBilgeKeel(hull, spec);
  ASSERT_EQ(keel.root.size(), static_cast<std::size_t>(spec.samples));
  const double c = std::sqrt(0.5);
  for (std::size_t k = 0; k < keel.root.size(); ++k) {
    // The curvature peak is the whole arc; the windowed turning peaks at its middle (45 deg).
    EXPECT_NEAR(keel.root[k].y(), B / 2 - R + R * c, 0.1 * R);
    EXPECT_NEAR(keel.root[k].z(), R - R * c, 0.1 * R);
    EXPECT_NEAR(keel.direction[k].y(), c, 0.05);
    EXPECT_NEAR(keel.direction[k].z(), -c, 0.05);
    EXPECT_NEAR(keel.direction[k].x(), 0, 1e-12);
  }
  // Given girth fraction: half girth = (B/2 - R) + pi R / 2 + (T - R); at 0 the keel centre line.
  spec.girth_fraction = 0.1;
  const BilgeKeel flat = layBilgeKeel(hull, spec);
  const double half_girth = (B / 2 - R) + M_PI * R / 2 + (T - R);
  EXPECT_NEAR(flat.root[3].y(), 0.1 * half_girth, 1e-3 * half_girth);
  EXPECT_NEAR(flat.root[3].z(), 0.0, 1e-9);
}

TEST(BilgeKeel, PlatesEnterTheStationsTheyCross) {
  const TriMesh hull = roundedBox(L, B, D, R);
  BilgeKeelSpec spec;
  spec.x_start = 0.5;
  spec.x_end = 1.5;
  spec.span = 0.02;
  spec.thickness = 0.002;
  spec.design_draft = T;
  const std::vector<BilgeKeel> keels{layBilgeKeel(hull, spec)};
  for (double heel_deg : {0.0, 8.0}) {
    const FloatingPosition pos{T, heel_deg * M_PI / 180, 0, 1.0};
    auto stations = sliceStations(hull, pos, StationLayout{{0.3, 1.0, 1.7}, {0.1, 0.1, 0.1}});
    std::vector<double> bare_area;
    std::vector<std::size_t> bare_points;
    for (const auto& s : stations) {
      bare_area.push_back(s.areaBelowSurface());
      bare_points.push_back(s.loops[0].points.size());
    }
    const Contour bare_mid = stations[1].loops[0];
    auto distanceToBare = [&](const Vec2& q) {
      double d = INFINITY;
      const auto& b = bare_mid.points;
      for (std::size_t i = 0; i < b.size(); ++i) {
        const Vec2 a = b[i], ab = b[(i + 1) % b.size()] - a;
        const double f = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        d = std::min(d, (a + f * ab - q).norm());
      }
      return d;
    };
    for (auto& s : stations) addBilgeKeels(s, keels, pos);
    EXPECT_EQ(stations[0].loops[0].points.size(), bare_points[0]);  // ahead of / behind the keel: untouched
    EXPECT_EQ(stations[2].loops[0].points.size(), bare_points[2]);
    const Station& mid = stations[1];
    // Each side gains a plate: two tip points a span away from the bare hull.
    int tips = 0;
    for (const auto& q : mid.loops[0].points) {
      const double d = distanceToBare(q);
      if (d > 0.5 * spec.span) {
        ++tips;
        EXPECT_NEAR(d, spec.span, 0.05 * spec.span);
      }
    }
    EXPECT_EQ(tips, 4);
    // Two plates of span x thickness add their area (the arc piece they replace is a sliver).
    EXPECT_NEAR(mid.areaBelowSurface() - bare_area[1], 2 * spec.span * spec.thickness,
                0.02 * 2 * spec.span * spec.thickness);
    EXPECT_GT(mid.loops[0].signedArea(), 0);
    // The port tip lies at root + span * direction, carried by the hull's heel.
    const Vec3 tip_hull = keels[0].root[20] + spec.span * keels[0].direction[20];
    const Vec3 tip = pos.toEarth(tip_hull);
    double nearest = INFINITY;
    for (const auto& p : mid.loops[0].points) nearest = std::min(nearest, (p - Vec2(tip.y(), tip.z())).norm());
    EXPECT_LT(nearest, 0.6 * spec.thickness + 1e-3 * spec.span) << heel_deg;
  }
}

TEST(BilgeKeel, BadSpecificationsAreRejected) {
  const TriMesh hull = roundedBox(L, B, D, R);
  BilgeKeelSpec spec;
  spec.x_start = 0.5;
  spec.x_end = 1.5;
  spec.span = 0.0;
  spec.thickness = 0.002;
  spec.design_draft = T;
  EXPECT_THROW(layBilgeKeel(hull, spec), ssfsrvm::InputError);
  spec.span = 0.02;
  spec.x_end = 2.5;  // beyond the bow
  EXPECT_THROW(layBilgeKeel(hull, spec), ssfsrvm::InputError);
  spec.x_end = 1.5;
  spec.girth_fraction = 1.2;
  EXPECT_THROW(layBilgeKeel(hull, spec), ssfsrvm::InputError);
}
