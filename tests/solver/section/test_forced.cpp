// Forced harmonic motion in the time domain (linear surface, beaches): default-suite checks.
#include <gtest/gtest.h>

#include "forced_run.hpp"

using namespace ssfsrvm::section;
using namespace ssfsrvm::section::test;

// Damping from the Fourier analysis of the force over 6 steady cycles against the damping from the
// radiated wave energy flux, (1/2) rho g c_g (|a_out|^2 - |a_in|^2) on each side, with a_out, a_in
// separated by least squares over 4 probes from max(2 wavelengths, 2.5 depths) on: tolerance 3% (issue 3).
// Both come from the same run; they agree only if the flow conserves energy between the body and the
// probes. Resolution: 30 points per wavelength, 60 steps per period, 80 body panels, depth lambda/2.
// Convergence (circle, B energy vs B force; 30 ppw / 80 panels -> 45 ppw / 160 panels; probes at 2 lambda):
//   sway  w2a/g 0.5: -1.04% -> -0.29%,  1.0: -0.48% -> +0.02%,  2.0: -0.05% -> +0.26%
//   heave w2a/g 0.5: +0.34% -> +0.44%,  1.0: +0.60% -> +0.59%,  2.0: +1.58% -> +1.46%
// and B force itself moves by < 1% between the two resolutions.
TEST(SectionForced, CircleDampingForceEqualsEnergyFlux) {
  const Contour c = circleSection(1.0, 0.0, 2048);
  for (int mode : {1, 0}) {
    const auto r = forced(c, mode, 1.0, 1.0, 0.01);
    EXPECT_NEAR(r.damping_energy / r.damping(mode), 1.0, 0.03);
    EXPECT_LT(std::max(r.reflection[0], r.reflection[1]), 0.05);
  }
}

// A rectangle B/T = 2 with sharp bilges (corners of the flow): same check.
TEST(SectionForced, RectangleDampingForceEqualsEnergyFlux) {
  const Contour box = rectangleSection(2.0, 1.0, 0.0, 0.5);
  for (int mode : {1, 0}) {
    const auto r = forced(box, mode, 1.0, 1.0, 0.01);
    EXPECT_NEAR(r.damping_energy / r.damping(mode), 1.0, 0.03);
  }
}
