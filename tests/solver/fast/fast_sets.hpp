#pragma once
// Seeded blob sets for the fast-summation tests.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "solver/fast/blobs.hpp"
#include "solver/fast/direct.hpp"

namespace fasttest {
using namespace ssfsrvm::fast;

inline BlobSet uniform(std::size_t n, double delta, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), g(-1.0, 1.0);
  BlobSet b;
  b.reserve(n);
  for (std::size_t i = 0; i < n; ++i) b.push_back(u(rng), u(rng), g(rng), delta);
  return b;
}

// Thin shear layer: blobs on a wavy line with Gaussian thickness `thick`.
inline BlobSet shearLayer(std::size_t n, double thick, double delta, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> nrm(0.0, thick);
  BlobSet b;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = u(rng);
    b.push_back(x, 0.5 + 0.1 * std::sin(2 * std::numbers::pi * x) + nrm(rng), 1.0 / static_cast<double>(n), delta);
  }
  return b;
}

// Two tight clusters far apart (strong adaptivity).
inline BlobSet twoClusters(std::size_t n, double delta, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nrm(0.0, 1e-3);
  std::uniform_real_distribution<double> g(0.0, 1.0);
  BlobSet b;
  for (std::size_t i = 0; i < n; ++i) {
    const double cx = (i % 2 == 0) ? 0.0 : 1.0;
    b.push_back(cx + nrm(rng), cx * 0.3 + nrm(rng), (i % 2 == 0 ? 1.0 : -0.5) * g(rng), delta);
  }
  return b;
}

inline double relL2(const Velocity& a, const Velocity& ref) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double du = a.u[i] - ref.u[i], dv = a.v[i] - ref.v[i];
    num += du * du + dv * dv;
    den += ref.u[i] * ref.u[i] + ref.v[i] * ref.v[i];
  }
  return std::sqrt(num / den);
}

inline double relMax(const Velocity& a, const Velocity& ref) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    num = std::max(num, std::hypot(a.u[i] - ref.u[i], a.v[i] - ref.v[i]));
    den = std::max(den, std::hypot(ref.u[i], ref.v[i]));
  }
  return num / den;
}
}  // namespace fasttest
