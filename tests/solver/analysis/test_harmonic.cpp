#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/analysis/harmonic.hpp"
#include "solver/common/error.hpp"

using namespace ssfsrvm::analysis;

TEST(FirstHarmonic, RecoversMeanCosSinOverWholePeriodsFromAnUnevenRecord) {
  const double omega = 2 * M_PI / 1.7;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> step(0.005, 0.02);
  std::vector<double> t, x;
  for (double s = 0; s < 12; s += step(rng)) {
    t.push_back(s);
    // A second harmonic too: orthogonal to the first over whole periods, so it must not leak in.
    x.push_back(0.3 + 1.2 * std::cos(omega * s) - 0.7 * std::sin(omega * s) + 0.4 * std::cos(2 * omega * s + 0.3));
  }
  const Harmonic h = firstHarmonic(t, x, omega, 1.0, 12.0);
  EXPECT_EQ(h.periods, 6);  // 11 s / 1.7 s
  EXPECT_NEAR(h.t1 - h.t0, 6 * 1.7, 1e-9);
  // Time-weighted: the error is that of the trapezoidal rule on steps up to 0.02 s of a 1.7 s
  // period (and of the window edge between samples), well under 1e-3.
  EXPECT_NEAR(h.mean, 0.3, 1e-3);
  EXPECT_NEAR(h.cos, 1.2, 1e-3);
  EXPECT_NEAR(h.sin, -0.7, 1e-3);
  EXPECT_NEAR(h.amplitude(), std::hypot(1.2, 0.7), 1e-3);
  EXPECT_NEAR(h.residual, 0.4 / std::sqrt(2.0), 5e-3);
}

TEST(FirstHarmonic, RefusesAWindowShorterThanAPeriod) {
  std::vector<double> t{0, 0.1, 0.2, 0.3}, x{0, 1, 0, -1};
  EXPECT_THROW(firstHarmonic(t, x, 2 * M_PI / 1.0, 0, 0.3), ssfsrvm::InputError);
  EXPECT_THROW(firstHarmonic(t, x, -1.0, 0, 0.3), ssfsrvm::InputError);
}
