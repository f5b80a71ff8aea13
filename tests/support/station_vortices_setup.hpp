#pragma once
// The flow station's viscous set-up (flow_station.cpp) for benches and tests that step a section by hand:
// core = the mean body panel length of the section's domain (at least the walk length sqrt(2 nu dt)),
// the counter-vortex at the wetted centroid, field sums at the ship runs' tolerance 1e-6. The caller adds
// the population control, the surface band and the wall layer it wants.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "solver/section/section_flow.hpp"
#include "solver/section/vortex/station_vortices.hpp"

namespace ssfsrvm::section::test {

inline std::shared_ptr<vortex::StationVortices> stationVortices(const Contour& body, const FlowSpec& flow, double nu, double rho,
                                                                double dt, std::uint64_t seed) {
  const SectionFlow probe(&body, flow);
  const Domain& d = probe.domain();
  double len = 0;
  for (std::size_t k = 0; k + 1 < d.body.size(); ++k) len += std::abs(d.z[d.body[k + 1]] - d.z[d.body[k]]);
  const double core = std::max(len / static_cast<double>(d.body.size() - 1), std::sqrt(2 * nu * dt));
  auto vort = std::make_shared<vortex::StationVortices>(nu, core, rho, seed);
  vort->setCentre(vortex::wettedCentroid(body));
  vort->setFieldTolerance(1e-6);
  return vort;
}

}  // namespace ssfsrvm::section::test
