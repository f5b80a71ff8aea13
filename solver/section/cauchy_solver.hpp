#pragma once
// The complex boundary integral: Cauchy's formula for the complex potential f = phi + i psi on the
// closed boundary of the fluid (domain.hpp),
//   i alpha(z0) f(z0) = PV oint f(z) / (z - z0) dz,
// alpha the interior angle at z0. f is interpolated linearly between nodes (linear elements) and
// the element integrals are done in closed form, so any f = a + b z is reproduced exactly. The
// diagonal term i alpha - (singular parts) follows from that rigid-mode identity (f = 1), which
// spares computing angles at corners. Collocation at the nodes; at a node where phi is unknown the
// imaginary part of the equation is kept, where psi is unknown the real part (Vinje & Brevig 1981).
// The walls and bottom carry psi = C, one more unknown (the flux split between the two free
// surfaces); its equation is Cauchy's theorem oint f dz = 0 (imaginary part), a global condition.
//
// The matrix depends on the geometry only: it is factorised once (Eigen LU) and reused for every
// right-hand side — the flow, the acceleration potential and the three mode problems of one step.
// A solver that keeps being used (a station at zero speed: ~20 solves a step for thousands of steps)
// may form the unknowns' map from the known values, -A^-1 B (formKnownMap): a solve is then one
// matrix-vector product instead of a product and two triangular solves, the same solution to
// round-off but not to the bit, so the owner decides (a checkpointed run must form it at the same
// point of the run, e.g. right after construction).
#include <Eigen/Dense>
#include <utility>
#include <vector>

#include "solver/fast/treecode.hpp"
#include "solver/section/domain.hpp"

namespace ssfsrvm::section {

class CauchySolver {
public:
  explicit CauchySolver(const Domain& domain);

  // Boundary data: phi where it is known (free surface, intersections, wall corners) and psi where it
  // is known (body, intersections); on walls and wall corners psi = C + psi_known (the known part
  // is the external field's, zero without one). Other entries are ignored. Returns f at every node.
  std::vector<cplx> solve(const std::vector<double>& phi_known, const std::vector<double>& psi_known) const;

  // f and w = df/dz = u - i v at points inside the fluid, from the boundary values of a solution.
  cplx potentialAt(const std::vector<cplx>& f, cplx z0) const;
  cplx velocityAt(const std::vector<cplx>& f, cplx z0) const;
  // w at many points: tol = 0 the element sums above point by point; tol > 0 a treecode over the
  // elements (fast/treecode.hpp) with that relative tolerance, w = (1 / 2 pi i) sum_e k_e
  // log((z_b - z0) / (z_a - z0)), k_e = df/dz on the element (the integral by parts; the end terms
  // cancel round the closed boundary), near elements exactly, far cells by their moments.
  std::vector<cplx> velocityAt(const std::vector<cplx>& f, const std::vector<cplx>& z0, double tol) const;
  // The same for several solutions at the same points (e.g. the three mode potentials): the tree
  // over the points, the traversals and the near elements' logs and args (most of the cost) are
  // shared; out[s] is what velocityAt(*fs[s], z0, tol) gives, to the last bit.
  std::vector<std::vector<cplx>> velocityAt(const std::vector<const std::vector<cplx>*>& fs, const std::vector<cplx>& z0,
                                            double tol) const;

  const Domain& domain() const { return d_; }
  int unknowns() const { return static_cast<int>(lu_.rows()); }
  // Reciprocal condition number (L1 estimate) of the factorised matrix. The constructor throws
  // NumericalFault (common/error.hpp) when it is below kMinRcond: the solution would be round-off.
  double reciprocalCondition() const { return rcond_; }
  static constexpr double kMinRcond = 1e-12;
  // Forms -A^-1 B; every later solve uses it. Measured at 327 unknowns (bench_cauchy_velocity,
  // 2026-12-14): a solve 0.056 ms through the LU, 0.026 ms through the map; forming it 7.1 ms (~130
  // LU solves), which the faster solves repay after ~240 solves (~12 steps of a viscous station).
  void formKnownMap();
  bool hasKnownMap() const { return map_.size() > 0; }

private:
  Domain d_;
  std::vector<int> col_phi_, col_psi_;  // unknown index of phi / psi at each node, -1 if known
  int col_c_ = -1;                      // the wall constant, -1 without walls
  Eigen::MatrixXd b_phi_, b_psi_;       // coefficients of the known values in each equation (assembly)
  Eigen::MatrixXd b_known_;             // their nonzero columns side by side: one product per solve
  std::vector<std::pair<int, bool>> known_;  // node and psi (true) or phi of each column of b_known_
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  double rcond_ = 0;
  fast::SourceTree elements_;  // the boundary's elements (midpoint, half length) for velocityAt
  Eigen::MatrixXd map_;  // -A^-1 b_known_ once formKnownMap has run (b_known_ is then released)
};

}  // namespace ssfsrvm::section
