#include "solver/ship/quasi_static_station.hpp"

#include <algorithm>
#include <cmath>

#include "solver/common/checkpoint.hpp"
#include "solver/section/cauchy_solver.hpp"
#include "solver/section/domain.hpp"
#include "solver/section/loads.hpp"
#include "solver/section/shapes2d.hpp"

namespace ssfsrvm::ship {

using section::cplx;

namespace {
bool sameNodes(const std::vector<cplx>& a, const std::vector<cplx>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > 1e-10) return false;
  return true;
}
}  // namespace

void QuasiStaticStation::setSection(const std::vector<section::Contour>& loops, cplx ref) {
  const bool same = ref == ref_ && loops.size() == loops_.size() &&
                    std::equal(loops.begin(), loops.end(), loops_.begin(),
                               [](const auto& a, const auto& b) { return a.points == b.points; });
  loops_ = loops;
  ref_ = ref;
  if (same) return;  // a prismatic hull at speed: nothing to recompute
  a_.setZero();
  if (!spec_.added_mass) return;
  std::vector<std::vector<cplx>> domains;
  std::vector<section::Mat3d> parts;
  // The mode problems need one loop piercing the surface; others (a bulb alone, a dry end) add none.
  for (const auto& loop : loops_) {
    double zmin = INFINITY, zmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    for (const auto& p : loop.points)
      zmin = std::min(zmin, p.y()), zmax = std::max(zmax, p.y()), ymin = std::min(ymin, p.x()), ymax = std::max(ymax, p.x());
    if (!(zmin < 0 && zmax > 0) || loop.points.size() < 3) continue;
    // Walls and bottom far enough that the dipole far field (~1/r^2) of the modes has decayed.
    const double s = std::max(ymax - ymin, -zmin);
    section::DomainSpec d;
    d.half_length = 8 * s;
    d.depth = spec_.depth > 0 ? spec_.depth : 6 * s;
    d.body_panels = spec_.body_panels;
    d.fs_dx = s / 4;
    section::Domain dom = section::buildDomain(&loop, d);
    domains.push_back(dom.z);
    // The same boundary polygon as before (the body resampled onto the same nodes, e.g. a prismatic
    // hull cut at another x): the mode problems, and so A_jk, are the same.
    const std::size_t k = domains.size() - 1;
    if (k < domains_.size() && sameNodes(domains_[k], dom.z) && k < parts_.size()) {
      a_ += parts_[k];
      parts.push_back(parts_[k]);
      continue;
    }
    const section::CauchySolver solver(dom);
    parts.push_back(section::addedMassMatrix(solver, ref_, spec_.rho));
    a_ += parts.back();
  }
  domains_ = std::move(domains);
  parts_ = std::move(parts);
}

section::SectionLoads QuasiStaticStation::loads(double t, const section::Kinematics& k) {
  t_ = t;
  x_ = k.x;
  section::SectionLoads out;
  out.added_mass = a_;
  const section::Vec2 c(ref_.real(), ref_.imag());
  for (const auto& loop : loops_)
    out.rest += section::hydrostaticLoads(section::moved(loop, c, k.x(2), k.x(0), k.x(1)), ref_ + cplx(k.x(0), k.x(1)),
                                          spec_.rho, spec_.g);
  return out;
}

void QuasiStaticStation::advance(double t, double dt, const section::StepMotion& m) {
  t_ = t + dt;
  x_ = m.end.x;
}

section::StationView QuasiStaticStation::view() const {
  section::StationView v;
  v.id = id_;
  v.t = t_;
  const section::Vec2 c(ref_.real(), ref_.imag());
  for (const auto& loop : loops_) {
    auto& out = v.body.emplace_back();
    for (const auto& p : section::moved(loop, c, x_(2), x_(0), x_(1)).points) out.push_back({p.x(), p.y()});
  }
  return v;
}

void QuasiStaticStation::save(CheckpointWriter& w) const {
  w.tag("quasi-static-station");
  w.i64(id_);
  section::saveContours(w, loops_);
  w.f64(ref_.real()), w.f64(ref_.imag());
  w.matrix(a_);
  w.u64(domains_.size());
  for (const auto& d : domains_) {
    w.u64(d.size());
    for (const cplx& z : d) w.f64(z.real()), w.f64(z.imag());
  }
  w.u64(parts_.size());
  for (const auto& p : parts_) w.matrix(p);
  w.matrix(x_);
  w.f64(t_);
}

void QuasiStaticStation::restore(CheckpointReader& r) {
  r.expect("quasi-static-station");
  if (r.i64() != id_) r.fail("a quasi-static station of another plane");
  loops_ = section::restoreContours(r);
  const double re = r.f64();
  ref_ = cplx(re, r.f64());
  r.matrix(a_);
  domains_.assign(r.count(9), {});
  for (auto& d : domains_) {
    d.resize(r.count(18));
    for (auto& z : d) {
      const double zr = r.f64();
      z = cplx(zr, r.f64());
    }
  }
  parts_.assign(r.count(9), section::Mat3d::Zero());
  for (auto& p : parts_) r.matrix(p);
  r.matrix(x_);
  t_ = r.f64();
}

}  // namespace ssfsrvm::ship
