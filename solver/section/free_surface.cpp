#include "solver/section/free_surface.hpp"

#include <cmath>

namespace ssfsrvm::section {

double waveNumber(double omega, double h, double g) {
  const double k0 = omega * omega / g;
  double k = k0 > 0 ? std::max(k0, omega / std::sqrt(g * h)) : 0;
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(k * h);
    const double f = g * k * t - omega * omega;
    const double df = g * t + g * k * h * (1 - t * t);
    const double dk = f / df;
    k -= dk;
    if (std::abs(dk) < 1e-14 * k) break;
  }
  return k;
}

double groupVelocity(double omega, double h, double g) {
  const double k = waveNumber(omega, h, g);
  const double kh = std::min(k * h, 300.0);
  return 0.5 * omega / k * (1 + 2 * kh / std::sinh(2 * kh));
}

double Beach::at(double y, double L) const {
  if (length <= 0) return 0;
  const double x = (std::abs(y) - (L - length)) / length;
  return x > 0 ? strength * x * x : 0;
}

double PressurePatch::at(double y, double t) const {
  const double x = y - y0 - speed * t;
  if (std::abs(x) >= half_width) return 0;
  const double r = (ramp_time > 0 && t < ramp_time) ? 0.5 * (1 - std::cos(M_PI * t / ramp_time)) : 1.0;
  const double c = std::cos(0.5 * M_PI * x / half_width);
  return amplitude * r * (omega > 0 ? std::sin(omega * t) : 1.0) * c * c;
}

void smooth5(std::vector<double>& v, bool mirror_ends) {
  const std::size_t n = v.size();
  if (n < 5) return;
  if (mirror_ends) {
    // Even reflection about both end points (a vertical wall: d/dy of eta and phi vanish there).
    auto at = [&](long i) {
      const long m = static_cast<long>(n) - 1;
      if (i < 0) i = -i;
      if (i > m) i = 2 * m - i;
      return v[static_cast<std::size_t>(i)];
    };
    std::vector<double> o(n);
    for (long i = 0; i < static_cast<long>(n); ++i)
      o[static_cast<std::size_t>(i)] = (-at(i - 2) + 4 * at(i - 1) + 10 * at(i) + 4 * at(i + 1) - at(i + 2)) / 16;
    v = o;
    return;
  }
  std::vector<double> o = v;
  for (std::size_t i = 2; i + 2 < n; ++i)
    o[i] = (-v[i - 2] + 4 * v[i - 1] + 10 * v[i] + 4 * v[i + 1] - v[i + 2]) / 16;
  o[1] = 0.25 * (v[0] + 2 * v[1] + v[2]);
  o[n - 2] = 0.25 * (v[n - 3] + 2 * v[n - 2] + v[n - 1]);
  v = o;
}

}  // namespace ssfsrvm::section
