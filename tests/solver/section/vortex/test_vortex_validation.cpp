// Validation of the random vortex method against exact solutions and published data.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <fstream>

#include "solver/section/vortex/blob_cloud.hpp"
#include "solver/section/vortex/cylinder.hpp"
#include "support/data_dir.hpp"

using namespace ssfsrvm::section::vortex;

// Lamb-Oseen vortex: a point vortex diffuses into a Gaussian whose second radial moment is
// sum Gamma r^2 / sum Gamma = 4 nu t (exact). 4 seeds x 8000 blobs (sampling error of the mean of
// r^2, an exponential variable: 1/sqrt(32000) = 0.56%), convection by the blobs' own velocity on;
// tolerance 2% (issue 4).
TEST(VortexValidation, LambOseenSecondMoment) {
  const double nu = 1e-3, dt = 0.05;
  const int steps = 20, blobs = 8000;
  double mean = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    BlobCloud c(0.01, seed);
    for (int j = 0; j < blobs; ++j) c.add({0, 0}, 1.0 / blobs);
    for (int n = 0; n < steps; ++n) c.step(dt, nu);
    mean += c.secondMoment() / 4;
  }
  const double exact = 4 * nu * steps * dt;
  fmt::print("Lamb-Oseen: second moment {:.5g} m^2, 4 nu t = {:.5g} m^2 ({:+.2f}%)\n", mean, exact, 100 * (mean / exact - 1));
  EXPECT_NEAR(mean, exact, 0.02 * exact);
}
