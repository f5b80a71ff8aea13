#include "solver/section/vortex/cylinder.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "solver/common/error.hpp"

namespace ssfsrvm::section::vortex {

CylinderResult runImpulsiveCylinder(const CylinderSpec& c) {
  if (!(c.re > 0)) throw InputError("--re", fmt::format("must be positive ({})", c.re));
  if (!(c.t_end > c.window)) throw InputError("--t-end", fmt::format("must exceed the window {} ({})", c.window, c.t_end));
  if (c.seeds < 1) throw InputError("--seeds", fmt::format("must be >= 1 ({})", c.seeds));
  const auto start = std::chrono::steady_clock::now();
  CylinderResult r;
  r.nu = 2.0 / c.re;
  // Defaults: the resolution every KL95 figure and test was measured at (solver/section/README.md): 256
  // panels, dt 0.04 R/U (the walk length sqrt(2 nu dt) 0.7 of a panel at Re 550).
  r.panels = c.panels > 0 ? c.panels : 256;
  r.dt = c.dt > 0 ? c.dt : 0.04;
  MappedRvmSpec s;
  s.radius = 1;
  s.panels = r.panels;
  s.nu = r.nu;
  s.dt = r.dt;
  s.core = c.core;
  s.wall_sheets = c.wall_sheets;
  if (!(c.sheet_walks > 0)) throw InputError("sheet thickness", fmt::format("must be a positive number of walk lengths ({})", c.sheet_walks));
  s.sheet_thickness = c.sheet_walks * std::sqrt(2 * r.nu * r.dt);
  const int steps = static_cast<int>(std::lround(c.t_end / r.dt));
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * c.window / r.dt)));
  for (double T = c.t_step; T + half * r.dt <= c.t_end + 1e-9; T += c.t_step) r.T.push_back(T);
  std::vector<std::vector<double>> cd(r.T.size()), cdv(r.T.size()), cdl(r.T.size());
  double blobs = 0, sheets = 0;
  for (int k = 0; k < c.seeds; ++k) {
    s.seed = c.first_seed + static_cast<std::uint64_t>(k);
    MappedRvm m(s);
    r.core = m.core();
    std::vector<double> ix{0.0}, fv, fl;  // fv[n], fl[n]: the vortex force and the Lamb sum at t = n dt (after step n + 1's creation)
    for (int n = 0; n < steps; ++n) {
      m.step(cplx(-1, 0), cplx(-1, 0));
      ix.push_back(m.impulse().real());
      fv.push_back(m.vortexForce().real());
      fl.push_back(m.vortexLamb().real());
    }
    for (std::size_t g = 0; g < r.T.size(); ++g) {
      const int n = static_cast<int>(std::lround(r.T[g] / r.dt));
      const int a = std::max(0, n - half), b = std::min(steps, n + half);
      // Least-squares slope of I_x over the window (less noisy than the end points' difference).
      double st = 0, si = 0, stt = 0, sti = 0;
      const double cnt = b - a + 1;
      for (int q = a; q <= b; ++q) {
        const double tq = q * r.dt, iq = ix[static_cast<std::size_t>(q)];
        st += tq, si += iq, stt += tq * tq, sti += tq * iq;
      }
      cd[g].push_back(-(cnt * sti - st * si) / (cnt * stt - st * st));
      double f = 0, l = 0;
      for (int q = a; q < b; ++q) f += fv[static_cast<std::size_t>(q)], l += fl[static_cast<std::size_t>(q)];
      cdv[g].push_back(f / (b - a));
      cdl[g].push_back(l / (b - a));
    }
    blobs += static_cast<double>(m.size());
    sheets += static_cast<double>(m.sheetCount());
    r.sheet_thickness = m.sheetThickness();
    r.budget_residual = std::max(r.budget_residual, std::abs(m.budget().residual()));
    if (k == 0) r.created_abs = m.budget().created_abs;
  }
  auto meanStd = [](const std::vector<std::vector<double>>& per_t, std::vector<double>& mean_out, std::vector<double>& std_out) {
    for (const auto& v : per_t) {
      double mean = 0, var = 0;
      for (double x : v) mean += x;
      mean /= static_cast<double>(v.size());
      for (double x : v) var += (x - mean) * (x - mean);
      mean_out.push_back(mean);
      std_out.push_back(v.size() > 1 ? std::sqrt(var / static_cast<double>(v.size() - 1)) : 0.0);
    }
  };
  meanStd(cd, r.cd_mean, r.cd_std);
  meanStd(cdv, r.cd_vortex_mean, r.cd_vortex_std);
  std::vector<double> lamb_std;
  meanStd(cdl, r.cd_lamb_mean, lamb_std);
  r.blobs_end = static_cast<std::size_t>(blobs / c.seeds);
  r.sheets_end = static_cast<std::size_t>(sheets / c.seeds);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace ssfsrvm::section::vortex
