#include "solver/section/vortex/random_walk.hpp"

#include <cmath>
#include <numbers>

namespace ssfsrvm::section::vortex {

void RandomWalk::normal2(double& a, double& b) {
  // Uniforms in (0, 1] and [0, 1) from the top 53 bits.
  const double u1 = (static_cast<double>(gen_() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(gen_() >> 11) * 0x1.0p-53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  a = r * std::cos(2 * std::numbers::pi * u2);
  b = r * std::sin(2 * std::numbers::pi * u2);
  draws_ += 2;
}

}  // namespace ssfsrvm::section::vortex
