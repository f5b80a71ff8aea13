#include "solver/ship/equation_of_motion.hpp"

#include <Eigen/LU>

namespace ssfsrvm::ship {

EquationOfMotion assemble(const RigidBody& body, const MotionState& state, const std::vector<StationLoads>& stations) {
  // Eq. (5): strip sums of the sectional coefficients.
  Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b_j4 = Eigen::Vector3d::Zero(), b_4k = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
  double b44 = 0, w44 = 0;
  for (const auto& s : stations) {
    b += s.added_mass * s.width;
    b_j4 += s.added_mass.col(Heave) * s.lever * s.width;           // B_j4 = sum A_j2 L dL
    b_4k += s.added_mass.row(Heave).transpose() * s.lever * s.width;  // B_4k = sum A_2k L dL
    b44 += s.added_mass(Heave, Heave) * s.lever * s.lever * s.width;
    w += s.rest * s.width;
    w44 += s.rest(Heave) * s.lever * s.width;
  }
  const double m = body.mass, xg = body.g.x(), yg = body.g.y(), zg = body.g.z();
  const double roll_rate = state.velocity(Roll), pitch_rate = state.velocity(Pitch);

  EquationOfMotion e;
  Eigen::Matrix4d& h = e.hydrodynamic_mass;
  h.setZero();
  h.topLeftCorner<3, 3>() = b;
  h.block<3, 1>(0, 3) = -b_j4;
  h.block<1, 3>(3, 0) = -b_4k.transpose();
  h(3, 3) = b44;
  // Eq. (1)'s rigid-body matrix in our symbols (paper x_g = our y, paper y_g = our z, chi_g = our x).
  Eigen::Matrix4d rigid;
  rigid << m, 0, -m * zg, 0,
           0, m, m * yg, -m * xg,
           -m * zg, m * yg, body.roll_inertia, -m * xg * yg,
           0, -m * xg, -m * xg * yg, body.pitch_inertia;
  e.matrix = rigid + h;
  e.hydrodynamic_rest = Eigen::Vector4d(w(Sway), w(Heave), w(Roll), -w44);
  const double g = body.gravity;
  e.rhs = e.hydrodynamic_rest +
          Eigen::Vector4d(m * yg * roll_rate * roll_rate,
                          m * zg * (roll_rate * roll_rate + pitch_rate * pitch_rate) - m * g,
                          -m * g * yg + m * yg * zg * pitch_rate * pitch_rate,
                          m * g * xg - m * xg * zg * roll_rate * roll_rate);
  return e;
}

Eigen::Vector4d solveAccelerations(const RigidBody& body, const MotionState& state,
                                   const std::vector<StationLoads>& stations) {
  const EquationOfMotion e = assemble(body, state, stations);
  return e.matrix.partialPivLu().solve(e.rhs);
}

Eigen::Vector3d stationMotion(const Eigen::Vector4d& body, double lever) {
  return {body(Sway), body(Heave) - lever * body(Pitch), body(Roll)};
}

}  // namespace ssfsrvm::ship
