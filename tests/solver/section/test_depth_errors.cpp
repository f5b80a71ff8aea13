// Finite depth and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "solver/common/error.hpp"
#include "solver/section/loads.hpp"

using namespace ssfsrvm::section;

// Infinite-frequency added mass of a rectangle (B/T = 2, sharp bilges) as the bottom comes up:
// h/T = 10, 3, 1.5, 1.2 (the DTC cases). The flow squeezed between keel and bottom makes heave and
// sway added mass grow monotonically as h/T decreases (issue 3); no tolerance, strict growth of each.
TEST(SectionFiniteDepth, RectangleAddedMassGrowsInShallowWater) {
  const double B = 2.0, T = 1.0;
  const Contour box = rectangleSection(B, T, 0.0, 0.5);
  double prev_heave = 0, prev_sway = 0;
  for (double hT : {10.0, 3.0, 1.5, 1.2}) {
    DomainSpec s;
    s.half_length = 40;
    s.depth = hT * T;
    s.body_panels = 120;
    s.fs_dx = 1.0;
    s.fs_growth = 1.12;
    // Bottom panels no longer than the keel clearance near the body.
    s.closure_dx_max = std::min(1.0, 0.5 * (hT - 1) * T);
    const CauchySolver solver(buildDomain(&box, s));
    const Mat3d A = addedMassMatrix(solver, 0.0, 1000.0);
    fmt::print("h/T {:4.1f}: A22 {:.6g}, A11 {:.6g}, A33 {:.6g}\n", hT, A(1, 1), A(0, 0), A(2, 2));
    EXPECT_GT(A(1, 1), prev_heave);
    EXPECT_GT(A(0, 0), prev_sway);
    prev_heave = A(1, 1), prev_sway = A(0, 0);
  }
}

namespace {

DomainSpec basic() {
  DomainSpec s;
  s.half_length = 10;
  s.depth = 5;
  s.fs_dx = 0.3;
  return s;
}

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const ssfsrvm::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// Bad shapes give an InputError with a clear message (issue 3).
TEST(SectionErrors, BadShapes) {
  Contour bowtie;  // self-intersecting
  bowtie.points = {Vec2(-1, -1), Vec2(1, 0.5), Vec2(1, -1), Vec2(-1, 0.5)};
  EXPECT_NE(errorOf([&] { buildDomain(&bowtie, basic()); }).find("intersects itself"), std::string::npos);
  const Contour submerged = circleSection(0.5, -2.0);
  EXPECT_NE(errorOf([&] { buildDomain(&submerged, basic()); }).find("does not pierce"), std::string::npos);
  const Contour flying = circleSection(0.5, 2.0);
  EXPECT_NE(errorOf([&] { buildDomain(&flying, basic()); }).find("does not reach below"), std::string::npos);
  const Contour deep = rectangleSection(2, 6, 0.1, 1);
  EXPECT_NE(errorOf([&] { buildDomain(&deep, basic()); }).find("does not clear the keel"), std::string::npos);
  EXPECT_NE(errorOf([] { rectangleSection(2, 1, 1.5, 1); }).find("bilge"), std::string::npos);
  EXPECT_NE(errorOf([] { lewisFromBeamDraftArea(2, 1, 0.2); }).find("sigma"), std::string::npos);
  // Catamaran-like section: two wetted parts.
  Contour twin;
  twin.points = {Vec2(-2, 1), Vec2(-2, -1), Vec2(-1, -1), Vec2(-1, 0.5), Vec2(1, 0.5), Vec2(1, -1), Vec2(2, -1), Vec2(2, 1)};
  EXPECT_NE(errorOf([&] { buildDomain(&twin, basic()); }).find("separate wetted parts"), std::string::npos);
}

// Thin bilge keels (plates root -> tip -> tip -> root, 2% of the beam thick) on a rectangle with round
// bilges: the keel tips are corners of the flow where the velocity is singular; the complex potential
// stays bounded there, so the infinite-frequency added mass must converge with the panels and stay
// symmetric (issue 3: no spurious singular behaviour at sharp corners). Checks: 150 vs 300 panels within
// 0.5% in sway and heave (measured +0.30%, +0.25%), 2% in roll; added mass larger than without keels;
// sway-heave coupling negligible.
TEST(SectionCorners, BilgeKeelPlatesConverge) {
  const double B = 2.0, T = 1.0, r = 0.3, span = 0.15, thick = 0.02;
  const int nb = 32;
  Contour c = rectangleSection(B, T, r, 0.5, nb);
  // Insert a plate at the middle of each bilge arc, normal to the hull.
  auto plate = [&](std::size_t i, Vec2 centre) {
    const Vec2 p = c.points[i], n = (p - centre).normalized(), t(-n.y(), n.x());
    const std::vector<Vec2> pts = {p - 0.5 * thick * t, p - 0.5 * thick * t + span * n, p + 0.5 * thick * t + span * n,
                                   p + 0.5 * thick * t};
    c.points.erase(c.points.begin() + static_cast<long>(i));
    c.points.insert(c.points.begin() + static_cast<long>(i), pts.begin(), pts.end());
  };
  // Port bilge first (later in the list) so that the starboard index stays valid.
  plate(1 + (nb + 1) + nb / 2, Vec2(B / 2 - r, -T + r));
  plate(1 + nb / 2, Vec2(-B / 2 + r, -T + r));
  checkSection(c, "keels");
  auto aInf = [&](const Contour& loop, int panels) {
    DomainSpec s;
    s.half_length = 60;
    s.depth = 60;
    s.body_panels = panels;
    s.fs_dx = 2;
    s.fs_growth = 1.12;
    return addedMassMatrix(CauchySolver(buildDomain(&loop, s)), 0.0, 1000.0);
  };
  const Mat3d a1 = aInf(c, 150), a2 = aInf(c, 300);
  const Mat3d plain = aInf(rectangleSection(B, T, r, 0.5, nb), 300);
  fmt::print("keels: A22 {:.6g} -> {:.6g} ({:+.3f}%), A11 {:.6g} -> {:.6g} ({:+.3f}%), A33 {:.6g} -> {:.6g}; no keels A22 {:.6g} A33 {:.6g}\n",
             a1(1, 1), a2(1, 1), 100 * (a2(1, 1) / a1(1, 1) - 1), a1(0, 0), a2(0, 0), 100 * (a2(0, 0) / a1(0, 0) - 1), a1(2, 2),
             a2(2, 2), plain(1, 1), plain(2, 2));
  EXPECT_NEAR(a2(1, 1) / a1(1, 1), 1.0, 0.005);
  EXPECT_NEAR(a2(0, 0) / a1(0, 0), 1.0, 0.005);
  // Roll about (0, 0) is dominated by the plates (2.4x the plain value): 150 -> 300 panels moved it by
  // 1.45% (the knife-edge tips, phi ~ r^(1/2), converge more slowly); tolerance 2%.
  EXPECT_NEAR(a2(2, 2) / a1(2, 2), 1.0, 0.02);
  EXPECT_GT(a2(1, 1), plain(1, 1));
  EXPECT_GT(a2(2, 2), plain(2, 2));
  EXPECT_LT(std::abs(a2(0, 1)), 1e-3 * a2(1, 1));
}
