#pragma once
// Loads on the body of a section and the mode decomposition of seed 000, eq. (3):
//   F_j = A_4j - sum_k A_jk acc_k      (j, k = 1 sway, 2 heave, 3 roll; per unit length)
// The acceleration potential phi_t (Tanizawa 1995; Koo & Kim 2004) is linear in the body
// accelerations: phi_t = phi_t0 + sum_k psi_k acc_k, where psi_k has normal derivative N_k on the
// body and psi_k = 0 on the free surface. Then A_jk = -rho oint_body psi_k N_j ds (N the body's
// normal into the fluid, N_3 = (r - c) x N the roll normal about the reference point c), the
// instantaneous (infinite-frequency) added mass, and A_4j holds all the rest: -rho phi_t0, the
// hydrostatic pressure -rho g z and, in the nonlinear mode, -rho |u|^2 / 2.
// Sign of roll as conventions.hpp: from +y toward +z (port up), counter-clockwise in (y, z).
#include <Eigen/Dense>
#include <array>
#include <vector>

#include "solver/section/cauchy_solver.hpp"

namespace ssfsrvm::section {

using Vec3d = Eigen::Vector3d;
using Mat3d = Eigen::Matrix3d;

// Stream function at p of the rigid-body velocity field: velocity v = (v_y, v_z) of the reference
// point c and roll rate omega (psi = v_y (z - z_c) - v_z (y - y_c) - omega |p - c|^2 / 2).
double rigidStreamFunction(cplx p, cplx c, const Vec3d& velocity);

// oint_body value * N_k ds for a piecewise linear nodal `value` (indexed by domain node), k = 1..3,
// exact on the polygon.
Vec3d bodyIntegral(const Domain& d, const std::vector<double>& value, cplx c);

// Loads of the quadratic Bernoulli pressure p_q = -rho |u|^2 / 2 on the body: rho oint |u|^2 / 2 N_k ds.
// f = phi + i psi at the domain nodes (the boundary solution: phi solved, psi the known normal flux on
// the body), so on each body panel df/dz = (f_b - f_a) / (z_b - z_a) is the conjugate velocity at its
// midpoint with both parts, tangential d phi / ds and normal d psi / ds; w_ext (empty: none) adds an
// external field's conjugate velocity at the panel midpoints (bodyPanelMidpoints). The pressure is
// taken constant on each panel (its midpoint value), so a corner node's singular velocity is never
// evaluated (solver/section/README.md, "Squat").
Vec3d quadraticPressureLoads(const Domain& d, const std::vector<cplx>& f, cplx c, double rho,
                             const std::vector<cplx>& w_ext = {});
std::vector<cplx> bodyPanelMidpoints(const Domain& d);

// Pressure loads -oint p N_k ds on a chain of points from the starboard to the port waterline
// (fluid below and outside), p linear between points.
Vec3d chainPressureLoads(const std::vector<cplx>& chain, const std::vector<double>& p, cplx c);

// Hydrostatic loads (per unit length, about c) of the still-water pressure -rho g z on the wetted part
// of a closed section in its present position: the buoyancy force and its moment.
Vec3d hydrostaticLoads(const Contour& loop, cplx c, double rho, double g);

// The three mode problems on a factorised domain (unit sway, heave, roll about c: psi their rigid stream
// function on the body, phi = 0 on the surface), solved side by side; f at every node of each.
std::array<std::vector<cplx>, 3> modeSolutions(const CauchySolver& solver, cplx c);
// A_jk (3 x 3) about c from those solutions: -rho int phi_k n_j ds over the body.
Mat3d addedMassFromModes(const Domain& d, const std::array<std::vector<cplx>, 3>& modes, cplx c, double rho);
// Both: A_jk of the factorised domain.
Mat3d addedMassMatrix(const CauchySolver& solver, cplx c, double rho);

}  // namespace ssfsrvm::section
