#include "solver/analysis/roll_model.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "solver/common/error.hpp"

namespace ssfsrvm::analysis {

RollTrace predictDecay(const RollModel& m, double phi0, double t_end, double dt) {
  if (!(m.inertia > 0) || !(m.stiffness > 0))
    throw InputError("roll model", fmt::format("inertia ({} kg m^2) and stiffness ({} N m) must be positive",
                                               m.inertia, m.stiffness));
  if (!(dt > 0) || !(t_end > 0)) throw InputError("roll model", "time step and end time must be positive");
  if (m.b1 < 0 || m.b2 < 0) throw InputError("roll model", "negative damping would not decay");
  auto acc = [&](double x, double v) { return -(m.b1 * v + m.b2 * v * std::abs(v) + m.stiffness * x) / m.inertia; };
  RollTrace r;
  double x = phi0, v = 0;
  // RK4 sub-steps of at most T0 / 2500: the truncation error is then far below any analyser's noise.
  const double t0 = 2 * M_PI * std::sqrt(m.inertia / m.stiffness);
  const int sub = std::max(1, static_cast<int>(std::ceil(dt / (t0 / 2500))));
  const double h = dt / sub;
  const auto n = static_cast<long>(std::floor(t_end / dt + 1e-9));
  for (long k = 0; k <= n; ++k) {
    r.t.push_back(static_cast<double>(k) * dt), r.phi.push_back(x), r.rate.push_back(v);
    for (int s = 0; s < sub; ++s) {
      const double k1x = v, k1v = acc(x, v);
      const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
      x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
  }
  return r;
}

}  // namespace ssfsrvm::analysis
