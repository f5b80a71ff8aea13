#include "solver/section/vortex/oscillating_cylinder.hpp"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "solver/common/error.hpp"
#include "solver/section/vortex/mapped_rvm.hpp"

namespace ssfsrvm::section::vortex {

namespace {
struct MorisonFit {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  int row = 0;
  explicit MorisonFit(int rows) : A(rows, 2), b(rows) {}
  // F = -(rho D Cd |V| V / 2 + Cm rho pi D^2 / 4 dV/dt), rho = D = 1.
  void add(double v, double a, double f) {
    A(row, 0) = -0.5 * std::abs(v) * v;
    A(row, 1) = -std::numbers::pi / 4 * a;
    b(row++) = f;
  }
  Eigen::Vector2d solve() const { return A.colPivHouseholderQr().solve(b); }
};

void meanAndSpread(const std::vector<std::vector<double>>& per_seed, std::vector<double>& mean, std::vector<double>& spread) {
  const std::size_t seeds = per_seed.size(), bins = per_seed.front().size();
  mean.assign(bins, 0.0), spread.assign(bins, 0.0);
  for (std::size_t j = 0; j < bins; ++j) {
    for (const auto& v : per_seed) mean[j] += v[j] / static_cast<double>(seeds);
    double var = 0;
    for (const auto& v : per_seed) var += (v[j] - mean[j]) * (v[j] - mean[j]);
    spread[j] = seeds > 1 ? std::sqrt(var / static_cast<double>(seeds - 1)) : 0.0;
  }
}
}  // namespace

OscillatingCylinderResult runOscillatingCylinder(const OscillatingCylinderSpec& p) {
  if (!(p.re > 0)) throw InputError("--re", fmt::format("must be positive ({})", p.re));
  if (!(p.kc > 0)) throw InputError("--kc", fmt::format("must be positive ({})", p.kc));
  if (p.panels < 8 || p.panels % 2) throw InputError("--panels", fmt::format("must be even and at least 8 ({})", p.panels));
  if (p.steps_per_period < 8) throw InputError("--steps-per-period", fmt::format("must be at least 8 ({})", p.steps_per_period));
  if (p.analysis < 1 || p.analysis >= p.cycles)
    throw InputError("--cycles", fmt::format("need more cycles ({}) than analysed ones ({}, at least 1)", p.cycles, p.analysis));
  if (p.seeds < 1) throw InputError("--seeds", fmt::format("must be >= 1 ({})", p.seeds));
  if (p.bins < 1 || p.steps_per_period % p.bins)
    throw InputError("--bins", fmt::format("must divide the steps per period {} ({})", p.steps_per_period, p.bins));
  if (!(p.window > 0) || p.window > 0.5) throw InputError("--window", fmt::format("must be in (0, 0.5] periods ({})", p.window));
  const auto start = std::chrono::steady_clock::now();
  const double pi = std::numbers::pi, D = 1, U = 1, rho = 1;
  const double period = p.kc * D / U, omega = 2 * pi / period;
  const int spp = p.steps_per_period, per_bin = spp / p.bins;
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * p.window * spp)));
  MappedRvmSpec s;
  s.shape = MappedShape::Circle;
  s.radius = D / 2;
  s.panels = p.panels;
  s.nu = U * D / p.re;
  s.dt = period / spp;
  s.wall_sheets = p.wall_sheets;
  if (!(p.sheet_walks > 0)) throw InputError("sheet thickness", fmt::format("must be a positive number of walk lengths ({})", p.sheet_walks));
  s.sheet_thickness = p.sheet_walks * std::sqrt(2 * s.nu * s.dt);
  OscillatingCylinderResult r;
  r.nu = s.nu, r.dt = s.dt;
  auto vel = [&](double t) { return -U * std::cos(omega * t); };
  auto acc = [&](double t) { return U * omega * std::sin(omega * t); };
  const double q = 0.5 * rho * U * U * D;  // Cd = F / q
  const auto seeds = static_cast<std::size_t>(p.seeds), bins = static_cast<std::size_t>(p.bins);
  std::vector<std::vector<double>> seed_cd(seeds, std::vector<double>(bins, 0.0)), seed_vortex = seed_cd;
  std::vector<double> impulse_sum(bins, 0.0);
  // The slope window must lie inside the run: the last analysed steps end `half` steps early.
  const int steps = p.cycles * spp + half, first = (p.cycles - p.analysis) * spp, last = p.cycles * spp;
  const int rows = p.seeds * (last - first);
  MorisonFit fit(rows), fit_vortex(rows), fit_viscous(rows);
  double blobs = 0, sheets = 0;
  for (std::size_t k = 0; k < seeds; ++k) {
    s.seed = p.first_seed + k;
    MappedRvm m(s);
    r.core = m.core();
    const double ma = m.addedMass(rho, true);
    std::vector<double> istar{0.0};  // I*_x at the step ends
    double jumps = 0;
    for (int n = 0; n < steps; ++n) {
      const double t = n * s.dt;
      const double i0 = m.impulse().real();
      m.step({vel(t), 0}, {vel(t + s.dt), 0});
      jumps += m.creationImpulse().real();
      istar.push_back(m.impulse().real() - jumps);
      if (n < first || n >= last) continue;
      const auto bin = static_cast<std::size_t>((n % spp) / per_bin);
      // The vortex force at t (the state after this step's creation), with the exact acceleration.
      const double f_vortex = rho * m.vortexForce().real() - ma * acc(t);
      const double f_impulse = -rho * (m.impulse().real() - i0) / s.dt - ma * (vel(t + s.dt) - vel(t)) / s.dt;
      seed_vortex[k][bin] += f_vortex / q;
      impulse_sum[bin] += f_impulse / q;
      fit_vortex.add(vel(t), acc(t), f_vortex);
      fit_viscous.add(vel(t), acc(t), rho * m.vortexForceViscous().real());
    }
    for (int n = first; n < last; ++n) {
      // Least-squares slope of I* over steps n - half .. n + half, centred at t_n.
      double st = 0, si = 0, stt = 0, sti = 0;
      const int a = std::max(0, n - half), b = n + half;
      const double cnt = b - a + 1;
      for (int j = a; j <= b; ++j) {
        const double tj = j * s.dt, ij = istar[static_cast<std::size_t>(j)];
        st += tj, si += ij, stt += tj * tj, sti += tj * ij;
      }
      const double t = n * s.dt;
      const double f = -rho * (cnt * sti - st * si) / (cnt * stt - st * st) - ma * acc(t);
      seed_cd[k][static_cast<std::size_t>((n % spp) / per_bin)] += f / q;
      fit.add(vel(t), acc(t), f);
    }
    const double samples = p.analysis * per_bin;
    for (double& v : seed_cd[k]) v /= samples;
    for (double& v : seed_vortex[k]) v /= samples;
    blobs += static_cast<double>(m.size());
    sheets += static_cast<double>(m.sheetCount());
    r.budget_residual = std::max(r.budget_residual, std::abs(m.budget().residual()));
  }
  // Bins are centred on the mean phase of their steps (the forces are sampled at the step starts).
  for (int j = 0; j < p.bins; ++j) {
    r.phase.push_back((j * per_bin + 0.5 * (per_bin - 1)) / static_cast<double>(spp));
    r.cd_full_impulse.push_back(impulse_sum[static_cast<std::size_t>(j)] / (p.seeds * p.analysis * per_bin));
  }
  meanAndSpread(seed_cd, r.cd_impulse, r.cd_impulse_std);
  meanAndSpread(seed_vortex, r.cd, r.cd_std);
  const Eigen::Vector2d c = fit.solve(), cv = fit_vortex.solve(), cw = fit_viscous.solve();
  r.impulse_cd = c(0), r.impulse_cm = c(1), r.morison_cd = cv(0), r.morison_cm = cv(1), r.viscous_cd = cw(0), r.viscous_cm = cw(1);
  r.blobs_end = static_cast<std::size_t>(blobs / p.seeds);
  r.sheets_end = static_cast<std::size_t>(sheets / p.seeds);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace ssfsrvm::section::vortex
