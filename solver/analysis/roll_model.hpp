#pragma once
// The one-degree-of-freedom roll equation that the decay analyser fits and Ikeda's method feeds:
//   (I + A) phi'' + B1 phi' + B2 phi' |phi'| + C phi = 0,   C = rho g Vol GM,
// integrated from a release at rest. Used to draw the decay a damping estimate predicts (Ikeda's
// B1, B2) beside a simulated and a measured one, all read by the same analyser.
#include <vector>

namespace ssfsrvm::analysis {

struct RollModel {
  double inertia = 0;    // I + A, kg m^2
  double b1 = 0;         // N m s
  double b2 = 0;         // N m s^2
  double stiffness = 0;  // C, N m / rad
};

struct RollTrace {
  std::vector<double> t, phi, rate;  // s, rad, rad/s
};

// Release from phi0 at rest; samples every dt up to t_end (RK4, sub-steps of at most T0 / 2500).
RollTrace predictDecay(const RollModel& m, double phi0, double t_end, double dt);

}  // namespace ssfsrvm::analysis
