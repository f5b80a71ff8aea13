#include "solver/section/station_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "solver/common/checkpoint.hpp"

namespace ssfsrvm::section {

void StationModel::save(CheckpointWriter&) const {
  throw std::logic_error("this station model cannot be checkpointed (it does not implement StationModel::save)");
}
void StationModel::restore(CheckpointReader&) {
  throw std::logic_error("this station model cannot be checkpointed (it does not implement StationModel::restore)");
}

void saveContours(CheckpointWriter& w, const std::vector<Contour>& loops) {
  w.u64(loops.size());
  for (const auto& c : loops) {
    w.boolean(c.closed);
    w.u64(c.points.size());
    for (const auto& p : c.points) w.f64(p.x()), w.f64(p.y());
  }
}
std::vector<Contour> restoreContours(CheckpointReader& r) {
  std::vector<Contour> loops(r.count(10));
  for (auto& c : loops) {
    c.closed = r.boolean();
    c.points.resize(r.count(18));
    for (auto& p : c.points) {
      const double y = r.f64();
      p = geometry::Vec2(y, r.f64());
    }
  }
  return loops;
}
void saveLoads(CheckpointWriter& w, const SectionLoads& l) {
  w.matrix(l.added_mass);
  w.matrix(l.rest);
  w.matrix(l.viscous);
}
SectionLoads restoreLoads(CheckpointReader& r) {
  SectionLoads l;
  r.matrix(l.added_mass);
  r.matrix(l.rest);
  r.matrix(l.viscous);
  return l;
}

Kinematics StepMotion::at(double s) const {
  // Cubic Hermite on (x, v) at both ends; a is its second derivative.
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
  const double d00 = 6 * s * s - 6 * s, d10 = 3 * s * s - 4 * s + 1, d01 = -d00, d11 = 3 * s * s - 2 * s;
  const double e00 = 12 * s - 6, e10 = 6 * s - 4, e01 = -e00, e11 = 6 * s - 2;
  Kinematics k;
  k.x = h00 * start.x + h10 * dt * start.v + h01 * end.x + h11 * dt * end.v;
  if (dt > 0) {
    k.v = (d00 * start.x + d10 * dt * start.v + d01 * end.x + d11 * dt * end.v) / dt;
    k.a = (e00 * start.x + e10 * dt * start.v + e01 * end.x + e11 * dt * end.v) / (dt * dt);
  } else {
    k.v = start.v;
  }
  return k;
}

VorticityGrid vorticityOnGrid(const StationView& v, double y0, double y1, double z0, double z1, int ny, int nz) {
  VorticityGrid g;
  g.y0 = y0, g.z0 = z0, g.ny = std::max(ny, 1), g.nz = std::max(nz, 1);
  g.dy = (y1 - y0) / g.ny, g.dz = (z1 - z0) / g.nz;
  g.omega.assign(static_cast<std::size_t>(g.ny) * static_cast<std::size_t>(g.nz), 0.0f);
  const double s = v.core;
  if (!(s > 0) || g.dy <= 0 || g.dz <= 0) return g;
  const double s2 = s * s, pi = std::numbers::pi;
  // Gaussian: cut at 4 s (e^-16); algebraic: its tail ~ s^2 / r^4 is long, cut at 12 s (2e-5 of the peak).
  const double reach = v.kernel == BlobKernel::Gaussian ? 4 * s : 12 * s;
  for (const auto& b : v.blobs) {
    const int i0 = std::max(0, static_cast<int>(std::floor((b[0] - reach - y0) / g.dy)));
    const int i1 = std::min(g.ny - 1, static_cast<int>(std::floor((b[0] + reach - y0) / g.dy)));
    const int j0 = std::max(0, static_cast<int>(std::floor((b[1] - reach - z0) / g.dz)));
    const int j1 = std::min(g.nz - 1, static_cast<int>(std::floor((b[1] + reach - z0) / g.dz)));
    for (int j = j0; j <= j1; ++j) {
      const double dz = z0 + (j + 0.5) * g.dz - b[1];
      for (int i = i0; i <= i1; ++i) {
        const double dy = y0 + (i + 0.5) * g.dy - b[0];
        const double r2 = dy * dy + dz * dz;
        const double zeta = v.kernel == BlobKernel::Gaussian ? std::exp(-r2 / s2) / (pi * s2)
                                                             : s2 / (pi * (r2 + s2) * (r2 + s2));
        g.omega[static_cast<std::size_t>(j) * static_cast<std::size_t>(g.ny) + static_cast<std::size_t>(i)] +=
            static_cast<float>(b[2] * zeta);
      }
    }
  }
  return g;
}

}  // namespace ssfsrvm::section
