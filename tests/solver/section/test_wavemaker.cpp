// The pressure-patch wave maker in an empty tank with beaches (linear surface).
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "wavemaker_run.hpp"

using namespace ssfsrvm::section;
using namespace ssfsrvm::section::test;


// Checks (issue 3): wavelength against the finite-depth dispersion relation omega^2 = g k tanh(k h)
// within 1%; wave height steady along the tank (spread of the first-harmonic amplitude over 1..3
// wavelengths: within 3% peak to peak); reflection from the beaches under 5% (incoming / outgoing
// amplitude from a least-squares separation over the probes).
TEST(SectionWaveMaker, PressurePatchWaves) {
  for (double hl : {0.3}) {  // 0.12 and 0.5 as well in the validation suite
    const PatchResult r = runPatch(hl, 40);
    fmt::print("h/lambda {:.2f}: k {:.5f} (theory {:.5f}, {:+.3f}%), amplitude {:.5g} m (spread {:.2f}%), reflection {:.2f}%\n", hl,
               r.k_measured, r.k_theory, 100 * (r.k_measured / r.k_theory - 1), r.amp_mean, 100 * r.amp_spread,
               100 * r.reflection);
    EXPECT_NEAR(r.k_measured / r.k_theory, 1.0, 0.01);
    EXPECT_LT(r.amp_spread, 0.03);
    EXPECT_LT(r.reflection, 0.05);
  }
}
