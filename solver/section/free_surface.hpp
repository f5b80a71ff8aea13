#pragma once
// Free-surface conditions of the section flow: wave physics helpers, numerical beaches, the
// applied pressure patch, smoothing.
//
// Kinematic and dynamic conditions with beach damping nu(y) on both (Cointe 1989):
//   linear (on z = 0):  eta_t = v - nu eta,        phi_t = -g eta - nu phi - p_a / rho
//   nonlinear (MEL):    D r / Dt = u - nu (r - r0), D phi / Dt = |u|^2 / 2 - g z - nu phi - p_a / rho
// The nonlinear mode (markers moving with the fluid, regridding, smoothing) is declared for the
// interface but not implemented yet (SectionFlow throws for it).
#include <vector>

namespace ssfsrvm::section {

enum class SurfaceModel { Linear, Nonlinear };

// Wave number of the finite-depth dispersion relation omega^2 = g k tanh(k h) (Newton).
double waveNumber(double omega, double depth, double g);
// Group velocity (omega / 2k) (1 + 2 k h / sinh(2 k h)).
double groupVelocity(double omega, double depth, double g);

// Absorbing zones at both ends of the tank, from |y| = L - length to the walls at |y| = L:
// nu = strength * x^2, x = (|y| - (L - length)) / length in [0, 1].
struct Beach {
  double length = 0;    // m, 0: no beach
  double strength = 0;  // 1/s
  bool damp_elevation = true;  // also damp the kinematic condition (false: the potential only)
  double at(double y, double half_length) const;
};

// Applied surface pressure (the wave maker of the beam-sea cases): an oscillating patch
//   p_a = P ramp(t) sin(omega t) cos^2(pi (y - y0 - U t) / (2 b))   for |y - y0 - U t| < b,
// ramp(t) = (1 - cos(pi t / t_ramp)) / 2 until t_ramp.
struct PressurePatch {
  double amplitude = 0;   // Pa
  double omega = 0;       // rad/s (0: a steady patch)
  double y0 = 0;          // m, centre at t = 0
  double half_width = 0;  // m
  double speed = 0;       // m/s, a moving patch
  double ramp_time = 0;   // s
  double at(double y, double t) const;
};

// 5-point smoothing of a chain (Longuet-Higgins & Cokelet 1976) for equally spaced markers. Ends
// at a body: 3-point next to the ends, ends untouched. mirror_ends (ends on vertical walls): even
// reflection about the ends, which keeps the trapezoidal sum (the fluid volume) unchanged.
void smooth5(std::vector<double>& v, bool mirror_ends = false);

}  // namespace ssfsrvm::section
