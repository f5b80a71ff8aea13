// The Cauchy solver on manufactured solutions: boundary values of functions analytic in the fluid.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "solver/section/cauchy_solver.hpp"

using namespace ssfsrvm::section;

namespace {

// Solve with the data of an analytic f and return the largest nodal error, relative to max |f|.
double manufactured(const Domain& d, const std::function<cplx(cplx)>& F, double psi_shift_walls) {
  const CauchySolver s(d);
  const std::size_t n = d.size();
  std::vector<double> phi(n), psi(n);
  double fmax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const cplx f = F(d.z[i]);
    phi[i] = f.real();
    psi[i] = f.imag();
    // Walls: the solver adds an unknown constant C to the known part; give it a shifted part so that
    // C must come out as +shift.
    if (d.kind[i] == NodeKind::Wall || d.kind[i] == NodeKind::WallCorner) psi[i] -= psi_shift_walls;
    fmax = std::max(fmax, std::abs(f));
  }
  const auto f = s.solve(phi, psi);
  double err = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = std::abs(f[i] - F(d.z[i]));
    err = std::max(err, e);
  }
  return err / fmax;
}

}  // namespace

// A source-sink pair and a dipole inside the body (analytic in the fluid): the solver must return the
// missing half of f everywhere, the wall constant included. Linear elements: error O(h^2) in f.
TEST(SectionCauchy, ManufacturedSolutions) {
  const Contour box = rectangleSection(2.0, 1.0, 0.2, 0.5);
  DomainSpec s;
  s.half_length = 10;
  s.depth = 4;
  s.fs_dx = 0.2;
  s.fs_growth = 1.1;
  auto dipole = [](cplx z) { return 1.0 / (z - cplx(0.1, -0.4)); };
  auto source = [](cplx z) { return std::log((z - cplx(-0.3, -0.5)) / (z - cplx(0.4, -0.6))); };
  auto polynomial = [](cplx z) { return 0.3 * z * z - cplx(0, 0.2) * z; };
  double prev[3] = {0, 0, 0};
  for (int panels : {80, 160}) {
    s.body_panels = panels;
    s.fs_dx = 16.0 / panels;
    s.closure_dx_max = 32.0 / panels;  // the walls and bottom must be refined too (they fix the flux split C)
    const Domain d = buildDomain(&box, s);
    const double e[3] = {manufactured(d, dipole, 0.7), manufactured(d, source, -0.3), manufactured(d, polynomial, 0.1)};
    fmt::print("panels {} nodes {}: errors dipole {:.3g}, source pair {:.3g}, polynomial {:.3g}\n", panels, d.size(), e[0], e[1], e[2]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(e[k], 1e-2);
      if (prev[k] > 0) {
        EXPECT_LT(e[k], 0.6 * prev[k]);  // converges
      }
      prev[k] = e[k];
    }
  }
}

// The map -A^-1 B (formKnownMap) gives the LU's solutions to round-off, the wall constant included.
TEST(SectionCauchy, KnownValuesMapMatchesTheLuSolve) {
  const Contour box = rectangleSection(2.0, 1.0, 0.2, 0.5);
  DomainSpec s;
  s.half_length = 10, s.depth = 4, s.fs_growth = 1.1, s.body_panels = 80, s.fs_dx = 0.2, s.closure_dx_max = 0.4;
  const Domain d = buildDomain(&box, s);
  CauchySolver solver(d);
  auto data = [&](int k) {  // boundary data of an analytic f that changes with k
    const cplx a(0.1 + 0.01 * k, -0.4);
    std::vector<double> phi(d.size()), psi(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
      const cplx f = 1.0 / (d.z[i] - a) + 0.02 * k * d.z[i];
      phi[i] = f.real(), psi[i] = f.imag() - (d.kind[i] == NodeKind::Wall || d.kind[i] == NodeKind::WallCorner ? 0.3 : 0.0);
    }
    return std::make_pair(phi, psi);
  };
  constexpr int kCases = 8;
  std::vector<std::vector<cplx>> lu;
  for (int k = 0; k < kCases; ++k) {
    const auto [phi, psi] = data(k);
    lu.push_back(solver.solve(phi, psi));
  }
  EXPECT_FALSE(solver.hasKnownMap());
  solver.formKnownMap();
  ASSERT_TRUE(solver.hasKnownMap());
  double worst = 0;
  for (int k = 0; k < kCases; ++k) {
    const auto [phi, psi] = data(k);
    const auto f = solver.solve(phi, psi);
    const auto& r = lu[static_cast<std::size_t>(k)];
    double e = 0, n = 0;
    for (std::size_t i = 0; i < f.size(); ++i) e += std::norm(f[i] - r[i]), n += std::norm(r[i]);
    worst = std::max(worst, std::sqrt(e / n));
  }
  fmt::print("map against LU: worst relative L2 difference {:.2e} over {} right-hand sides\n", worst, kCases);
  EXPECT_LT(worst, 1e-12);
}
