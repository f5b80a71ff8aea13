#pragma once
// The coupled 4-DOF equation of motion of the slender ship, seed 000 eq. (1)-(5).
//
// Symbols: the paper's translating frame O-chi-x-y is ours with chi = x (forward), the paper's
// lateral x = our y (port), the paper's vertical y = our z (up). Degrees of freedom of the body
// centre O^ (its reference point):
//   paper        code                      meaning
//   x_b          sway     (dof 0)          lateral displacement, m, +port
//   y_b          heave    (dof 1)          vertical displacement, m, +up
//   theta_b      roll     (dof 2)          rotation about +x, rad, +port side up (our heel)
//   gamma_b      pitch    (dof 3)          rotation about +y, rad, +bow down (our trim)
//   M_b          mass                      kg
//   I_chichi     roll_inertia              kg m^2 about the x axis through O^
//   I_xx         pitch_inertia             kg m^2 about the y axis through O^
//   (chi_g, x_g, y_g)  g (x, y, z)          O^ -> G, components in the translating frame
//   L_i          station.lever             m, station x minus O^'s x (+ forward)
//   Delta L      station.width             m, strip width
//   A_jk,i       station.added_mass(j,k)   j, k = sway, heave, roll (per unit length)
//   A_4k,i       station.rest(k)           all other sectional loads (per unit length)
//   B_jk, W_4j   assembled in solve()      eq. (5)
// A station at lever L sees sway x_b, heave y_b - L gamma_b and roll theta_b (eq. (3)), so a
// vertical sectional force F acts on pitch with the moment -L F about +y. With that sign,
// eq. (4) follows from eq. (1) and (3); eq. (2) prints the pitch sum with +L, which belongs to
// the opposite sign of L: the code follows eq. (4).
#include <Eigen/Core>
#include <vector>

namespace ssfsrvm::ship {

enum Dof { Sway = 0, Heave = 1, Roll = 2, Pitch = 3 };

struct RigidBody {
  double mass = 0;           // kg
  double roll_inertia = 0;   // kg m^2 about O^ (x axis)
  double pitch_inertia = 0;  // kg m^2 about O^ (y axis)
  Eigen::Vector3d g = Eigen::Vector3d::Zero();  // O^ -> G in the translating frame, m
  double gravity = 9.81;     // m/s^2
};

struct StationLoads {
  double lever = 0;  // m, L_i
  double width = 0;  // m, Delta L
  Eigen::Matrix3d added_mass = Eigen::Matrix3d::Zero();  // A_jk,i, per unit length
  Eigen::Vector3d rest = Eigen::Vector3d::Zero();        // A_4k,i, per unit length
};

struct MotionState {
  Eigen::Vector4d position = Eigen::Vector4d::Zero();  // sway, heave, roll, pitch
  Eigen::Vector4d velocity = Eigen::Vector4d::Zero();
};

// The assembled system of eq. (4): matrix * acceleration = rhs.
struct EquationOfMotion {
  Eigen::Matrix4d matrix;
  Eigen::Vector4d rhs;
  Eigen::Matrix4d hydrodynamic_mass;  // the B_jk part of the matrix (with the signs of eq. (4))
  Eigen::Vector4d hydrodynamic_rest;  // W_41, W_42, W_43, -W_44
};

EquationOfMotion assemble(const RigidBody& body, const MotionState& state, const std::vector<StationLoads>& stations);

// Body accelerations (sway, heave, roll, pitch) from eq. (4).
Eigen::Vector4d solveAccelerations(const RigidBody& body, const MotionState& state,
                                   const std::vector<StationLoads>& stations);

// What station i sees of the body motion (sway, heave, roll) at lever L: eq. (3)'s x, y, theta at O_i.
Eigen::Vector3d stationMotion(const Eigen::Vector4d& body, double lever);

}  // namespace ssfsrvm::ship
