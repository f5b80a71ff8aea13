#pragma once
// Shared by the default and validation wave-maker checks.
#include <cmath>

#include "solver/section/forced_motion.hpp"

namespace ssfsrvm::section::test {


struct PatchResult {
  double k_measured = 0, k_theory = 0, amp_mean = 0, amp_spread = 0, reflection = 0;
};

// An oscillating patch of half width lambda / 4 at y = 0 radiates both ways; probes on the right from
// 1 to 3 wavelengths, the beach from 3.5 wavelengths over 2 wavelengths.
inline PatchResult runPatch(double depth_over_lambda, int ppw, double period = 1.2) {
  const double g = 9.81, omega = 2 * M_PI / period;
  // Depth from the target h / lambda: iterate on the dispersion relation.
  double lam = 2 * M_PI * g / (omega * omega), h = depth_over_lambda * lam;
  for (int i = 0; i < 50; ++i) lam = 2 * M_PI / waveNumber(omega, h = depth_over_lambda * lam, g);
  FlowSpec f;
  f.domain.depth = h;
  f.domain.half_length = 5.5 * lam;
  f.domain.fs_dx = lam / ppw;
  f.domain.closure_dx_max = std::max(f.domain.fs_dx, h / 12);
  f.beach = {2 * lam, omega};
  f.smooth_every = 10;
  PressurePatch p;
  p.amplitude = 10.0;  // Pa
  p.omega = omega;
  p.half_width = 0.25 * lam;
  p.ramp_time = 2 * period;
  f.patch = p;
  const SectionFlow flow(nullptr, f);
  std::vector<double> probes;
  for (double y = lam; y <= 3 * lam; y += lam / ppw) probes.push_back(y);
  const Record r = runPrescribed(flow, harmonicMotion(0, 0.0, omega, 0), 30 * period, period / 60, probes);
  std::vector<double> d, ph, amp;
  std::vector<cplx> eh;
  double prev = 0, unwrap = 0;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const auto [es, ec] = fourier(r.t, r.probe[i], omega, 6);
    const cplx e(ec, -es);
    double a = std::arg(e) + unwrap;
    if (i > 0 && a - prev > M_PI) unwrap -= 2 * M_PI, a -= 2 * M_PI;
    if (i > 0 && a - prev < -M_PI) unwrap += 2 * M_PI, a += 2 * M_PI;
    prev = a;
    d.push_back(r.probe_y[i]);
    ph.push_back(a);
    amp.push_back(std::abs(e));
    eh.push_back(e);
  }
  // Phase slope by linear regression: eta_hat ~ e^{-i k y} for a wave travelling to +y.
  double sy = 0, sp = 0, syy = 0, syp = 0;
  const double n = static_cast<double>(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) sy += d[i], sp += ph[i], syy += d[i] * d[i], syp += d[i] * ph[i];
  PatchResult res;
  res.k_measured = -(n * syp - sy * sp) / (n * syy - sy * sy);
  res.k_theory = waveNumber(omega, h, g);
  double mn = 1e300, mx = 0, sum = 0;
  for (double a : amp) mn = std::min(mn, a), mx = std::max(mx, a), sum += a;
  res.amp_mean = sum / n;
  res.amp_spread = (mx - mn) / res.amp_mean;
  const auto [aout, ain] = separateWaves(d, eh, res.k_measured);
  res.reflection = std::abs(ain) / std::abs(aout);
  return res;
}


}  // namespace ssfsrvm::section::test
