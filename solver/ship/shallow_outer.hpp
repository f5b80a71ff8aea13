#pragma once
// The 3-D outer flow that 2-D+t planes miss in shallow water: Tuck's (1966, J. Fluid Mech. 26:81-95,
// "Shallow-water flows past slender bodies") slender ship in water of depth h at the depth Froude
// number F = U / sqrt(g h).
//
// Matched expansions. Near the hull (the inner region, distances of the draft) the flow is the
// cross-flow of the planes. Far from it (distances of the length) it is depth-averaged and 2-D in
// (x, y): a line of sources of strength U S'(x) / h, S the immersed section area, with
// (1 - F^2) phi_xx + phi_yy = 0. Its longitudinal velocity at the hull gives a pressure uniform over a
// section, which the planes cannot carry:
//   F < 1:  p(x) = -rho U^2 / (2 pi h sqrt(1 - F^2)) PV int S'(xi) / (x - xi) dxi     (elliptic)
//   F > 1:  p(x) = -rho U^2 S'(x) / (2 h sqrt(F^2 - 1))                                  (hyperbolic)
// (x forward, S' = dS/dx; the midship suction of F < 1 is the squat). A plane does hold a far field of
// its own: the section's growth dS/dt = -U S'(x) sends long waves of height dS/dt / (2 c), c = sqrt(g h),
// to both sides, a pressure p_plane(x) = -rho U^2 S'(x) / (2 h F) at the hull (the F -> infinity limit
// of the hyperbolic one: each plane is a 1-D channel). The composite expansion replaces that common
// part by the 3-D one: the planes get the sectional heave force
//   f(x) = (p(x) - p_plane(x)) B(x)     (N/m, + up; B the waterline breadth, the horizontal projection
//                                        of a section on which a uniform pressure acts)
// from the calm-pose sections. A transom: the flow leaves it, the outer body continues with its area
// (no sink at the stern), as in Tuck & Taylor (1970) and Gourlay's transom-stern squat.
//
// Finite depth. Tuck's flow is the layer's depth-uniform mode alone, right where the hull's length
// scales are long against h. In x-Fourier space (a = |k| h) the source line's potential on the hull,
// less the 2-D channel flow a plane holds itself, is (U S')^ times
//   1 / (2 a sqrt(1 - F^2)) + Sigma(a),   Sigma(a) = sum_(n >= 1) [1 / sqrt(a^2 + n^2 pi^2) - 1 / (n pi)],
// the second the layer's modes cos(n pi z / h) under a rigid lid (their free-surface correction is
// O(F^2 a^2)): O(a^2) where h << L (the DTC at h/T 1.2); as h -> infinity the two tend to
// (ln(2 pi / a) - gamma) / pi, the deep-water slender body (the finite-part 1 / (2 pi |x|) kernel of S'').
// In x, Sigma is the kernel K(x) = f.p. 1 / (2 pi |x|) (reference length h / (2 pi)) + K_s(x),
//   K_s(x) = (1 / (pi h)) sum_(n >= 1) K_0(n pi |x| / h) - 1 / (2 pi |x|)     (log-singular, integrable),
// and its pressure p = rho U^2 int S''(xi) K(x - xi) dxi is added to Tuck's (depthModesPressure):
// one outer flow from very shallow to deep water at low Froude number.
#include <vector>

namespace ssfsrvm::ship {

struct ShallowWaterOuter {
  std::vector<double> x;      // m, section positions (translating frame, ascending, uniform)
  std::vector<double> force;  // N/m, f(x) above at those positions
  // Linear between the positions; zero outside them.
  double at(double xq) const;
  bool empty() const { return x.empty(); }
};

// Longitudinal perturbation factor PV int S'(xi) / (x - xi) dxi (m) at the cell midpoints of a uniform
// grid x_0 < ... < x_n, S' piecewise constant on the cells (exact for that S'): the integral of each
// cell is S'_j ln |x - x_j| / |x - x_(j+1)|. Returns n values.
std::vector<double> principalValueAtMidpoints(const std::vector<double>& x, const std::vector<double>& area);

// K_s(x) above (1/m), x != 0: with b = pi |x| / h the Bessel series for b >= 0.5, else its Poisson sum
//   sum_(n >= 1) K_0(n b) - pi / (2 b) = (gamma + ln(b / (4 pi))) / 2 + pi sum_(l >= 1) [1 / sqrt(b^2 + (2 pi l)^2) - 1 / (2 pi l)].
double depthModesKernel(double x, double depth);

// The modes' pressure over rho U^2 (dimensionless) at the midpoints of the uniform grid x: the kernel
// against S'' with S' linear between the midpoints (S' = 0 beyond the ends), the finite part in closed
// form, K_s by Gauss quadrature. Returns n values.
std::vector<double> depthModesPressure(const std::vector<double>& x, const std::vector<double>& area, double depth);

// The outer-flow heave force per length at the midpoints of the grid x (area S and breadth B at its
// nodes, calm pose; depth_modes false: Tuck's depth-averaged flow alone; planes_radiate false: planes
// without a free surface, which hold no far field of their own, so p_plane is not subtracted); InputError when |1 - F^2| < 0.05 (the linear outer flow is singular at F = 1).
ShallowWaterOuter shallowWaterOuter(const std::vector<double>& x, const std::vector<double>& area,
                                    const std::vector<double>& breadth, double speed, double depth, double gravity,
                                    double rho, bool depth_modes = true, bool planes_radiate = true);

}  // namespace ssfsrvm::ship
