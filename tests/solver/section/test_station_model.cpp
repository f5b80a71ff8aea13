#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/section/station_model.hpp"

using namespace ssfsrvm::section;

TEST(StepMotion, HermiteMatchesEndsAndACubic) {
  // x(t) = t^3 on [1, 1.5]: the Hermite interpolant of a cubic is exact.
  StepMotion m;
  m.dt = 0.5;
  m.start.x = Eigen::Vector3d::Constant(1.0), m.start.v = Eigen::Vector3d::Constant(3.0);
  m.end.x = Eigen::Vector3d::Constant(3.375), m.end.v = Eigen::Vector3d::Constant(6.75);
  for (double s : {0.0, 0.3, 0.7, 1.0}) {
    const double t = 1 + 0.5 * s;
    const Kinematics k = m.at(s);
    EXPECT_NEAR(k.x(1), t * t * t, 1e-12);
    EXPECT_NEAR(k.v(1), 3 * t * t, 1e-12);
    EXPECT_NEAR(k.a(1), 6 * t, 1e-11);
  }
}

TEST(VorticityGrid, KernelsIntegrateToTheCirculation) {
  for (BlobKernel kernel : {BlobKernel::Gaussian, BlobKernel::Algebraic}) {
    StationView v;
    v.core = 0.01;
    v.kernel = kernel;
    v.blobs = {{0.0, -0.1, 0.02}, {0.05, -0.12, -0.005}};
    const auto g = vorticityOnGrid(v, -0.3, 0.3, -0.4, 0.2, 300, 300);
    double sum = 0, peak = 0;
    for (float w : g.omega) sum += w * g.dy * g.dz, peak = std::max(peak, double(w));
    // The algebraic kernel's cut at 12 s loses 1/(1 + 144) of its circulation.
    const double kept = kernel == BlobKernel::Gaussian ? 1.0 : 144.0 / 145.0;
    EXPECT_NEAR(sum, 0.015 * kept, 2e-3 * 0.015) << static_cast<int>(kernel);
    const double expected_peak = 0.02 / (std::numbers::pi * 1e-4);  // both kernels: 1 / (pi s^2) at r = 0
    EXPECT_NEAR(peak, expected_peak, 0.05 * expected_peak);
  }
}
