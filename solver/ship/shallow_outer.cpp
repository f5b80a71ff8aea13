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

double depthModesKernel(double x, double depth) {
  const double pi = std::numbers::pi, b = pi * std::abs(x) / depth;
  if (!(b > 0) || !std::isfinite(b)) throw InputError("finite-depth outer flow", "the modes' kernel needs x != 0 and a finite depth");
  double sum = 0;
  if (b >= 0.5) {
    for (int n = 1; n * b < 60; ++n) sum += std::cyl_bessel_k(0.0, n * b);  // K_0(z) < e^-z
    sum -= pi / (2 * b);
  } else {
    constexpr int kTerms = 200;
    const double two_pi = 2 * pi;
    double lattice = 0;
    for (int l = 1; l <= kTerms; ++l) lattice += 1 / std::hypot(b, two_pi * l) - 1 / (two_pi * l);
    // The tail -b^2 / (2 (2 pi)^3) sum_(l > N) l^-3, that sum 1 / (2 (N + 1/2)^2) to O(N^-4).
    lattice -= b * b / (4 * two_pi * two_pi * two_pi * (kTerms + 0.5) * (kTerms + 0.5));
    sum = 0.5 * (std::numbers::egamma + std::log(b / (2 * two_pi))) + pi * lattice;
  }
  return sum / (pi * depth);
}

namespace {

// int of K_s over [d - dx/2, d + dx/2], d > 0 (4-point Gauss-Legendre: K_s is smooth away from 0), or,
// for d = dx/2, over [0, dx] with s = dx t^2 (the ln s singularity becomes t ln t; 16 points).
double depthModesKernelIntegral(double d, double dx, double depth) {
  static constexpr double kX4[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  static constexpr double kW4[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  if (d > dx) {
    double sum = 0;
    for (int q = 0; q < 4; ++q) sum += kW4[q] * depthModesKernel(d + 0.5 * dx * kX4[q], depth);
    return 0.5 * dx * sum;
  }
  // Gauss-Legendre, 16 points on [0, 1] (nodes t_q, weights w_q) for the t-integral of 2 dx t K_s(dx t^2).
  static constexpr double kX16[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                                     0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
  static constexpr double kW16[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                                     0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};
  double sum = 0;
  for (int q = 0; q < 8; ++q)
    for (double sign : {-1.0, 1.0}) {
      const double t = 0.5 * (1 + sign * kX16[q]);
      sum += 0.5 * kW16[q] * 2 * dx * t * depthModesKernel(dx * t * t, depth);
    }
  return sum;
}

}  // namespace

std::vector<double> depthModesPressure(const std::vector<double>& x, const std::vector<double>& area, double depth) {
  const std::size_t n = x.size() - 1;
  const double dx = (x.back() - x.front()) / static_cast<double>(n), pi = std::numbers::pi;
  std::vector<double> slope(n);
  for (std::size_t j = 0; j < n; ++j) slope[j] = (area[j + 1] - area[j]) / (x[j + 1] - x[j]);
  // S' linear between the midpoints m_j (S' = 0 at m_-1 and m_n, beyond the ends): S'' constant on the
  // intervals [m_(c-1), m_c], c = 0 .. n. The interval c lies (c - i - 1/2) dx from m_i, centre to centre.
  std::vector<double> curvature(n + 1);
  for (std::size_t c = 0; c <= n; ++c) curvature[c] = ((c < n ? slope[c] : 0.0) - (c > 0 ? slope[c - 1] : 0.0)) / dx;
  // int of K_s over an interval whose centre is (m + 1/2) dx away, m = 0 .. n (even in the offset).
  std::vector<double> ks(n + 1);
  for (std::size_t m = 0; m <= n; ++m) ks[m] = depthModesKernelIntegral((static_cast<double>(m) + 0.5) * dx, dx, depth);
  const double reference = depth / (2 * pi);
  std::vector<double> p(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    // f.p. int S''(xi) / (2 pi |m_i - xi|) dxi (reference h / (2 pi)): the two intervals meeting at m_i
    // take ln(dx / reference) each.
    double finite_part = (curvature[i] + curvature[i + 1]) * std::log(dx / reference), smooth = 0;
    for (std::size_t c = 0; c <= n; ++c) {
      const double d = std::abs(static_cast<double>(c) - static_cast<double>(i) - 0.5);  // in cells
      smooth += curvature[c] * ks[static_cast<std::size_t>(d - 0.5)];
      if (c != i && c != i + 1) finite_part += curvature[c] * std::log((d + 0.5) / (d - 0.5));
    }
    p[i] = smooth + finite_part / (2 * pi);
  }
  return p;
}

ShallowWaterOuter shallowWaterOuter(const std::vector<double>& x, const std::vector<double>& area,
                                    const std::vector<double>& breadth, double speed, double depth, double gravity,
                                    double rho, bool depth_modes, bool planes_radiate) {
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
  const std::vector<double> modes = depth_modes ? depthModesPressure(x, area, depth) : std::vector<double>(n, 0.0);
  ShallowWaterOuter out;
  for (std::size_t i = 0; i < n; ++i) {
    const double slope = (area[i + 1] - area[i]) / (x[i + 1] - x[i]);
    double outer = k > 0 ? -q / (2 * std::numbers::pi * depth * std::sqrt(k)) * pv[i]
                               : -q * slope / (2 * depth * std::sqrt(-k));
    outer += q * modes[i];
    const double plane = planes_radiate ? -q * slope / (2 * depth * f) : 0.0;
    out.x.push_back(0.5 * (x[i] + x[i + 1]));
    out.force.push_back((outer - plane) * 0.5 * (breadth[i] + breadth[i + 1]));
  }
  return out;
}

}  // namespace ssfsrvm::ship
