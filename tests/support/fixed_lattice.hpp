#pragma once
// The fixed-block tank of the boundary-solve tests (test_fixed_block, test_reference_solve): walls,
// bottom and far surface on nodes fixed beyond +-0.25 m, and a seeded comparison of two solvers.
#include <algorithm>
#include <complex>
#include <cstdint>
#include <random>
#include <vector>

#include "solver/section/cauchy_solver.hpp"
#include "solver/section/domain.hpp"

namespace ssfsrvm::section::test {

inline DomainSpec latticeSpec(int panels) {
  DomainSpec s;
  s.depth = 0.78;
  s.half_length = 3;
  s.body_panels = panels;
  s.fs_dx = 0.078;
  s.fs_dx_near = 0.01;
  s.fs_fixed_from = 0.25;
  return s;
}

// Largest |f_a - f_b| over the nodes relative to max |f_b|, for seeded known values.
inline double solutionDifference(const CauchySolver& a, const CauchySolver& b, std::uint64_t seed) {
  const std::size_t n = a.domain().size();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> phi(n), psi(n);
  for (std::size_t i = 0; i < n; ++i) phi[i] = u(rng), psi[i] = u(rng);
  const auto fa = a.solve(phi, psi), fb = b.solve(phi, psi);
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < n; ++i) diff = std::max(diff, std::abs(fa[i] - fb[i])), scale = std::max(scale, std::abs(fb[i]));
  return diff / scale;
}

}  // namespace ssfsrvm::section::test
