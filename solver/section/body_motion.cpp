#include "solver/section/body_motion.hpp"

#include <cmath>

namespace ssfsrvm::section {

MotionHistory harmonicMotion(int mode, double amp, double omega, double tr) {
  return [=](double t) {
    double r = 1, dr = 0, ddr = 0;
    if (tr > 0 && t < tr) {
      const double q = M_PI / tr;
      r = 0.5 * (1 - std::cos(q * t));
      dr = 0.5 * q * std::sin(q * t);
      ddr = 0.5 * q * q * std::cos(q * t);
    }
    const double s = std::sin(omega * t), c = std::cos(omega * t);
    Kinematics k;
    k.x(mode) = amp * r * s;
    k.v(mode) = amp * (dr * s + r * omega * c);
    k.a(mode) = amp * (ddr * s + 2 * dr * omega * c - r * omega * omega * s);
    return k;
  };
}

}  // namespace ssfsrvm::section
