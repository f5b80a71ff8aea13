#include "solver/section/vortex/blob_cloud.hpp"

#include <cmath>

#include "solver/fast/velocity.hpp"

namespace ssfsrvm::section::vortex {

namespace {

std::vector<std::complex<double>> induce(const std::vector<std::complex<double>>& z, const std::vector<double>& g,
                                         double core, const std::vector<std::complex<double>>& p) {
  fast::BlobSet src;
  src.reserve(z.size());
  for (std::size_t j = 0; j < z.size(); ++j) src.push_back(z[j].real(), z[j].imag(), g[j], core);
  fast::PointSet tg;
  for (auto c : p) tg.push_back(c.real(), c.imag());
  fast::VelocityOptions o;
  o.threads = 1;
  const fast::Velocity v = fast::induceVelocity(src, fast::points(tg), o);
  std::vector<std::complex<double>> w(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) w[i] = {v.u[i], -v.v[i]};
  return w;
}

}  // namespace

std::vector<BlobCloud::cplx> BlobCloud::velocityAt(const std::vector<cplx>& p) const { return induce(z_, g_, core_, p); }

void BlobCloud::step(double dt, double nu) {
  const auto w1 = induce(z_, g_, core_, z_);
  std::vector<cplx> zs(z_.size());
  for (std::size_t j = 0; j < z_.size(); ++j) zs[j] = z_[j] + dt * std::conj(w1[j]);
  const auto w2 = induce(zs, g_, core_, zs);
  const double sig = std::sqrt(2 * nu * dt);
  for (std::size_t j = 0; j < z_.size(); ++j) {
    double a, b;
    walk_.normal2(a, b);
    z_[j] += 0.5 * dt * std::conj(w1[j] + w2[j]) + sig * cplx(a, b);
  }
}

double BlobCloud::secondMoment() const {
  double G = 0;
  cplx c = 0;
  for (std::size_t j = 0; j < z_.size(); ++j) G += g_[j], c += g_[j] * z_[j];
  c /= G;
  double m = 0;
  for (std::size_t j = 0; j < z_.size(); ++j) m += g_[j] * std::norm(z_[j] - c);
  return m / G;
}

}  // namespace ssfsrvm::section::vortex
