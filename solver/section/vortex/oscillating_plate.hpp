#pragma once
// A flat plate (a bilge keel alone) oscillating normal to itself in still fluid, by the random
// vortex method of mapped_rvm.hpp: x(t) = -A cos(omega t), V = A omega sin(omega t), KC = V0 T / c.
// The force on the plate F(t) = -rho dI*/dt - m_a dV/dt is fitted over the last `analysis` cycles to
// Morison's form F = -(rho c Cd |V| V / 2 + Ca m_a dV/dt) (least squares), which gives Cd. I* is the
// impulse without the jumps of the creations (new blobs one panel off the wall with their images):
// the form that equals the vortex force (solver/section/README.md); the full impulse's Cd, which
// carries that O(h / c) excess, is reported beside it (`cd_full_impulse`).
#include <cstdint>
#include <vector>

namespace ssfsrvm::section::vortex {

struct PlateSpec {
  double kc = 4;          // Keulegan-Carpenter number V0 T / c
  double beta = 2e4;      // frequency parameter c^2 / (nu T)
  double chord = 0.2;     // m
  double period = 2.0;    // s
  int cycles = 3, analysis = 2;
  int panels = 64;
  int steps_per_period = 0;  // 0: max(120, 30 KC) (the plate moves < 0.25 c per step... see README)
  int seeds = 2;
  std::uint64_t first_seed = 1;
};

struct PlateResult {
  double cd_mean = 0, cd_std = 0, ca_mean = 0;
  std::vector<double> cd;  // per seed
  double cd_full_impulse = 0, ca_full_impulse = 0;  // seed means, the full impulse
  double seconds = 0;
  std::size_t blobs_end = 0;
};

PlateResult runOscillatingPlate(const PlateSpec& spec);

}  // namespace ssfsrvm::section::vortex
