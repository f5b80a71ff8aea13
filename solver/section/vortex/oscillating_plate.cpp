#include "solver/section/vortex/oscillating_plate.hpp"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "solver/common/error.hpp"
#include "solver/section/vortex/mapped_rvm.hpp"

namespace ssfsrvm::section::vortex {

PlateResult runOscillatingPlate(const PlateSpec& p) {
  if (!(p.kc > 0)) throw InputError("--kc", fmt::format("must be positive ({})", p.kc));
  if (!(p.beta > 0)) throw InputError("--beta", fmt::format("must be positive ({})", p.beta));
  if (p.analysis < 1 || p.analysis >= p.cycles)
    throw InputError("--cycles", fmt::format("need more cycles ({}) than analysed ones ({})", p.cycles, p.analysis));
  const auto start = std::chrono::steady_clock::now();
  const double pi = std::numbers::pi, rho = 1000;
  const double omega = 2 * pi / p.period, v0 = p.kc * p.chord / p.period;
  const int spp = p.steps_per_period > 0 ? p.steps_per_period : std::max(120, static_cast<int>(std::lround(30 * p.kc)));
  MappedRvmSpec s;
  s.shape = MappedShape::Plate;
  s.radius = p.chord / 4;
  s.panels = p.panels;
  s.nu = p.chord * p.chord / (p.beta * p.period);
  s.dt = p.period / spp;
  s.remove_beyond = 60;
  PlateResult r;
  double ca = 0;
  for (int k = 0; k < p.seeds; ++k) {
    s.seed = p.first_seed + static_cast<std::uint64_t>(k);
    MappedRvm m(s);
    const double ma = m.addedMass(rho, true);
    auto vel = [&](double t) { return v0 * std::sin(omega * t); };
    auto acc = [&](double t) { return v0 * omega * std::cos(omega * t); };
    const int steps = p.cycles * spp;
    std::vector<double> iy{m.impulse().imag()}, istar{m.impulse().imag()};
    double jumps = 0;
    for (int n = 0; n < steps; ++n) {
      m.step({0, vel(n * s.dt)}, {0, vel((n + 1) * s.dt)});
      jumps += m.creationImpulse().imag();
      iy.push_back(m.impulse().imag());
      istar.push_back(m.impulse().imag() - jumps);
    }
    // Force at step midpoints (central in time), over the analysed cycles.
    Eigen::MatrixXd A(p.analysis * spp, 2);
    Eigen::VectorXd b(p.analysis * spp), bfull(p.analysis * spp);
    int row = 0;
    for (int n = (p.cycles - p.analysis) * spp; n < steps; ++n, ++row) {
      const double t = (n + 0.5) * s.dt;
      const auto nn = static_cast<std::size_t>(n);
      const double f = -rho * (istar[nn + 1] - istar[nn]) / s.dt - ma * acc(t);
      bfull(row) = -rho * (iy[nn + 1] - iy[nn]) / s.dt - ma * acc(t);
      const double v = vel(t);
      A(row, 0) = -0.5 * rho * p.chord * std::abs(v) * v;
      A(row, 1) = -ma * acc(t);
      b(row) = f;
    }
    const Eigen::Vector2d c = A.colPivHouseholderQr().solve(b);
    r.cd.push_back(c(0));
    ca += c(1) / p.seeds;
    const Eigen::Vector2d cf = A.colPivHouseholderQr().solve(bfull);
    r.cd_full_impulse += cf(0) / p.seeds, r.ca_full_impulse += cf(1) / p.seeds;
    r.blobs_end += m.size() / static_cast<std::size_t>(p.seeds);
  }
  for (double c : r.cd) r.cd_mean += c / p.seeds;
  for (double c : r.cd) r.cd_std += (c - r.cd_mean) * (c - r.cd_mean);
  r.cd_std = p.seeds > 1 ? std::sqrt(r.cd_std / (p.seeds - 1)) : 0.0;
  r.ca_mean = ca;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace ssfsrvm::section::vortex
