#pragma once
// A circular cylinder in in-line harmonic oscillation in fluid at rest (Dutsch, Durst, Becker &
// Lienhart 1998, J. Fluid Mech. 360), by the random vortex method of mapped_rvm.hpp. Dutsch's motion:
// x(t) = -A sin(omega t), so V(t) = -U cos(omega t) (an impulsive start at t = 0, as in the paper),
// KC = U T / D, Re = U D / nu. Lengths in D, speeds in U, rho = 1: the run is nondimensional.
// The force is the one on the moving body in the earth frame (fluid at rest at infinity), as in the
// paper: F = rho vortexForce() - m_a dV/dt (mapped_rvm.hpp; the body-frame solver's oscillating stream
// needs no Froude-Krylov term here, because -m_a dV/dt is the earth-frame body's potential inertia
// rho pi R^2 dV/dt; a body fixed in an oscillating stream would feel (rho A + m_a) dU/dt instead).
// The vortex force per step carries the random walk's noise as white noise; its other exact form,
// the impulse without the creation's jumps, I* = I - (the impulse each creation put in one panel off
// the wall; solver/section/README.md: the two agree, the full impulse carries an O(h / R) excess),
// integrates that noise, and its least-squares slope over `window` periods is reported beside it
// (`cd_impulse`). At Re 100 the walk (sqrt(2 nu dt) ~ 0.6 core) makes that slope the noisier of the
// two (seed std of a bin 2-12 against 0.2-2.4 at 64 panels), so the vortex force (`cd`) is the
// load compared with data. Cd(t) = F_x / (rho U^2 D / 2).
// The analysed cycles are phase-averaged over the seeds into `bins` bins of t/T mod 1.
#include <cstdint>
#include <vector>

namespace ssfsrvm::section::vortex {

struct OscillatingCylinderSpec {
  double re = 100;
  double kc = 5;
  int panels = 128;
  int steps_per_period = 200;
  int cycles = 4, analysis = 2;  // the last `analysis` cycles are averaged
  int seeds = 2;
  std::uint64_t first_seed = 1;
  int bins = 50;
  double window = 0.05;  // periods, for dI*/dt
  bool wall_sheets = false;  // the wall layer: the blob row (false) or vortex sheets (mapped_rvm.hpp)
  double sheet_walks = 2;    // delta_L in walk lengths sqrt(2 nu dt), as the impulsive cylinder's (cylinder.hpp)
};

struct OscillatingCylinderResult {
  std::vector<double> phase;                  // bin centres in t/T
  std::vector<double> cd, cd_std;             // the vortex force: mean over seeds and cycles; std of the seeds' means
  std::vector<double> cd_impulse, cd_impulse_std;  // the slope of I*, same
  std::vector<double> cd_full_impulse;        // the full impulse's per-step rate (with the creation jumps)
  // Morison fits over the analysed cycles, F = -(rho D Cd |V| V / 2 + Cm rho pi R^2 dV/dt): of the
  // vortex force, of its viscous wall term alone, and of the slope of I*.
  double morison_cd = 0, morison_cm = 0, viscous_cd = 0, viscous_cm = 0, impulse_cd = 0, impulse_cm = 0;
  double nu = 0, dt = 0, core = 0;
  std::size_t blobs_end = 0;     // mean over seeds
  std::size_t sheets_end = 0;    // mean over seeds (the sheet layer)
  double budget_residual = 0;    // largest |residual| over seeds (U D)
  double seconds = 0;
};

OscillatingCylinderResult runOscillatingCylinder(const OscillatingCylinderSpec& spec);

}  // namespace ssfsrvm::section::vortex
