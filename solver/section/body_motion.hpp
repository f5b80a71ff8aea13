#pragma once
// Body motion of a section: three degrees of freedom of a reference point c (its mean position in
// the plane): sway (y), heave (z) and roll about c (positive port up, conventions.hpp).
#include <Eigen/Dense>
#include <array>
#include <complex>
#include <functional>

namespace ssfsrvm::section {

struct Kinematics {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  // displacement: m, m, rad
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  // velocity
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  // acceleration
};

// A prescribed motion: any time history.
using MotionHistory = std::function<Kinematics(double t)>;

// x_mode(t) = amplitude ramp(t) sin(omega t), ramp(t) = (1 - cos(pi t / t_ramp)) / 2 until t_ramp;
// mode 0 sway, 1 heave, 2 roll. Velocity and acceleration are the exact derivatives.
MotionHistory harmonicMotion(int mode, double amplitude, double omega, double ramp_time);

// A freely floating section: mass and roll inertia per unit length, centre of gravity = the
// reference point of the flow. Optional linear rig springs and dampers (e.g. the sway springs of a
// test rig); hydrostatic restoring is NOT one of them: it comes from the pressure on the body.
struct FreeBody {
  double mass = 0;     // kg/m
  double inertia = 0;  // kg m^2 / m, roll inertia about G
  std::array<bool, 3> free{true, true, true};  // a held DOF keeps its initial displacement
  Eigen::Matrix3d rig_stiffness = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d rig_damping = Eigen::Matrix3d::Zero();
};

// Accelerations of the body's free DOFs from total * acc = rhs restricted to them (total: mass plus
// added mass); held DOFs get zero.
Eigen::Vector3d freeAccelerations(const Eigen::Matrix3d& total, const Eigen::Vector3d& rhs, const FreeBody& body);

}  // namespace ssfsrvm::section
