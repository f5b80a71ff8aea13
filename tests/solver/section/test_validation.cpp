// Long checks of the section flow (ctest label: validation).
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "forced_run.hpp"
#include "support/data_dir.hpp"
#include "wavemaker_run.hpp"

using namespace ssfsrvm::section;
using namespace ssfsrvm::section::test;

// Damping from the force vs from the radiated energy flux over a range of frequencies, for a
// half-immersed circle and a rectangle B/T = 2 (sharp bilges) in heave and sway; tolerance 3% (issue 3).
// omega^2 b / g = 0.25 .. 2 (b the half beam). The probes sit at least 2.5 depths out (forced_motion.hpp):
// at 2 wavelengths in a 4-draft-deep tank the rectangle's heave at 2.0 (very weak waves, B 30x smaller
// than at 0.5) showed +6.9%, with the probes moved out +1.9%.
TEST(SectionValidation, DampingForceEqualsEnergyFluxSweep) {
  const Contour circle = circleSection(1.0, 0.0, 2048);
  const Contour box = rectangleSection(2.0, 1.0, 0.0, 0.5);
  for (const Contour* c : {&circle, &box})
    for (int mode : {1, 0})
      for (double w2 : {0.25, 0.5, 1.0, 2.0}) {
        const auto r = forced(*c, mode, w2, 1.0, 0.01);
        EXPECT_NEAR(r.damping_energy / r.damping(mode), 1.0, 0.03);
      }
}

// The added mass tends to the infinite-frequency value as the frequency grows (issue 3): at a fixed
// depth (4 half beams), |A(omega) - A_inf| decreases over omega^2 b / g = 2, 4, 8 for the circle and the
// rectangle in heave and sway, and at the highest frequency is at most 60% of the deviation at the lowest
// (sway approaches its limit slowly: about 27% of A_inf still at omega^2 b / g = 8).
TEST(SectionValidation, AddedMassTendsToInfiniteFrequency) {
  const Contour circle = circleSection(1.0, 0.0, 2048);
  const Contour box = rectangleSection(2.0, 1.0, 0.0, 0.5);
  for (const Contour* c : {&circle, &box})
    for (int mode : {1, 0}) {
      double prev = 1e300, first = 0;
      for (double w2 : {2.0, 4.0, 8.0}) {
        ForcedMotionSpec s;
        s.depth = 4.0;
        s.probe_depths = 0;  // only the force is used here
        const auto r = forced(*c, mode, w2, 1.0, 0.005, s);
        const double dev = std::abs(r.added_mass(mode) - r.a_inf(mode, mode));
        EXPECT_LT(dev, prev);
        if (first == 0) first = dev;
        prev = dev;
      }
      EXPECT_LT(prev, 0.6 * first);
    }
}

// Wave maker at three depths (see test_wavemaker.cpp for the checks and tolerances).
TEST(SectionValidation, PressurePatchWavesDepths) {
  for (double hl : {0.12, 0.5}) {
    const PatchResult r = runPatch(hl, 40);
    fmt::print("h/lambda {:.2f}: k {:+.3f}% from theory, amplitude spread {:.2f}%, reflection {:.2f}%\n", hl,
               100 * (r.k_measured / r.k_theory - 1), 100 * r.amp_spread, 100 * r.reflection);
    EXPECT_NEAR(r.k_measured / r.k_theory, 1.0, 0.01);
    EXPECT_LT(r.amp_spread, 0.03);
    EXPECT_LT(r.reflection, 0.05);
  }
}

namespace {

// The NTNU section (experimental_setup.md of lewis_section_2d_beam_waves_NTNU): B 0.40 m, d 0.20 m,
// bilge radius 0.0512 m, KG 0.106 m (measured in the decay setup; 0.108 m planned), roll gyradius
// 0.36 B, flume depth 1.0 m, sway rig springs C_sway ~ 59.5 N/m on the 0.586 m model. The mass per
// unit length is rho times the section area at d = 0.20 m, so that the section floats at that draft
// (46.8 kg / 0.586 m is 1.2% more: rig parts and the end gaps).
struct Ntnu {
  double B = 0.40, d = 0.20, r = 0.0512, kg = 0.106, gyr = 0.36 * 0.40, depth = 1.0, length = 0.586;
  double rho = 1000.0, g = 9.81;
  Contour section() const { return rectangleSection(B, d, r, 0.256 - d); }
};

DecayResult ntnuDecay(const Ntnu& n, int dof, double amplitude, int ppw, int steps) {
  const Contour c = n.section();
  const Vec3d buoy = hydrostaticLoads(c, 0.0, n.rho, n.g);
  DecaySpec s;
  s.body.mass = buoy(1) / n.g;
  s.body.inertia = s.body.mass * n.gyr * n.gyr;
  s.body.rig_stiffness(0, 0) = 59.5 / n.length;
  s.centre_of_gravity = cplx(0, n.kg - n.d);
  s.initial.x(dof) = amplitude;
  s.depth = n.depth;
  s.period_scale = 1.2;
  s.duration = 6.5;
  s.points_per_wavelength = ppw;
  s.steps_per_period = steps;
  return runDecay(c, s);
}

}  // namespace

// Free 3-DOF decays of the NTNU section against the decay-test natural periods of the same file:
// roll 1.26 s, heave 1.17 s; tolerance 3% (issue 3). Released from 5 deg of heel and from 1 cm of heave.
TEST(SectionFreeMotion, NtnuDecayNaturalPeriods) {
  SSFSRVM_REQUIRE_DATA(doc, "experiments/lewis_section_2d_beam_waves_NTNU/docs/experimental_setup.md");
  const Ntnu n;
  const Contour c = n.section();
  const Vec3d buoy = hydrostaticLoads(c, 0.0, n.rho, n.g);
  // GM from the pressure integral: d M / d heel about G at rest (small heel).
  const double dh = 1e-4;
  const Vec3d m1 = hydrostaticLoads(moved(c, Vec2(0, n.kg - n.d), dh, 0, 0), cplx(0, n.kg - n.d), n.rho, n.g);
  const double gm = -m1(2) / dh / buoy(1);
  fmt::print("NTNU section: area {:.6f} m^2, mass {:.4f} kg/m, GM {:.5f} m (file: 0.0629 m)\n", buoy(1) / (n.rho * n.g),
             buoy(1) / n.g, gm);
  const DecayResult roll = ntnuDecay(n, 2, 5 * M_PI / 180, 30, 60);
  const DecayResult heave = ntnuDecay(n, 1, 0.01, 30, 60);
  fmt::print("A_inf about G:\n{}\n", fmt::format("{:.5g} {:.5g} {:.5g}\n{:.5g} {:.5g} {:.5g}\n{:.5g} {:.5g} {:.5g}", roll.a_inf(0, 0),
                                                 roll.a_inf(0, 1), roll.a_inf(0, 2), roll.a_inf(1, 0), roll.a_inf(1, 1),
                                                 roll.a_inf(1, 2), roll.a_inf(2, 0), roll.a_inf(2, 1), roll.a_inf(2, 2)));
  fmt::print("roll period {:.4f} s (measured 1.26, {:+.2f}%), heave period {:.4f} s (measured 1.17, {:+.2f}%), nodes {}\n",
             roll.period[2], 100 * (roll.period[2] / 1.26 - 1), heave.period[1], 100 * (heave.period[1] / 1.17 - 1), roll.nodes);
  EXPECT_NEAR(roll.period[2] / 1.26, 1.0, 0.03);
  EXPECT_NEAR(heave.period[1] / 1.17, 1.0, 0.03);
}
