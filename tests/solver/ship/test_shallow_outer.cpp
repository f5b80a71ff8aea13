// The shallow-water outer flow (solver/ship/shallow_outer.hpp) against Tuck's closed forms for a
// parabolic ship: S = S0 (1 - t^2), B = B0 (1 - t^2), t = 2 x / L on |x| <= L / 2. Then
//   PV int S'(xi) / (x - xi) dxi = -(8 S0 / L^2) (x ln((L/2 + x) / (L/2 - x)) - L),
// the sinkage force of the outer flow int p B dx = -2 rho U^2 S0 B0 / (pi h sqrt(1 - F^2)) (the
// plane's own part, odd in x, gives none) and the plane part's moment int x (-p_plane) B dx =
// -2 rho U^2 S0 B0 L / (15 h F) (the elliptic part, even in x, gives none).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "solver/common/error.hpp"
#include "solver/ship/shallow_outer.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::ship;

namespace {

constexpr double kL = 4, kS0 = 0.06, kB0 = 0.5, kRho = 1000, kG = 9.81;

struct Grid {
  std::vector<double> x, area, breadth;
};

Grid parabolicShip(int cells) {
  Grid g;
  for (int k = 0; k <= cells; ++k) {
    const double x = -kL / 2 + kL * k / cells, t = 2 * x / kL;
    g.x.push_back(x), g.area.push_back(kS0 * (1 - t * t)), g.breadth.push_back(kB0 * (1 - t * t));
  }
  return g;
}

}  // namespace

namespace {

// Largest error of the quadrature over |x| <= 0.45 L (the ends' log singularity left out), relative
// to the value at x = 0.
double principalValueError(int cells) {
  const Grid g = parabolicShip(cells);
  const std::vector<double> pv = principalValueAtMidpoints(g.x, g.area);
  double worst = 0;
  const double mid = 8 * kS0 / kL;
  for (std::size_t i = 0; i < pv.size(); ++i) {
    const double x = 0.5 * (g.x[i] + g.x[i + 1]);
    if (std::abs(x) > 0.45 * kL) continue;
    const double exact = -8 * kS0 / (kL * kL) * (x * std::log((kL / 2 + x) / (kL / 2 - x)) - kL);
    worst = std::max(worst, std::abs(pv[i] - exact) / mid);
  }
  return worst;
}

}  // namespace

// Measured: 3.5e-3 at 200 cells (the driver's grid), falling with the cell size.
TEST(ShallowWaterOuter, PrincipalValueIsTheClosedFormOfAParabolicShip) {
  const double e200 = principalValueError(200), e400 = principalValueError(400);
  std::printf("PV quadrature: worst relative error %.3g (200 cells), %.3g (400 cells)\n", e200, e400);
  EXPECT_LT(e200, 5e-3);
  EXPECT_LT(e400, 0.6 * e200);
}

TEST(ShallowWaterOuter, SinkageForceAndTrimMomentAreTucksForAParabolicShip) {
  const Grid g = parabolicShip(400);
  const double u = 0.872, h = 0.326, f = u / std::sqrt(kG * h);  // MASHCON C2's speed and depth
  const ShallowWaterOuter o = shallowWaterOuter(g.x, g.area, g.breadth, u, h, kG, kRho, false);  // Tuck's alone
  ASSERT_EQ(o.x.size(), 400u);
  double force = 0, moment = 0;
  const double dx = kL / 400;
  for (std::size_t i = 0; i < o.x.size(); ++i) force += o.force[i] * dx, moment += o.x[i] * o.force[i] * dx;
  const double q = kRho * u * u;
  const double sinkage_force = -2 * q * kS0 * kB0 / (std::numbers::pi * h * std::sqrt(1 - f * f));
  const double plane_moment = -2 * q * kS0 * kB0 * kL / (15 * h * f);
  EXPECT_NEAR(force, sinkage_force, 0.01 * std::abs(sinkage_force));
  EXPECT_NEAR(moment, plane_moment, 0.01 * std::abs(plane_moment));
  EXPECT_LT(force, 0);  // downward: the squat
  EXPECT_DOUBLE_EQ(o.at(0.5 * (o.x[10] + o.x[11])), 0.5 * (o.force[10] + o.force[11]));
  EXPECT_EQ(o.at(kL), 0.0);  // outside the hull
}

TEST(ShallowWaterOuter, SupercriticalOuterFlowIsLocalAndTendsToThePlanesOwn) {
  const Grid g = parabolicShip(100);
  const double h = 0.1, u1 = 1.5 * std::sqrt(kG * h), u2 = 30 * std::sqrt(kG * h);
  const ShallowWaterOuter o1 = shallowWaterOuter(g.x, g.area, g.breadth, u1, h, kG, kRho, false);
  const std::size_t i = 20;
  const double slope = (g.area[i + 1] - g.area[i]) / (g.x[i + 1] - g.x[i]), b = 0.5 * (g.breadth[i] + g.breadth[i + 1]);
  const double f1 = 1.5, expected = -kRho * u1 * u1 * slope / (2 * h) * (1 / std::sqrt(f1 * f1 - 1) - 1 / f1) * b;
  EXPECT_NEAR(o1.force[i], expected, 1e-12 * std::abs(expected));
  // At F = 30 the 3-D correction is (1 / sqrt(F^2 - 1) - 1 / F) / (1 / F) = 5.6e-4 of the plane's own part.
  const ShallowWaterOuter o2 = shallowWaterOuter(g.x, g.area, g.breadth, u2, h, kG, kRho, false);
  const double own = -kRho * u2 * u2 * slope / (2 * h * 30) * b;
  EXPECT_LT(std::abs(o2.force[i]), 1e-3 * std::abs(own));
}

TEST(ShallowWaterOuter, CriticalSpeedIsAnInputError) {
  const Grid g = parabolicShip(50);
  const double h = 0.2;
  EXPECT_THROW(shallowWaterOuter(g.x, g.area, g.breadth, std::sqrt(kG * h), h, kG, kRho), InputError);
  EXPECT_THROW(shallowWaterOuter(g.x, g.area, g.breadth, 0.5, 0, kG, kRho), InputError);
}

// K_s against the Bessel series summed by mpmath's nsum (20 digits): sum_(n >= 1) K_0(n b) - pi / (2 b) =
// -2.4747894573169069 (b 0.05), -1.5795747748925521 (0.3), -0.98439416376098945 (1), -0.65893385238186647 (2);
// the two forms meet at b = 0.5.
TEST(ShallowWaterOuter, DepthModesKernelIsTheLayersBesselSeries) {
  const double h = 0.7, pi = std::numbers::pi;
  auto at = [&](double b) { return depthModesKernel(b * h / pi, h) * pi * h; };
  EXPECT_NEAR(at(0.05), -2.4747894573169069, 1e-12);
  EXPECT_NEAR(at(0.3), -1.5795747748925521, 1e-12);
  EXPECT_NEAR(at(1.0), -0.98439416376098945, 1e-12);
  EXPECT_NEAR(at(2.0), -0.65893385238186647, 1e-12);
  EXPECT_NEAR(at(0.5 - 1e-12), at(0.5 + 1e-12), 1e-11);
  EXPECT_EQ(depthModesKernel(-0.3, h), depthModesKernel(0.3, h));
  EXPECT_THROW(depthModesKernel(0, h), InputError);
}

namespace {

// Sigma(a) = sum_(n >= 1) [1 / sqrt(a^2 + n^2 pi^2) - 1 / (n pi)], by its series.
double modesSeries(double a) {
  double s = 0;
  for (int n = 1; n <= 200000; ++n) s += 1 / std::hypot(a, n * std::numbers::pi) - 1 / (n * std::numbers::pi);
  return s;
}

}  // namespace

// The kernel in x (with its finite part and reference length h / (2 pi)) is the modes' series in k: for
// S' = cos(k x) (over 40 h, tapered in the outer fifths) the pressure over rho U^2 at the middle is
// i k Sigma(k h) S'^, i.e. -k Sigma(k h) sin(k x). At k h = 1 and 3, 4000 cells: within 0.5 %.
TEST(ShallowWaterOuter, DepthModesPressureIsTheModesSeriesInFourierSpace) {
  const double h = 0.5, span = 40 * h;
  const int cells = 4000;
  for (double kh : {1.0, 3.0}) {
    const double k = kh / h;
    std::vector<double> x, area;
    double s = 0;
    for (int c = 0; c <= cells; ++c) {
      const double xc = -span / 2 + span * c / cells;
      x.push_back(xc), area.push_back(s);
      const double mid = xc + span / cells / 2, r = std::abs(mid) / (span / 2);
      const double taper = r < 0.6 ? 1 : std::pow(std::cos(0.5 * std::numbers::pi * (r - 0.6) / 0.4), 2);
      s += std::cos(k * mid) * taper * span / cells;  // S' = cos(k x) on the cell
    }
    const std::vector<double> p = depthModesPressure(x, area, h);
    const double sigma = modesSeries(kh);
    double worst = 0, scale = std::abs(k * sigma);
    for (int i = cells / 2 - 100; i < cells / 2 + 100; ++i) {
      const double mid = 0.5 * (x[static_cast<std::size_t>(i)] + x[static_cast<std::size_t>(i) + 1]);
      worst = std::max(worst, std::abs(p[static_cast<std::size_t>(i)] + k * sigma * std::sin(k * mid)) / scale);
    }
    std::printf("k h %.0f: Sigma %.6g, worst deviation %.3g of k Sigma\n", kh, sigma, worst);
    EXPECT_LT(worst, 5e-3) << "k h " << kh;
  }
}

// Deep water: Tuck's rigid-lid term and the modes tend to (ln(2 pi / a) - gamma) / pi, so between two
// depths h1, h2 >> L the outer pressure over rho U^2 moves by -(ln(h1 / h2) / pi) S''(x), the ln h the
// plane's own 2-D channel flow takes back (S'' = -8 S0 / L^2 on the parabolic ship; the rest O(L / h)).
// And where h << L the modes' part is small against Tuck's (h = L / 20: under 5 % at midship).
TEST(ShallowWaterOuter, DepthModesGiveTheDeepWaterSlenderBodyLimit) {
  const Grid g = parabolicShip(200);
  const std::vector<double> pv = principalValueAtMidpoints(g.x, g.area);
  auto total = [&](double h) {
    std::vector<double> p = depthModesPressure(g.x, g.area, h);
    for (std::size_t i = 0; i < p.size(); ++i) p[i] -= pv[i] / (2 * std::numbers::pi * h);
    return p;
  };
  const double h1 = 200 * kL, h2 = 50 * kL;
  const std::vector<double> p1 = total(h1), p2 = total(h2);
  const double expected = -std::log(h1 / h2) / std::numbers::pi * (-8 * kS0 / (kL * kL));
  double worst = 0;
  for (std::size_t i = 0; i < p1.size(); ++i) {
    const double x = 0.5 * (g.x[i] + g.x[i + 1]);
    if (std::abs(x) > 0.3 * kL) continue;
    worst = std::max(worst, std::abs(p1[i] - p2[i] - expected) / std::abs(expected));
  }
  std::printf("deep-water limit: worst relative deviation %.3g\n", worst);
  EXPECT_LT(worst, 0.03);

  const double h = 0.05 * kL;
  const std::vector<double> modes = depthModesPressure(g.x, g.area, h);
  EXPECT_LT(std::abs(modes[100]), 0.05 * std::abs(pv[100] / (2 * std::numbers::pi * h)));
}
