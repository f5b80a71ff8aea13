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

// The outer-flow heave force per length at the midpoints of the grid x (area S and breadth B at its
// nodes, calm pose); InputError when |1 - F^2| < 0.05 (the linear outer flow is singular at F = 1).
ShallowWaterOuter shallowWaterOuter(const std::vector<double>& x, const std::vector<double>& area,
                                    const std::vector<double>& breadth, double speed, double depth, double gravity,
                                    double rho);

}  // namespace ssfsrvm::ship
