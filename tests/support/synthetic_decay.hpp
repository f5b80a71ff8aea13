#pragma once
// Synthetic roll decays with known linear and quadratic damping, for the analyser's tests.
#include <algorithm>
#include <cmath>

#include "solver/analysis/decay.hpp"
#include "solver/analysis/roll_model.hpp"

namespace ssfsrvm::test {

// phi'' + p1 phi' + p2 phi'|phi'| + w0^2 phi = 0 from rest at phi0 (analysis::predictDecay with unit
// inertia), sampled every `sample` seconds, after an optional lead-in and with an optional offset.
inline analysis::DecayRecord synthetic(double w0, double p1, double p2, double phi0, double duration, double sample = 0.01,
                      double t_lead = 0, double offset = 0) {
  analysis::DecayRecord r;
  r.source = "synthetic";
  // Lead-in: upright at rest, then heeled to phi0 by a half-cosine ramp over its last second.
  for (int k = 0; k * sample < t_lead - 1e-9; ++k) {
    const double t = k * sample, ramp = std::clamp((t - (t_lead - 1.0)) / 1.0, 0.0, 1.0);
    r.t.push_back(t);
    r.phi.push_back(offset + phi0 * 0.5 * (1 - std::cos(3.14159265358979323846 * ramp)));
  }
  const analysis::RollTrace d = analysis::predictDecay({1.0, p1, p2, w0 * w0}, phi0, duration, sample);
  for (std::size_t k = 0; k < d.t.size(); ++k) {
    r.t.push_back(t_lead + d.t[k]);
    r.phi.push_back(offset + d.phi[k]);
  }
  return r;
}

}  // namespace ssfsrvm::test
