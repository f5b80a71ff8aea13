#include "solver/ship/shallow_outer.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "solver/common/error.hpp"

namespace ssfsrvm::ship {

double ShallowWaterOuter::at(double xq) const {
  if (x.size() < 2 || xq < x.front() || xq > x.back()) return 0;
  const double h = (x.back() - x.front()) / static_cast<double>(x.size() - 1);
  const std::size_t i = std::min(x.size() - 2, static_cast<std::size_t>((xq - x.front()) / h));
  const double w = (xq - x[i]) / (x[i + 1] - x[i]);
  return (1 - w) * force[i] + w * force[i + 1];
}

std::vector<double> principalValueAtMidpoints(const std::vector<double>& x, const std::vector<double>& area) {
  const std::size_t n = x.size() - 1;
  std::vector<double> slope(n), pv(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) slope[j] = (area[j + 1] - area[j]) / (x[j + 1] - x[j]);
  for (std::size_t i = 0; i < n; ++i) {
    const double xm = 0.5 * (x[i] + x[i + 1]);
    for (std::size_t j = 0; j < n; ++j) pv[i] += slope[j] * std::log(std::abs(xm - x[j]) / std::abs(xm - x[j + 1]));
  }
  return pv;
}

ShallowWaterOuter shallowWaterOuter(const std::vector<double>& x, const std::vector<double>& area,
                                    const std::vector<double>& breadth, double speed, double depth, double gravity,
                                    double rho) {
  if (x.size() < 3 || area.size() != x.size() || breadth.size() != x.size())
    throw InputError("shallow-water outer flow", "needs at least 3 sections with an area and a breadth each");
  if (!(speed > 0) || !(depth > 0)) throw InputError("shallow-water outer flow", "needs a forward speed and a finite depth");
  const double f = speed / std::sqrt(gravity * depth), k = 1 - f * f;
  if (std::abs(k) < 0.05)
    throw InputError("fluid.depth", fmt::format("depth Froude number {:.3f}: within 0.05 of 1 in F^2 the linear outer flow is "
                                                "singular (Tuck 1966); no outer-flow correction there",
                                                f));
  const std::size_t n = x.size() - 1;
  const double q = rho * speed * speed;
  const std::vector<double> pv = principalValueAtMidpoints(x, area);
  ShallowWaterOuter out;
  for (std::size_t i = 0; i < n; ++i) {
    const double slope = (area[i + 1] - area[i]) / (x[i + 1] - x[i]);
    const double outer = k > 0 ? -q / (2 * std::numbers::pi * depth * std::sqrt(k)) * pv[i]
                               : -q * slope / (2 * depth * std::sqrt(-k));
    const double plane = -q * slope / (2 * depth * f);
    out.x.push_back(0.5 * (x[i] + x[i + 1]));
    out.force.push_back((outer - plane) * 0.5 * (breadth[i] + breadth[i + 1]));
  }
  return out;
}

}  // namespace ssfsrvm::ship
