#pragma once
// 2-D radiation of a symmetric ship section in deep water (linear potential flow, e^{-i omega t}):
// sway and roll added mass and damping by a source distribution on the wetted contour (Frank's
// close-fit method, Frank 1967, NSRDC report 2375), with the free-surface Green function
//   G = ln r - ln r' - 2 F(Y, Z) - 2 pi i e^{KZ} cos(KY),   K = omega^2 / g, Y = y - eta, Z = z + zeta,
//   F = PV int_0^inf e^{kZ} cos(kY) / (k - K) dk = Re[e^{Kw} E1(Kw)] - pi e^{KZ} sin(K|Y|), w = Z + i|Y|
// (Wehausen & Laitone 1960, section 13; the closed form was checked here against direct quadrature).
// Constant-strength straight panels; ln r and ln r' (the latter also carrying the wave part's
// logarithmic singularity at the free surface) are integrated exactly, the smooth rest by Gauss. Damping from the pressure integral, and independently from the far-field wave
// amplitudes (energy flux), which the tests compare.
#include <complex>
#include <vector>

#include "solver/geometry/mesh.hpp"

namespace ssfsrvm::analysis {

struct SectionRadiation {
  double a22 = 0, b22 = 0;  // sway: kg/m, kg/(m s)
  double a44 = 0, b44 = 0;  // roll about (0, z_axis): kg m, kg m / s (per unit length)
  double a24 = 0, b24 = 0;  // coupling (force from roll)
  double b22_far = 0, b44_far = 0;  // the same damping from the radiated waves
};

// port_half: the wetted port half contour from the keel on the centre plane (y = 0) to the
// waterline (z = 0), (y, z) with z < 0 below the surface. z_axis: height of the roll axis (z = -OG).
// panels_half: panels on the half contour (the contour is resampled by arc length).
SectionRadiation radiation2D(const std::vector<geometry::Vec2>& port_half, double omega, double z_axis,
                             double rho = 1000.0, double g = 9.81, int panels_half = 24);

// e^z E1(z) for complex z off the negative real axis or on it from above (principal branch).
std::complex<double> expE1(std::complex<double> z);

}  // namespace ssfsrvm::analysis
