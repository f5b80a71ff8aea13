// The treecode's source tree (solver/fast/treecode.hpp): the order its counting sort gives and the
// moments by point charges and by the vectorised shift, against the plain per-source sums.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <vector>

#include "solver/fast/treecode.hpp"

namespace {
using ssfsrvm::fast::SourceTree;
using cplx = std::complex<double>;

// A uniform cloud, a tight cluster and coincident pairs (the tree's depth limit).
std::vector<cplx> points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> c(0, 1e-4);
  std::vector<cplx> z;
  for (std::size_t j = 0; j < n; ++j) {
    if (j % 3 == 0) z.emplace_back(0.3 + c(rng), -0.2 + c(rng));
    else z.emplace_back(u(rng), u(rng));
    if (j % 50 == 0) z.push_back(z.back());
  }
  return z;
}
}  // namespace

// Every cell holds the sources inside its square, its children split its range in the quadrant order
// (x below the centre first, then y below), and within every leaf the sources keep their input order
// (the stable sort): the order is a function of the positions alone.
TEST(FastTreecode, OrderIsTheStableQuadrantOrder) {
  const auto z = points(3000, 4);
  const SourceTree t(z, {}, 16);
  const auto& cells = t.cells();
  const auto& order = t.order();
  std::vector<std::uint32_t> sorted(order.begin(), order.end());
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t j = 0; j < sorted.size(); ++j) ASSERT_EQ(sorted[j], j);  // a permutation
  for (const auto& cl : cells) {
    for (std::uint32_t k = cl.b; k < cl.e; ++k) {
      const cplx p = z[order[k]];
      ASSERT_LE(std::abs(p.real() - cl.c.real()), cl.h * (1 + 1e-12));
      ASSERT_LE(std::abs(p.imag() - cl.c.imag()), cl.h * (1 + 1e-12));
      ASSERT_LE(std::abs(p - cl.c), cl.r * (1 + 1e-12));
    }
    if (cl.child < 0) {
      for (std::uint32_t k = cl.b + 1; k < cl.e; ++k) ASSERT_LT(order[k - 1], order[k]);
      continue;
    }
    std::uint32_t at = cl.b;
    int last_quadrant = -1;
    for (std::int32_t ch = cl.child; ch < cl.child + cl.children; ++ch) {
      const auto& cc = cells[static_cast<std::size_t>(ch)];
      ASSERT_EQ(cc.b, at);
      at = cc.e;
      const int quadrant = (cc.c.real() < cl.c.real() ? 0 : 2) + (cc.c.imag() < cl.c.imag() ? 0 : 1);
      ASSERT_GT(quadrant, last_quadrant);
      last_quadrant = quadrant;
    }
    ASSERT_EQ(at, cl.e);
  }
}

// pointMoments (the leaves' charges in lanes, the shift vectorised) against moments with
// addPointMoments source by source, and the root's moments against their definition summed directly.
TEST(FastTreecode, PointMomentsMatchThePerSourceSums) {
  const auto z = points(2000, 9);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<cplx> q(z.size());
  for (auto& v : q) v = cplx(u(rng), u(rng));
  const SourceTree t(z, {}, 32);
  const int p = 23;
  std::vector<cplx> plain, lanes;
  t.moments(p, [&](std::uint32_t j, cplx c, double h, cplx* a) { ssfsrvm::fast::addPointMoments(q[j], z[j], c, h, p, a); }, plain);
  t.pointMoments(
      p,
      [&](const SourceTree::Cell& cl, SourceTree::PointCharges& pc) {
        for (std::uint32_t k = cl.b; k < cl.e; ++k) pc.add(z[t.order()[k]], q[t.order()[k]]);
      },
      lanes);
  ASSERT_EQ(plain.size(), lanes.size());
  double qsum = 0;
  for (const cplx& v : q) qsum += std::abs(v);
  double worst = 0;
  for (std::size_t i = 0; i < plain.size(); ++i) worst = std::max(worst, std::abs(plain[i] - lanes[i]));
  // The root's moments by definition (|(z - c) / h| <= sqrt 2: the terms stay below 2^(p/2) sum |q|).
  const auto& root = t.cells().front();
  double worst_root = 0;
  for (int k = 0; k < p; ++k) {
    cplx s = 0;
    for (std::size_t j = 0; j < z.size(); ++j) s += q[j] * std::pow((z[j] - root.c) / root.h, k);
    worst_root = std::max(worst_root, std::abs(s - lanes[static_cast<std::size_t>(k)]) / (qsum * std::pow(2.0, 0.5 * k)));
  }
  std::printf("moments: lanes against per source %.2e of sum |q|; root against its definition %.2e\n", worst / qsum, worst_root);
  EXPECT_LT(worst / qsum, 1e-12);
  EXPECT_LT(worst_root, 1e-12);
}
