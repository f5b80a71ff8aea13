#include "solver/section/body_motion.hpp"

#include <cmath>
#include <vector>

#include <Eigen/LU>

namespace ssfsrvm::section {

MotionHistory harmonicMotion(int mode, double amp, double omega, double tr) {
  return [=](double t) {
    double r = 1, dr = 0, ddr = 0;
    if (tr > 0 && t < tr) {
      const double q = M_PI / tr;
      r = 0.5 * (1 - std::cos(q * t));
      dr = 0.5 * q * std::sin(q * t);
      ddr = 0.5 * q * q * std::cos(q * t);
    }
    const double s = std::sin(omega * t), c = std::cos(omega * t);
    Kinematics k;
    k.x(mode) = amp * r * s;
    k.v(mode) = amp * (dr * s + r * omega * c);
    k.a(mode) = amp * (ddr * s + 2 * dr * omega * c - r * omega * omega * s);
    return k;
  };
}

Eigen::Vector3d freeAccelerations(const Eigen::Matrix3d& total, const Eigen::Vector3d& rhs, const FreeBody& body) {
  std::vector<int> fr;
  for (int k = 0; k < 3; ++k)
    if (body.free[static_cast<std::size_t>(k)]) fr.push_back(k);
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();
  if (fr.empty()) return acc;
  const auto n = static_cast<Eigen::Index>(fr.size());
  Eigen::MatrixXd S(n, n);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    b(i) = rhs(fr[static_cast<std::size_t>(i)]);
    for (Eigen::Index j = 0; j < n; ++j) S(i, j) = total(fr[static_cast<std::size_t>(i)], fr[static_cast<std::size_t>(j)]);
  }
  const Eigen::VectorXd a = S.partialPivLu().solve(b);
  for (Eigen::Index i = 0; i < n; ++i) acc(fr[static_cast<std::size_t>(i)]) = a(i);
  return acc;
}

}  // namespace ssfsrvm::section
