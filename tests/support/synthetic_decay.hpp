#pragma once
// Synthetic roll decays with known linear and quadratic damping, for the analyser's tests.
#include <algorithm>
#include <cmath>

#include "solver/analysis/decay.hpp"

namespace ssfsrvm::test {

// phi'' + p1 phi' + p2 phi'|phi'| + w0^2 phi = 0 from rest at phi0, RK4 with a step far below the
// period (T/2500), sampled every `sample` seconds.
inline analysis::DecayRecord synthetic(double w0, double p1, double p2, double phi0, double duration, double sample = 0.01,
                      double t_lead = 0, double offset = 0) {
  auto f = [&](double p, double v) { return -p1 * v - p2 * v * std::abs(v) - w0 * w0 * p; };
  analysis::DecayRecord r;
  r.source = "synthetic";
  const int sub = std::max(1, static_cast<int>(std::ceil(sample / (2 * 3.14159265358979323846 / w0 / 2500))));
  const double h = sample / sub;
  double p = phi0, v = 0;
  // Lead-in: upright at rest, then heeled to phi0 by a half-cosine ramp over its last second.
  for (int k = 0; k * sample < t_lead - 1e-9; ++k) {
    const double t = k * sample, ramp = std::clamp((t - (t_lead - 1.0)) / 1.0, 0.0, 1.0);
    r.t.push_back(t);
    r.phi.push_back(offset + phi0 * 0.5 * (1 - std::cos(3.14159265358979323846 * ramp)));
  }
  const auto steps = static_cast<int>(duration / sample);
  for (int k = 0; k <= steps; ++k) {
    r.t.push_back(t_lead + k * sample);
    r.phi.push_back(offset + p);
    for (int s = 0; s < sub; ++s) {
      const double k1p = v, k1v = f(p, v);
      const double k2p = v + 0.5 * h * k1v, k2v = f(p + 0.5 * h * k1p, v + 0.5 * h * k1v);
      const double k3p = v + 0.5 * h * k2v, k3v = f(p + 0.5 * h * k2p, v + 0.5 * h * k2v);
      const double k4p = v + h * k3v, k4v = f(p + h * k3p, v + h * k3v);
      p += h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
  }
  return r;
}


}  // namespace ssfsrvm::test
