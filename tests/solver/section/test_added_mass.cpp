// Infinite-frequency added mass (phi = 0 on the free surface) from the mode problems.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "solver/section/loads.hpp"

using namespace ssfsrvm::section;

namespace {

constexpr double kRho = 1000.0;

// A deep, wide tank: walls and bottom 80 body half-breadths away, graded surface panels.
// Convergence (half-immersed circle, error of heave / sway against the exact values):
//   walls at  40 a: 160 panels +0.139% / +0.144%,  320 panels +0.148% / +0.158%
//   walls at  80 a: 160 panels +0.063% / +0.155%,  320 panels +0.071% / +0.169%
//   walls at 160 a: 160 panels +0.044% / +0.159%,  320 panels +0.053% / +0.173%
// Heave: the truncation dominates. Sway: a +0.16% offset that does not shrink with the panels; the odd
// extension has a jump of the normal velocity at the waterline (phi ~ r log r there), which linear
// elements on the graded mesh resolve only to this level.
Mat3d aInf(const Contour& loop, double half_beam, int panels, cplx c = 0, double extent = 80) {
  DomainSpec s;
  s.half_length = extent * half_beam;
  s.depth = extent * half_beam;
  s.body_panels = panels;
  s.fs_dx = 2 * half_beam;
  s.fs_growth = 1.12;
  s.closure_growth = 1.25;
  const Domain d = buildDomain(&loop, s);
  const CauchySolver solver(d);
  return addedMassMatrix(solver, c, kRho);
}

}  // namespace

// Half-immersed circle of radius a.
// Heave: the odd extension (phi -> -phi across z = 0) of the phi = 0 problem is the whole circle in
// vertical translation, whose added mass rho pi a^2 is shared by the two halves: rho pi a^2 / 2.
// Sway: the odd extension is the whole circle whose lower half moves with +U and upper half with -U:
// normal velocity on r = a is V(theta) = -U cos(theta) sgn(sin(theta)) (theta from +y). Its Fourier
// series has sine terms only, at even n: cos(theta) sgn(sin(theta)) = sum 4 n / (pi (n^2 - 1)) sin(n theta).
// The exterior potential sum b_n (a / r)^n sin(n theta) with -n b_n / a = -U 4 n / (pi (n^2 - 1)) has
// kinetic energy (rho / 2) pi sum n b_n^2 = (rho pi U^2 a^2 / 2) sum_even 16 n / (pi^2 (n^2 - 1)^2);
// half of it belongs to the lower half: m U^2 / 2 = (rho U^2 a^2 / (2 pi)) 8 sum_even n / (n^2 - 1)^2
// and sum_even n / (n^2 - 1)^2 = (1/4) sum_even (1/(n-1)^2 - 1/(n+1)^2) = 1/4 (telescoping), so
// m = 2 rho a^2 / pi. Tolerance 0.5% (issue 3).
TEST(SectionAddedMass, HalfImmersedCircleInfiniteFrequency) {
  const double a = 1.0;
  const Contour circle = circleSection(a, 0.0, 4096);
  const Mat3d A = aInf(circle, a, 160);
  const double heave = kRho * M_PI * a * a / 2, sway = 2 * kRho * a * a / M_PI;
  fmt::print("circle: A22 {:.6g} (exact {:.6g}, {:+.3f}%), A11 {:.6g} (exact {:.6g}, {:+.3f}%), A12 {:.3g}, A33 {:.3g}\n",
             A(1, 1), heave, 100 * (A(1, 1) / heave - 1), A(0, 0), sway, 100 * (A(0, 0) / sway - 1), A(0, 1), A(2, 2));
  EXPECT_NEAR(A(1, 1) / heave, 1.0, 0.005);
  EXPECT_NEAR(A(0, 0) / sway, 1.0, 0.005);
  // Symmetric section: no sway-heave coupling; roll of a circle about its centre moves no fluid.
  EXPECT_LT(std::abs(A(0, 1)), 1e-3 * sway);
  EXPECT_LT(std::abs(A(2, 2)), 1e-3 * sway * a * a);
  // Symmetry of the added-mass matrix.
  EXPECT_LT((A - A.transpose()).norm(), 2e-3 * A.norm());
}

// Lewis forms in heave against Lewis's closed form rho pi M^2 ((1 + a1)^2 + 3 a3^2) / 2
// (Lewis 1929, from the conformal map of the circle; phi = 0 on the surface). Tolerance 1% (issue 3).
TEST(SectionAddedMass, LewisFormsHeave) {
  struct Case { double H, sigma; };  // H = B / (2T), area coefficient
  for (const Case k : {Case{1.0, 0.785398}, Case{1.25, 0.9}, Case{0.8, 0.7}, Case{2.0, 0.95}, Case{1.5, 0.6}}) {
    const double B = 2.0, T = B / (2 * k.H);
    const LewisCoefficients c = lewisFromBeamDraftArea(B, T, k.sigma);
    const Contour loop = lewisSection(c, 0.5 * T, 2048);
    const Mat3d A = aInf(loop, 0.5 * B, 160);
    const double exact = lewisHeaveAddedMassInfinite(c, kRho);
    fmt::print("Lewis H {:.2f} sigma {:.3f} (a1 {:+.4f} a3 {:+.4f}): A22 {:.6g} exact {:.6g} ({:+.3f}%)\n", k.H, k.sigma,
               c.a1, c.a3, A(1, 1), exact, 100 * (A(1, 1) / exact - 1));
    EXPECT_NEAR(A(1, 1) / exact, 1.0, 0.01);
  }
}
