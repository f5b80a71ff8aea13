#pragma once
// Shared by the default and validation forced-motion checks.
#include <cmath>
#include <fmt/format.h>

#include "solver/section/forced_motion.hpp"

namespace ssfsrvm::section::test {

// Forced motion of amplitude `amp` at the nondimensional frequency omega^2 b / g (b the half beam).
inline ForcedMotionResult forced(const Contour& body, int mode, double nondim_freq, double half_beam, double amp,
                                 ForcedMotionSpec s = {}) {
  s.mode = mode;
  s.amplitude = amp;
  s.period = 2 * M_PI / std::sqrt(nondim_freq * s.g / half_beam);
  s.smooth_every = 10;
  const ForcedMotionResult r = runForcedMotion(body, s);
  fmt::print("{} w2b/g {:.2f} (h {:.3f}): A {:.5g} (A_inf {:.5g}), B force {:.5g}, B energy {:.5g} ({:+.2f}%), "
             "wave amp {:.4g}/{:.4g}, reflection {:.1f}%/{:.1f}%, nodes {}\n",
             mode == 0 ? "sway " : mode == 1 ? "heave" : "roll ", nondim_freq, r.depth, r.added_mass(mode), r.a_inf(mode, mode),
             r.damping(mode), r.damping_energy, 100 * (r.damping_energy / r.damping(mode) - 1), r.wave_amplitude[0],
             r.wave_amplitude[1], 100 * r.reflection[0], 100 * r.reflection[1], r.nodes);
  return r;
}

}  // namespace ssfsrvm::section::test
