#include <gtest/gtest.h>

#include <complex>
#include <random>

#include "solver/section/vortex/population.hpp"

namespace ssfsrvm::section::vortex {
namespace {

using cplx = std::complex<double>;

TEST(MergeSameSign, KeepsCirculationAndImpulseAndLeavesIneligibleBlobs) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> pos(-1, 1), str(-1, 1);
  std::vector<cplx> z;
  std::vector<double> g;
  for (int i = 0; i < 2000; ++i) z.emplace_back(pos(gen), pos(gen)), g.push_back(str(gen));
  double g0 = 0;
  cplx m0 = 0;
  for (std::size_t j = 0; j < z.size(); ++j) g0 += g[j], m0 += g[j] * z[j];
  const auto near = [](cplx p) { return p.real() < 0; };  // left half: not eligible
  std::vector<cplx> left;
  for (cplx p : z)
    if (near(p)) left.push_back(p);
  const std::vector<cplx> z_in = z;
  const MergeStats st = mergeSameSign(z, g, 0.1, [&](std::size_t j) { return !near(z_in[j]); });
  EXPECT_EQ(st.kept, left.size());
  EXPECT_EQ(st.before, 2000u);
  EXPECT_LT(st.after, st.before);
  // 20 x 10 cells on the right, two signs: at most 400 merged blobs.
  EXPECT_LE(st.after - left.size(), 400u);
  double g1 = 0;
  cplx m1 = 0;
  for (std::size_t j = 0; j < z.size(); ++j) g1 += g[j], m1 += g[j] * z[j];
  EXPECT_NEAR(g1, g0, 1e-12);
  EXPECT_NEAR(std::abs(m1 - m0), 0.0, 1e-12);
  // The ineligible blobs first, unchanged and in order.
  for (std::size_t j = 0; j < left.size(); ++j) EXPECT_EQ(z[j], left[j]);
}

TEST(MergeSameSign, NeverMergesOppositeSignsOrAcrossCells) {
  std::vector<cplx> z{{0.01, 0.01}, {0.02, 0.02}, {0.03, 0.03}, {0.15, 0.01}};
  std::vector<double> g{1.0, -1.0, 2.0, 1.0};
  std::vector<cplx> u{{1, 0}, {5, 0}, {4, 0}, {9, 9}};
  mergeSameSign(z, g, 0.1, [](std::size_t) { return true; }, &u);
  ASSERT_EQ(z.size(), 3u);  // {1, 2} positive in cell (0,0), {-1} alone, {1} in cell (1, 0)
  EXPECT_DOUBLE_EQ(g[0], 3.0);
  EXPECT_NEAR(z[0].real(), (0.01 + 2 * 0.03) / 3, 1e-15);
  EXPECT_NEAR(u[0].real(), (1 + 2 * 4.0) / 3, 1e-15);  // carried values: circulation-weighted mean
  EXPECT_DOUBLE_EQ(g[1], -1.0);
  EXPECT_DOUBLE_EQ(g[2], 1.0);
  EXPECT_EQ(z[2], cplx(0.15, 0.01));
}

}  // namespace
}  // namespace ssfsrvm::section::vortex
