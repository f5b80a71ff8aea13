#pragma once
// Dutsch et al. (1998) fig. 10 (Re 100, KC 5: in-line force over one periodic cycle, digitised,
// ../shared/data/experiments/oscillating_cylinder_Dutsch1998/Dutsch1998-fig10.csv: t/T and
// F / (rho U^2 D), so Cd = column 2 / 0.5, SOURCES.md) against a phase-binned Cd(t/T) of
// oscillating_cylinder.hpp. The phases agree: at t/T = 0 the cylinder moves at -U (x = -A sin wt).
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "solver/section/vortex/oscillating_cylinder.hpp"

namespace ssfsrvm::section::vortex::test {

struct DutschComparison {
  double amplitude = 0;     // max |Cd| of the data
  double max_error = 0;     // max |Cd sim - Cd data| over the data points
  double rms_error = 0;
  double max_error_at = 0;  // t/T of the largest error
  double sim_amplitude = 0; // max |Cd| of the simulation's bins
  std::size_t points = 0;
};

inline std::vector<std::array<double, 2>> readDutschFig10(const std::filesystem::path& file) {
  std::vector<std::array<double, 2>> d;
  std::ifstream in(file);
  double t, f;
  while (in >> t >> f) d.push_back({t, f / 0.5});
  return d;
}

// Periodic linear interpolation of the bins at phase x.
inline double binnedAt(const OscillatingCylinderResult& r, double x) {
  const std::size_t n = r.phase.size();
  x -= std::floor(x);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t k = (j + 1) % n;
    const double a = r.phase[j], b = k == 0 ? r.phase[0] + 1 : r.phase[k];
    double xx = x;
    if (xx < r.phase[0]) xx += 1;
    if (xx >= a && xx <= b) return r.cd[j] + (xx - a) / (b - a) * (r.cd[k] - r.cd[j]);
  }
  return r.cd.back();
}

inline DutschComparison compareWithDutsch(const OscillatingCylinderResult& r, const std::vector<std::array<double, 2>>& data) {
  DutschComparison c;
  for (const auto& p : data) c.amplitude = std::max(c.amplitude, std::abs(p[1]));
  for (double v : r.cd) c.sim_amplitude = std::max(c.sim_amplitude, std::abs(v));
  double s2 = 0;
  for (const auto& p : data) {
    const double e = std::abs(binnedAt(r, p[0]) - p[1]);
    if (e > c.max_error) c.max_error = e, c.max_error_at = p[0];
    s2 += e * e;
  }
  c.points = data.size();
  c.rms_error = data.empty() ? 0 : std::sqrt(s2 / static_cast<double>(data.size()));
  return c;
}

}  // namespace ssfsrvm::section::vortex::test
