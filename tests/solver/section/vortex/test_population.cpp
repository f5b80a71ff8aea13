#include <gtest/gtest.h>

#include <complex>
#include <cmath>
#include <random>
#include <stdexcept>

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

TEST(MergeCellSide, DoublesWithTheDistanceAndStopsAtTheLastLevel) {
  const MergeCells c{0.6, 0.1, 0.0, 6};
  EXPECT_EQ(mergeCellSide(0.59, c), 0.0);  // nearer than `from`: never merged without a near cell
  EXPECT_EQ(mergeCellSide(0.6, c), 0.1);
  EXPECT_EQ(mergeCellSide(1.19, c), 0.1);
  EXPECT_EQ(mergeCellSide(1.2, c), 0.2);
  EXPECT_EQ(mergeCellSide(4.8, c), 0.8);
  EXPECT_EQ(mergeCellSide(1e6, c), 6.4);
  EXPECT_EQ(mergeCellSide(1e6, MergeCells{0.6, 0.1, 0.0, 0}), 0.1);  // fixed cells
  EXPECT_EQ(mergeCellSide(0.3, MergeCells{0.6, 0.1, 0.05, 6}), 0.05);  // the wall layer's own cells
  EXPECT_EQ(mergeCellSide(std::nan(""), c), 0.0);
}

// A wake-like cloud: blobs of both signs scattered from 0.5 to 20 away from a unit body at the
// origin, merged with cells that grow with the distance. Kelvin (the total circulation) and the
// linear impulse sum Gamma z are kept to round-off; every merged blob lies in its own cell of its
// own level, so the (cell / distance) ratio is bounded; and the fixed cells (level 0 everywhere)
// keep more blobs than the growing ones.
TEST(MergeSameSignLevels, KeepsCirculationAndImpulseToRoundOffWithCellsGrowingWithTheDistance) {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> rad(0.5, 20), ang(0, 2 * M_PI), str(-1e-3, 1e-3);
  std::vector<cplx> z;
  std::vector<double> g;
  std::vector<cplx> u;
  for (int i = 0; i < 20000; ++i) {
    z.push_back(std::polar(rad(gen), ang(gen))), g.push_back(str(gen));
    u.emplace_back(str(gen), str(gen));
  }
  const double from = 1.0, cell = 0.1;
  const MergeCells cells{from, cell, 0.0, 6};
  auto side_of = [&](cplx p) { return mergeCellSide(std::abs(p), cells); };
  double g0 = 0, a0 = 0;
  cplx m0 = 0;
  for (std::size_t j = 0; j < z.size(); ++j) g0 += g[j], a0 += std::abs(g[j] * z[j]), m0 += g[j] * z[j];
  std::vector<cplx> zf = z, uf = u;
  std::vector<double> gf = g;
  const std::vector<cplx> z_in = z;
  const MergeStats st = mergeSameSignCells(z, g, [&](std::size_t j) { return side_of(z_in[j]); }, &u);
  const MergeStats fixed = mergeSameSign(zf, gf, cell, [&](std::size_t j) { return side_of(z_in[j]) > 0; }, &uf);
  std::size_t near = 0;
  for (cplx p : z_in) near += side_of(p) == 0;
  EXPECT_EQ(st.kept, near);
  EXPECT_EQ(fixed.kept, near);
  EXPECT_LT(st.after, fixed.after / 2) << "fixed cells " << fixed.after;
  double g1 = 0;
  cplx m1 = 0;
  for (std::size_t j = 0; j < z.size(); ++j) g1 += g[j], m1 += g[j] * z[j];
  EXPECT_NEAR(g1, g0, 1e-15 * 20000 * 1e-3);
  EXPECT_NEAR(std::abs(m1 - m0), 0.0, 1e-14 * a0);
  // Each merged blob is the centroid of same-sign blobs of one cell: it stays in that cell, at a
  // distance where the cell side is at most cell / from of the distance to the body (here the origin).
  for (std::size_t j = st.kept; j < z.size(); ++j) {
    const double d = std::abs(z[j]);
    EXPECT_GE(d, from * (1 - 1e-12) - cell * std::sqrt(2.0)) << j;  // the centroid of a cell straddling `from`
    EXPECT_NE(g[j], 0.0);
  }
}

TEST(MergeSameSignCells, MergesOnlyWithinOneSideAndCarriesTheWeightedMean) {
  // Two positive blobs in the same cell of side 0.2, one of side 0.1 beside them in the same
  // square: that one is not merged with them.
  std::vector<cplx> z{{0.01, 0.01}, {0.15, 0.15}, {0.05, 0.05}};
  std::vector<double> g{1.0, 3.0, 2.0};
  std::vector<cplx> u{{2, 0}, {6, 0}, {7, 7}};
  const std::vector<double> side{0.2, 0.2, 0.1};
  mergeSameSignCells(z, g, [&](std::size_t j) { return side[j]; }, &u);
  ASSERT_EQ(z.size(), 2u);
  EXPECT_DOUBLE_EQ(g[0], 4.0);
  EXPECT_NEAR(z[0].real(), (0.01 + 3 * 0.15) / 4, 1e-15);
  EXPECT_NEAR(u[0].real(), (2 + 3 * 6.0) / 4, 1e-15);
  EXPECT_DOUBLE_EQ(g[1], 2.0);
  EXPECT_EQ(z[1], cplx(0.05, 0.05));  // a cell of one blob keeps it to the bit
  EXPECT_THROW(mergeSameSign(z, g, 0.0, [](std::size_t) { return true; }), std::invalid_argument);
}

TEST(MergeSameSignCells, ARejectedCentroidLeavesItsCellAsItWas) {
  // Two blobs either side of a convex corner at the origin (the body the quadrant x < 0, y < 0... here
  // the test only says: centroids with x < 0.05 are refused).
  std::vector<cplx> z{{0.01, 0.09}, {0.09, 0.01}, {0.31, 0.31}, {0.39, 0.39}};
  std::vector<double> g{1.0, 1.0, 1.0, 1.0};
  double g0 = 0;
  for (double v : g) g0 += v;
  const MergeStats st = mergeSameSignCells(z, g, [](std::size_t) { return 0.1; }, nullptr,
                                           [](cplx c) { return c.real() > 0.2; });
  ASSERT_EQ(st.after, 3u);
  EXPECT_EQ(z[0], cplx(0.01, 0.09));  // refused: both kept, in order
  EXPECT_EQ(z[1], cplx(0.09, 0.01));
  EXPECT_NEAR(std::abs(z[2] - cplx(0.35, 0.35)), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(g[2], 2.0);
  double g1 = 0;
  for (double v : g) g1 += v;
  EXPECT_EQ(g1, g0);
}

TEST(MergeSameSignCells, ABoundOnTheMergedStrengthSplitsACellIntoGroupsInOrder) {
  // Five positive blobs of 1 and a negative one in one cell, bound 2.5: the positive ones go into
  // groups of 2, 2 and 1 in their order (a third blob would make 3), the negative one apart; a blob
  // of 4 alone above the bound stays as it is. Kelvin's total and the impulse are kept.
  std::vector<cplx> z{{0.01, 0.01}, {0.02, 0.03}, {0.05, 0.02}, {0.07, 0.06}, {0.09, 0.01}, {0.04, 0.04}, {0.31, 0.32}};
  std::vector<double> g{1, 1, 1, 1, 1, -1, 4};
  double g0 = 0;
  cplx m0 = 0;
  for (std::size_t j = 0; j < z.size(); ++j) g0 += g[j], m0 += g[j] * z[j];
  const MergeStats st = mergeSameSignCells(z, g, [](std::size_t) { return 0.1; }, nullptr, [](cplx) { return true; }, 2.5);
  ASSERT_EQ(st.after, 5u);
  EXPECT_DOUBLE_EQ(g[0], 2.0);
  EXPECT_NEAR(std::abs(z[0] - cplx(0.015, 0.02)), 0.0, 1e-15);  // the first two blobs
  EXPECT_DOUBLE_EQ(g[1], 2.0);
  EXPECT_NEAR(std::abs(z[1] - cplx(0.06, 0.04)), 0.0, 1e-15);  // the next two
  EXPECT_EQ(z[2], cplx(0.09, 0.01));  // the fifth, a group of one: kept to the bit
  EXPECT_EQ(z[3], cplx(0.04, 0.04));
  EXPECT_EQ(z[4], cplx(0.31, 0.32));
  EXPECT_DOUBLE_EQ(g[4], 4.0);
  double g1 = 0;
  cplx m1 = 0;
  for (std::size_t j = 0; j < z.size(); ++j) {
    g1 += g[j], m1 += g[j] * z[j];
    EXPECT_LE(std::abs(g[j]), 4.0);
  }
  EXPECT_NEAR(g1, g0, 1e-15);
  EXPECT_NEAR(std::abs(m1 - m0), 0.0, 1e-15);
  // Without the bound the same cell is one blob of each sign.
  std::vector<cplx> z2{{0.01, 0.01}, {0.02, 0.03}, {0.05, 0.02}};
  std::vector<double> g2{1, 1, 1};
  EXPECT_EQ(mergeSameSignCells(z2, g2, [](std::size_t) { return 0.1; }).after, 1u);
}

}  // namespace
}  // namespace ssfsrvm::section::vortex
