// The section-in-waves driver: input checks and the calibration, on a coarse short run.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <fmt/format.h>
#include <string>

#include "ntnu_waves.hpp"
#include "solver/common/error.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::waves;

namespace {

SectionWaveSpec coarse() {
  SectionWaveSpec s = test::ntnuSpec(1.2, 0.024);
  s.points_per_wavelength = 16;
  s.steps_per_period = 30;
  s.body_panels = 40;
  s.ramp_cycles = 2;
  s.window_from = 2 * 1.2;
  s.window_to = 4 * 1.2;
  return s;
}

void expectInputError(const SectionWaveSpec& s, const std::string& where) {
  try {
    runSectionInWaves(test::ntnuSection(), s);
    FAIL() << "no error for " << where;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
  }
}

}  // namespace

// The calibrated patch, run again as given, makes the requested amplitude at the body position in the
// empty tank (the surface is linear in the patch pressure: 1e-9 relative); the run reports it.
TEST(SectionWaves, CalibrationGivesTheRequestedHeight) {
  Eigen::setNbThreads(1);
  const SectionWaveSpec s = coarse();
  const SectionWaveResult r = runSectionInWaves(test::ntnuSection(), s);
  EXPECT_TRUE(r.calibrated);
  EXPECT_DOUBLE_EQ(r.calibration_amplitude, 0.012);
  SectionWaveResult again;
  EXPECT_NEAR(emptyTankAmplitude(test::ntnuSection(), s, r.patch_amplitude, again), 0.012, 1.2e-11);
  // The window: whole periods after the front's arrival (patch distance / group velocity).
  EXPECT_NEAR(r.arrival, 2.0 * r.wavelength / r.group_velocity, 1e-12);
  EXPECT_EQ(r.roll.periods, 2);
  EXPECT_NEAR(r.window[1], r.arrival + 4 * 1.2, 1e-9);
  // The body moves in all three DOFs (beam waves excite sway, heave and roll of this section).
  EXPECT_GT(r.sway.amplitude(), 1e-4);
  EXPECT_GT(r.heave.amplitude(), 1e-3);
  EXPECT_GT(r.roll.amplitude(), 1e-2);
}

// Held DOFs stay put: a section held in all three feels the wave but does not move.
TEST(SectionWaves, HeldBodyDoesNotMove) {
  Eigen::setNbThreads(1);
  SectionWaveSpec s = coarse();
  s.body.free = {false, false, false};
  const SectionWaveResult r = runSectionInWaves(test::ntnuSection(), s);
  EXPECT_LT(r.sway.amplitude(), 1e-12);
  EXPECT_LT(r.heave.amplitude(), 1e-12);
  EXPECT_LT(r.roll.amplitude(), 1e-12);
}

// The flow-station path (the ship driver's velocity Verlet on the station's loads, the viscous mode's
// path) against runFree's RK4 on the same linear problem, at the coarse resolution: the two schemes'
// difference, measured +0.44 % (sway), +0.11 % (heave), +0.29 % (roll) here; 1 % allowed.
TEST(SectionWaves, StationPathMatchesRk4) {
  Eigen::setNbThreads(1);
  SectionWaveSpec s = coarse();
  const SectionWaveResult a = runSectionInWaves(test::ntnuSection(), s);
  s.station = true;
  const SectionWaveResult b = runSectionInWaves(test::ntnuSection(), s);
  EXPECT_NEAR(b.patch_amplitude, a.patch_amplitude, 1e-12 * a.patch_amplitude);
  fmt::print("station / RK4 - 1: sway {:+.2f} %, heave {:+.2f} %, roll {:+.2f} %\n", 100 * (b.sway.amplitude() / a.sway.amplitude() - 1),
             100 * (b.heave.amplitude() / a.heave.amplitude() - 1), 100 * (b.roll.amplitude() / a.roll.amplitude() - 1));
  EXPECT_NEAR(b.sway.amplitude() / a.sway.amplitude(), 1, 0.01);
  EXPECT_NEAR(b.heave.amplitude() / a.heave.amplitude(), 1, 0.01);
  EXPECT_NEAR(b.roll.amplitude() / a.roll.amplitude(), 1, 0.01);
}

// Viscous: a run repeats from its seed bit for bit, another seed gives another run, and the ensemble's
// runs are the single runs of their seeds (threads do not matter); blobs are made.
TEST(SectionWaves, ViscousRunRepeatsFromItsSeed) {
  Eigen::setNbThreads(1);
  SectionWaveSpec s = coarse();
  s.viscous = true;
  s.patch_distance = 1.0;  // short: the front arrives after 2.4 s
  s.window_from = 0, s.window_to = 1.2;
  s.seed = 7;
  const SectionWaveResult a = runSectionInWaves(test::ntnuSection(), s);
  EXPECT_GT(a.blobs, 0u);
  EXPECT_GT(a.core, 0);
  const SectionWaveEnsemble e = runSectionInWavesEnsemble(test::ntnuSection(), s, 2, 7);
  ASSERT_EQ(e.runs.size(), 2u);
  EXPECT_EQ(e.runs[0].seed, 7u);
  EXPECT_EQ(e.runs[1].seed, 8u);
  EXPECT_EQ(e.runs[0].roll.amplitude(), a.roll.amplitude());
  EXPECT_EQ(e.runs[0].sway.amplitude(), a.sway.amplitude());
  EXPECT_EQ(e.runs[0].record.x.back(), a.record.x.back());
  EXPECT_NE(e.runs[1].record.x.back()(2), a.record.x.back()(2));
  EXPECT_EQ(e.roll.n_seeds, 2);
  EXPECT_NEAR(e.roll.mean, 0.5 * (e.runs[0].roll.amplitude() + e.runs[1].roll.amplitude()), 1e-15);
}

TEST(SectionWaves, BadInputSaysWhat) {
  SectionWaveSpec s = coarse();
  s.period = 0;
  expectInputError(s, "waves.period");
  s = coarse();
  s.height = -1;
  expectInputError(s, "waves.height");
  s = coarse();
  s.depth = 0;
  expectInputError(s, "waves.depth");
  s = coarse();
  s.patch_half_width = 3;
  expectInputError(s, "waves.patch_half_width");
  s = coarse();
  s.window_from = 5, s.window_to = 4;
  expectInputError(s, "waves.window");
  s = coarse();
  s.viscous = true;
  s.nu = 0;
  expectInputError(s, "waves.nu");
  s = coarse();
  s.core = -1;
  expectInputError(s, "waves.core");
  EXPECT_THROW(runSectionInWavesEnsemble(test::ntnuSection(), coarse(), 0, 1), InputError);
}
