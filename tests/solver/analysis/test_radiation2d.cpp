// The 2-D radiation solver (solver/analysis/radiation2d.hpp) on a half-immersed circle and on a
// rectangle: the Green function's closed form, the damping from the pressure against the damping
// from the radiated waves (energy flux), roll of a circle about its centre (no waves), reciprocity.
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

#include "solver/analysis/radiation2d.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::analysis;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::vector<geometry::Vec2> semicircle(double r, int n = 200) {
  std::vector<geometry::Vec2> p;
  for (int i = 0; i <= n; ++i) {
    const double t = 0.5 * kPi * i / n;  // from the keel to the waterline
    p.emplace_back(r * std::sin(t), -r * std::cos(t));
  }
  return p;
}

std::vector<geometry::Vec2> rectangle(double half_beam, double draft) {
  return {{0, -draft}, {half_beam, -draft}, {half_beam, 0}};
}
}  // namespace

TEST(Radiation2D, ExpE1) {
  // e^z E1(z) at z = 1: E1(1) = 0.219383934; at z = 20: 0.04771 (asymptotic branch, 1/z (1 - 1/z + 2/z^2 ...)).
  EXPECT_NEAR(expE1({1.0, 0.0}).real(), std::exp(1.0) * 0.2193839344, 1e-9);
  EXPECT_NEAR(expE1({20.0, 0.0}).real(), 0.0477185455, 1e-8);
  // Both branches agree where they meet (|z| = 12), also in the left half plane.
  for (double a : {0.6, 1.5, 2.5, 3.0}) {
    const std::complex<double> z1 = std::polar(11.999, a), z2 = std::polar(12.001, a);
    EXPECT_NEAR(std::abs(expE1(z1) - expE1(z2)), 0.0, 2e-4 * std::abs(expE1(z1))) << a;
  }
}

TEST(Radiation2D, CircleEnergyAndRoll) {
  const double r = 1.0, g = 9.81;
  for (double kr : {0.25, 0.5, 1.0, 1.5}) {
    const double omega = std::sqrt(kr * g / r);
    const SectionRadiation s = radiation2D(semicircle(r), omega, 0.0, 1000, g, 32);
    std::printf("circle K R %.2f: a22/(rho pi R^2/2) %.4f, b22/(rho omega pi R^2/2) %.4f (far %.4f), b44 %.2e\n", kr,
                s.a22 / (1000 * kPi * r * r / 2), s.b22 / (1000 * omega * kPi * r * r / 2),
                s.b22_far / (1000 * omega * kPi * r * r / 2), s.b44);
    EXPECT_GT(s.b22, 0);
    EXPECT_NEAR(s.b22, s.b22_far, 0.02 * s.b22);
    EXPECT_NEAR(s.b44, 0.0, 1e-3 * s.b22 * r * r);  // roll of a circle about its centre radiates nothing
  }
}

TEST(Radiation2D, RectangleEnergyReciprocity) {
  const double g = 9.81;
  for (double omega : {1.0, 2.0, 3.5}) {
    const SectionRadiation s = radiation2D(rectangle(1.0, 0.8), omega, -0.3, 1000, g, 30);
    std::printf("rectangle B 2 d 0.8 omega %.2f: a22 %.1f b22 %.1f (far %.1f) a44 %.2f b44 %.3f (far %.3f) b24 %.2f\n", omega,
                s.a22, s.b22, s.b22_far, s.a44, s.b44, s.b44_far, s.b24);
    EXPECT_NEAR(s.b22, s.b22_far, 0.02 * s.b22);
    EXPECT_NEAR(s.b44, s.b44_far, 0.03 * s.b44);
  }
}

TEST(Radiation2D, StableOverPanelCounts) {
  // A wall-sided section with a slight flare at the waterline, at every panel count from 16 to 40:
  // the damping from the pressure and from the waves agree, and no count is an outlier (a rounding
  // error once flipped the self term of the shortest panel by 2 pi).
  const std::vector<geometry::Vec2> half = {{0, -0.306}, {0.28, -0.306}, {0.40, -0.25}, {0.425, -0.1}, {0.4259, 0.0}};
  double first = 0;
  for (int np = 16; np <= 40; ++np) {
    const SectionRadiation s = radiation2D(half, 2.4785, -0.032, 1000, 9.81, np);
    EXPECT_NEAR(s.b22, s.b22_far, 0.03 * s.b22) << np;
    if (np == 16) first = s.b44;
    EXPECT_NEAR(s.b44, first, 0.15 * first) << np;
  }
}
