// The in-line oscillating cylinder driver (solver/section/vortex/oscillating_cylinder): bad input is
// an InputError naming the option, a run repeats bit for bit from its seeds, and the attached-flow
// limit (small KC) gives the potential inertia. The comparison with Dutsch et al. (1998) is in
// test_oscillating_cylinder_validation.cpp (label validation).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/common/error.hpp"
#include "solver/section/vortex/oscillating_cylinder.hpp"

using namespace ssfsrvm::section::vortex;

namespace {
OscillatingCylinderSpec tiny() {
  OscillatingCylinderSpec s;
  s.panels = 16;
  s.steps_per_period = 20;
  s.cycles = 2;
  s.analysis = 1;
  s.seeds = 1;
  s.bins = 10;
  return s;
}
}  // namespace

TEST(OscillatingCylinder, BadInputIsAnInputError) {
  auto s = tiny();
  s.kc = 0;
  EXPECT_THROW(runOscillatingCylinder(s), ssfsrvm::InputError);
  s = tiny(), s.analysis = 2;
  EXPECT_THROW(runOscillatingCylinder(s), ssfsrvm::InputError);
  s = tiny(), s.bins = 7;
  EXPECT_THROW(runOscillatingCylinder(s), ssfsrvm::InputError);
  s = tiny(), s.panels = 15;
  EXPECT_THROW(runOscillatingCylinder(s), ssfsrvm::InputError);
  s = tiny(), s.window = 0;
  EXPECT_THROW(runOscillatingCylinder(s), ssfsrvm::InputError);
}

TEST(OscillatingCylinder, RepeatsBitForBitFromItsSeeds) {
  const auto a = runOscillatingCylinder(tiny()), b = runOscillatingCylinder(tiny());
  auto s = tiny();
  s.first_seed = 2;
  const auto c = runOscillatingCylinder(s);
  ASSERT_EQ(a.cd.size(), 10u);
  EXPECT_EQ(a.cd, b.cd);
  EXPECT_EQ(a.cd_impulse, b.cd_impulse);
  EXPECT_NE(a.cd, c.cd);
  EXPECT_LT(a.budget_residual, 1e-12);
}

// Inviscid limit check of the load's inertia: at KC 0.2 and Re 2e4 (beta 1e5; the Stokes layer
// sqrt(2 nu / omega) = 0.8e-3 D, its inertia excess 4 / sqrt(pi beta) = 0.7%) the flow stays attached
// and the vortex force's Morison inertia coefficient is the potential one, Cm = 1 (a moving body in
// fluid at rest; 1 + 1 = 2 would be a fixed body in an oscillating stream: the frame of the force).
// 32 panels, 60 steps per period, 2 cycles (seconds). Measured: Cm 1.0000 (the slope of I*: 1.0012).
TEST(OscillatingCylinder, AttachedFlowHasThePotentialInertiaOfAMovingBody) {
  OscillatingCylinderSpec s;
  s.re = 2e4;
  s.kc = 0.2;
  s.panels = 32;
  s.steps_per_period = 60;
  s.cycles = 2;
  s.analysis = 1;
  s.seeds = 1;
  s.bins = 10;
  const auto r = runOscillatingCylinder(s);
  std::printf("KC 0.2, Re 2e4: vortex force Cm %.4f Cd %.4f; slope of I* Cm %.4f\n", r.morison_cm, r.morison_cd, r.impulse_cm);
  EXPECT_NEAR(r.morison_cm, 1.0, 0.03);
}
