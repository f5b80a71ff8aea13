// Fully nonlinear free surface (MEL): a standing wave in a closed tank.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "solver/section/mel_tank.hpp"

using namespace ssfsrvm::section;

// First standing mode of a tank of length lambda (walls at antinodes), depth lambda/2, amplitude
// ka = 0.1, released from rest at its largest elevation. Over 10 periods: fluid volume conserved to
// 1e-6 relative and total energy to 1% (issue 3). Regridding every 10 steps, 5-point smoothing every 40,
// 80 steps per period. Resolution study (volume drift / energy drift over 10 periods):
//   61 markers, smoothing every 10: 3.9e-6 / 3.1e-3     61 markers, every 40: 1.6e-6 / 1.1e-3
//   81 markers, every 10:           2.3e-6 / 1.7e-3     81 markers, every 40: 9.0e-7 / 5.8e-4
// Without smoothing and regridding the run breaks down (saw-tooth); smoothing costs energy.
TEST(SectionMel, StandingWaveConservesMassAndEnergy) {
  const double g = 9.81, lam = 2.0, k = 2 * M_PI / lam, h = 0.5 * lam, a = 0.1 / k;
  const double omega = std::sqrt(g * k * std::tanh(k * h)), T = 2 * M_PI / omega;
  MelSpec s;
  s.half_length = 0.5 * lam;
  s.depth = h;
  s.markers = 81;
  s.smooth_every = 40;
  s.regrid_every = 10;
  s.closure_dx = lam / 30;
  MelTank tank(s, [&](double y) { return a * std::cos(k * (y + 0.5 * lam)); }, [](double) { return 0.0; });
  const double v0 = tank.volume(), e0 = tank.energy();
  const int steps_per_period = 80;
  double vmax = 0, emax = 0, eta_prev = 0, t_cross = 0;
  int crossings = 0;
  for (int i = 0; i < 10 * steps_per_period; ++i) {
    tank.step(T / steps_per_period);
    vmax = std::max(vmax, std::abs(tank.volume() / v0 - 1));
    if ((i + 1) % 10 == 0) emax = std::max(emax, std::abs(tank.energy() / e0 - 1));
    const double eta = tank.markers().front().imag();
    if (i > 0 && eta_prev < 0 && eta >= 0) ++crossings, t_cross = tank.time();
    eta_prev = eta;
  }
  fmt::print("standing wave ka 0.1, 10 periods: volume drift {:.3g}, energy drift {:.3g} (E0 {:.5g} J/m), {} up-crossings at the wall, last at t/T {:.4f}\n",
             vmax, emax, e0, crossings, t_cross / T);
  EXPECT_LT(vmax, 1e-6);
  EXPECT_LT(emax, 0.01);
  EXPECT_EQ(crossings, 10);
}
