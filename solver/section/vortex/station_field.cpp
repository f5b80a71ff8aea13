// The blobs' field at points (the ExternalField part of StationVortices) and the blobs' own
// convection velocity: the sums over blobs, kept apart from the step so that the fast summation
// (solver/fast) can replace the direct ones without touching the method.
//
// field_tol_ = 0: direct sums (velocity: the FMM above its crossover at 1e-6, as before).
// field_tol_ > 0, above kFastPairs target-source pairs, at that relative tolerance:
//   velocity       the FMM of solver/fast;
//   potential      the treecode of fast/potential.hpp (psi's log kernel, phi's branch kept);
//   potentialRate  the same treecode on the Cauchy kernel with complex strengths Gamma_j u_j;
//   blobVelocity   the boundary's Cauchy integral at the blobs by CauchySolver's element treecode.
// Without a centre (no counter-vortex: the cut straight down) the potential stays direct.
#include <cmath>
#include <numbers>

#include "solver/fast/potential.hpp"
#include "solver/fast/velocity.hpp"
#include "solver/section/vortex/station_vortices.hpp"

namespace ssfsrvm::section::vortex {

namespace {
constexpr double kPi = std::numbers::pi;
const std::complex<double> I(0, 1);

// Target-source pairs above which the fast sums are used. Measured for the potential (700 targets,
// 2026-12-14): the treecode is already 2x faster than the direct sum at 10 blobs (its near field
// skips the complex division and the per-pair ln|z - c|) and 10x at 100; fields below 2e4 pairs
// cost microseconds either way and keep the direct sums' bits.
constexpr double kFastPairs = 2.0e4;

bool useFast(double tol, std::size_t targets, std::size_t sources) {
  return tol > 0 && static_cast<double>(targets) * static_cast<double>(sources) > kFastPairs;
}
}  // namespace

void StationVortices::velocity(const std::vector<cplx>& z, std::vector<cplx>& w) const {
  // The blobs' own positions are not kept (they move right after).
  const bool keep = &z != &z_;
  if (keep)
    for (const auto& m : velocity_memo_)
      if (m.version == version_ && m.z == z) {
        w = m.out;
        return;
      }
  w.assign(z.size(), cplx(0));
  if (z_.empty()) return;
  fast::BlobSet src;
  src.reserve(z_.size());
  for (std::size_t j = 0; j < z_.size(); ++j) src.push_back(z_[j].real(), z_[j].imag(), g_[j], core_);
  fast::PointSet tg;
  for (cplx c : z) tg.push_back(c.real(), c.imag());
  fast::VelocityOptions o;
  // Stations run in parallel over threads (ship_run.cpp): one thread each here.
  o.threads = 1;
  // field_tol_ = 0 keeps the earlier choice here (Auto: the FMM at 1e-6 above its crossover), so
  // that runs without a tolerance give the same bits as before.
  if (field_tol_ > 0) o.tolerance = field_tol_;
  const fast::Velocity v = fast::induceVelocity(src, fast::points(tg), o);
  double total = 0;
  for (double g : g_) total += g;
  for (std::size_t i = 0; i < z.size(); ++i) {
    w[i] = {v.u[i], -v.v[i]};
    if (has_centre_ && std::norm(z[i] - c_) > 0) w[i] += -total / (2 * kPi * I * (z[i] - c_));  // the counter-vortex
  }
  if (keep) {
    auto& m = velocity_memo_[velocity_memo_next_++ % 2];
    m.version = version_, m.z = z, m.out = w;
  }
}

void StationVortices::potential(const std::vector<cplx>& z, std::vector<cplx>& f) const {
  if (potential_memo_.version == version_ && potential_memo_.z == z) {
    f = potential_memo_.out;
    return;
  }
  f.assign(z.size(), cplx(0));
  if (has_centre_ && useFast(field_tol_, z.size(), z_.size())) {
    fast::blobPotential(z_, g_, core_, c_, z, f, field_tol_);
    potential_memo_.version = version_, potential_memo_.z = z, potential_memo_.out = f;
    return;
  }
  const double d2 = core_ * core_;
  for (std::size_t i = 0; i < z.size(); ++i) {
    double phi = 0, psi = 0;
    for (std::size_t j = 0; j < z_.size(); ++j) {
      const cplx d = z[i] - z_[j];
      double a;
      if (has_centre_) {
        a = std::arg(d / (z[i] - c_));  // cut: the segment from the blob to the counter-vortex
      } else {
        a = std::atan2(d.imag(), d.real());
        if (a <= -0.5 * kPi) a += 2 * kPi;  // the cut straight down
      }
      const double r2 = std::norm(d), x = r2 / d2;
      // ln r + E1(x) / 2; E1(x) = -Ei(-x); for x -> 0: ln delta - gamma_Euler / 2 + O(x).
      double lr;
      if (x < 1e-12) lr = 0.5 * std::log(d2) - 0.5 * std::numbers::egamma;
      else lr = 0.5 * std::log(r2) + (x < 40 ? -0.5 * std::expint(-x) : 0.0);
      phi += g_[j] * a / (2 * kPi);
      psi -= g_[j] * (lr - (has_centre_ ? std::log(std::abs(z[i] - c_)) : 0.0)) / (2 * kPi);
    }
    f[i] = {phi, psi};
  }
  potential_memo_.version = version_, potential_memo_.z = z, potential_memo_.out = f;
}

void StationVortices::potentialRate(const std::vector<cplx>& z, std::vector<cplx>& ft) const {
  ft.assign(z.size(), cplx(0));
  if (u_.size() != z_.size()) return;
  if (useFast(field_tol_, z.size(), z_.size())) {
    std::vector<cplx> q(z_.size());
    for (std::size_t j = 0; j < z_.size(); ++j) q[j] = g_[j] * u_[j];
    fast::cauchySum(z_, q, z, ft, field_tol_);
    for (cplx& v : ft) v = -v / (2 * kPi * I);
    return;
  }
  for (std::size_t i = 0; i < z.size(); ++i) {
    cplx s = 0;
    for (std::size_t j = 0; j < z_.size(); ++j) {
      const cplx d = z[i] - z_[j];
      if (std::norm(d) < 1e-24) continue;
      s -= g_[j] * u_[j] / d;
    }
    ft[i] = s / (2 * kPi * I);
  }
}

std::vector<std::complex<double>> StationVortices::blobVelocity(const SectionFlow& flow, const std::vector<cplx>& f,
                                                                std::array<std::vector<cplx>, 3>* modes) const {
  std::vector<cplx> w;
  velocity(z_, w);
  if (useFast(field_tol_, z_.size(), flow.domain().size())) {
    if (modes && !flow.modePotential(0).empty()) {
      // The boundary's velocity and the three mode velocities in one traversal of the element
      // treecode (each the single call's result to the bit, CauchySolver::velocityAt).
      auto all = flow.solver().velocityAt({&f, &flow.modePotential(0), &flow.modePotential(1), &flow.modePotential(2)}, z_,
                                          field_tol_);
      for (std::size_t j = 0; j < z_.size(); ++j) w[j] += all[0][j];
      for (int k = 0; k < 3; ++k) (*modes)[static_cast<std::size_t>(k)] = std::move(all[static_cast<std::size_t>(k) + 1]);
      return w;
    }
    const auto wb = flow.solver().velocityAt(f, z_, field_tol_);
    for (std::size_t j = 0; j < z_.size(); ++j) w[j] += wb[j];
  } else {
    for (std::size_t j = 0; j < z_.size(); ++j) w[j] += flow.solver().velocityAt(f, z_[j]);
  }
  if (modes) *modes = flow.modeVelocity(z_, field_tol_);
  return w;
}

}  // namespace ssfsrvm::section::vortex
