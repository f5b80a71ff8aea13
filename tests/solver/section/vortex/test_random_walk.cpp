// The generator of the random walk (solver/section/vortex/random_walk) and the free-space cloud.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/section/vortex/blob_cloud.hpp"
#include "solver/section/vortex/random_walk.hpp"

using namespace ssfsrvm::section::vortex;

// Mean 0 and variance 1 of 2e5 deviates within 5 standard errors (mean: 1/sqrt(n); variance:
// sqrt(2/n)); the same seed repeats the sequence exactly, another seed does not.
TEST(RandomWalk, StandardNormalAndRepeatable) {
  RandomWalk a(7), b(7), c(8);
  const int n = 100000;
  double s = 0, s2 = 0;
  bool differs = false;
  for (int i = 0; i < n; ++i) {
    double x, y, x2, y2, x3, y3;
    a.normal2(x, y);
    b.normal2(x2, y2);
    c.normal2(x3, y3);
    ASSERT_EQ(x, x2);
    ASSERT_EQ(y, y2);
    differs = differs || x != x3;
    s += x + y, s2 += x * x + y * y;
  }
  const double m = s / (2 * n), v = s2 / (2 * n) - m * m;
  EXPECT_NEAR(m, 0.0, 5 / std::sqrt(2.0 * n));
  EXPECT_NEAR(v, 1.0, 5 * std::sqrt(2.0 / (2 * n)));
  EXPECT_TRUE(differs);
}

// Convection alone keeps the second moment of a vortex (an invariant of the Euler equations); two
// equal blobs 0.1 apart co-rotate: after the step their separation is kept to second order.
TEST(BlobCloud, ConvectionKeepsTheSecondMoment) {
  BlobCloud c(0.02, 1);
  c.add({-0.05, 0}, 1.0);
  c.add({0.05, 0}, 1.0);
  const double m0 = c.secondMoment();
  // Point-vortex rotation period of the pair: 2 pi^2 d^2 / Gamma... 20 steps of 1/400 of it.
  const double period = 2 * M_PI * M_PI * 0.01 / 1.0;
  for (int i = 0; i < 20; ++i) c.step(period / 400, 0.0);
  EXPECT_NEAR(c.secondMoment(), m0, 1e-4 * m0);
  // It has turned by about 20/400 of a turn (18 degrees).
  const double angle = std::arg(c.positions()[1] - c.positions()[0]);
  EXPECT_NEAR(angle, 2 * M_PI * 20 / 400, 0.01);
}
