#pragma once
// Vortex blobs in an unbounded plane: self-induced convection (Heun, second order; Gaussian cores,
// solver/fast) and random-walk diffusion (Gaussian steps of variance 2 nu dt per coordinate, the
// station's own seeded generator). The free-space part of the method, used on its own by the
// Lamb-Oseen check.
#include <complex>
#include <cstdint>
#include <vector>

#include "solver/section/vortex/random_walk.hpp"

namespace ssfsrvm::section::vortex {

class BlobCloud {
public:
  using cplx = std::complex<double>;
  BlobCloud(double core, std::uint64_t seed) : core_(core), walk_(seed) {}
  void add(cplx z, double gamma) { z_.push_back(z), g_.push_back(gamma); }
  void step(double dt, double nu);
  // Complex velocity w = u - i v of the blobs at points.
  std::vector<cplx> velocityAt(const std::vector<cplx>& p) const;
  const std::vector<cplx>& positions() const { return z_; }
  const std::vector<double>& circulations() const { return g_; }
  // sum Gamma |z - c|^2 / sum Gamma, c the centroid of vorticity.
  double secondMoment() const;

private:
  double core_;
  RandomWalk walk_;
  std::vector<cplx> z_;
  std::vector<double> g_;
};

}  // namespace ssfsrvm::section::vortex
