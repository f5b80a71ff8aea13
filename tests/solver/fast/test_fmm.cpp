#include <gtest/gtest.h>

#include <cmath>

#include "fast_sets.hpp"
#include "solver/fast/direct.hpp"
#include "solver/fast/fmm.hpp"

using namespace ssfsrvm::fast;
using fasttest::relL2;
using fasttest::relMax;

namespace {
double fmmError(const BlobSet& src, PointsView tgt, const FmmOptions& opt, double* maxErr = nullptr) {
  Velocity ref, got;
  directVelocity(src, tgt, ref, {opt.core, 0});
  fmmVelocity(src, tgt, got, opt);
  if (maxErr != nullptr) *maxErr = relMax(got, ref);
  return relL2(got, ref);
}
}  // namespace

TEST(FastFmm, UniformRandomMeetsToleranceBothCores) {
  const BlobSet src = fasttest::uniform(6000, 0.01, 21);
  for (double tol : {1e-3, 1e-6, 1e-9}) {
    FmmOptions o;
    o.tolerance = tol;
    o.core = CoreKind::Gaussian;
    EXPECT_LT(fmmError(src, points(src), o), tol) << tol;
  }
  // Algebraic core: its far field approaches the point vortex only like (delta/r)^2, so the
  // acceptance criterion keeps more in the near field; accuracy must still hold.
  const BlobSet small = fasttest::uniform(6000, 1e-4, 22);
  for (double tol : {1e-3, 1e-6}) {
    FmmOptions o;
    o.tolerance = tol;
    o.core = CoreKind::Algebraic;
    EXPECT_LT(fmmError(small, points(small), o), tol) << tol;
  }
}

TEST(FastFmm, ClusteredSets) {
  const BlobSet layer = fasttest::shearLayer(8000, 1e-4, 2e-4, 31);
  const BlobSet clusters = fasttest::twoClusters(6000, 2e-5, 32);
  for (double tol : {1e-4, 1e-7}) {
    FmmOptions o;
    o.tolerance = tol;
    double mx = 0;
    EXPECT_LT(fmmError(layer, points(layer), o, &mx), tol);
    EXPECT_LT(mx, 50 * tol);
    EXPECT_LT(fmmError(clusters, points(clusters), o), tol);
  }
}

TEST(FastFmm, TargetsVeryCloseToSourcesAndBoundaryPoints) {
  // Boundary points: a circle of targets, with blobs placed at 1e-9 .. 1e-3 off the boundary.
  BlobSet src = fasttest::uniform(4000, 5e-3, 41);
  PointSet bnd;
  const std::size_t nb = 2000;
  for (std::size_t i = 0; i < nb; ++i) {
    const double a = 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(nb);
    const double x = 0.5 + 0.3 * std::cos(a), y = 0.5 + 0.3 * std::sin(a);
    bnd.push_back(x, y);
    const double off = std::pow(10.0, -9.0 + 6.0 * static_cast<double>(i % 7) / 6.0);
    if (i % 3 == 0) src.push_back(x * (1 + off), y * (1 + off), 0.5, 5e-3);
  }
  FmmOptions o;
  o.tolerance = 1e-6;
  EXPECT_LT(fmmError(src, points(bnd), o), 1e-6);
  // and the targets are the blobs themselves
  EXPECT_LT(fmmError(src, points(src), o), 1e-6);
}

TEST(FastFmm, CoincidentPoints) {
  BlobSet src = fasttest::uniform(2000, 1e-2, 51);
  for (int i = 0; i < 3000; ++i) src.push_back(0.25, 0.75, (i % 2 == 0) ? 1.0 : -0.7, 1e-2);
  for (int i = 0; i < 500; ++i) src.push_back(0.8, 0.1 + 1e-14 * i, 0.3, 1e-3);
  FmmOptions o;
  o.tolerance = 1e-6;
  Velocity got;
  FmmStats st;
  fmmVelocity(src, points(src), got, o, &st);
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_TRUE(std::isfinite(got.u[i]) && std::isfinite(got.v[i])) << i;
  }
  EXPECT_LT(fmmError(src, points(src), o), 1e-6);
  // All sources at one point
  BlobSet one;
  for (int i = 0; i < 200; ++i) one.push_back(1.0, 1.0, 1.0, 0.1);
  PointSet t;
  t.push_back(1.0, 1.05);
  t.push_back(3.0, 1.0);
  EXPECT_LT(fmmError(one, points(t), o), 1e-12);
}

TEST(FastFmm, RegularisedNearFieldIsUsed) {
  // Dense blobs with large cores: the result must match the regularised direct sum, not the
  // point-vortex one (which is much larger close to the centres).
  const BlobSet src = fasttest::uniform(5000, 0.05, 61);
  FmmOptions o;
  o.tolerance = 1e-8;
  EXPECT_LT(fmmError(src, points(src), o), 1e-8);
  o.core = CoreKind::Algebraic;
  EXPECT_LT(fmmError(src, points(src), o), 1e-8);
}

TEST(FastFmm, ErrorFallsAsOrderRises) {
  const BlobSet src = fasttest::uniform(6000, 1e-3, 71);
  double prev = 1.0;
  for (int p : {3, 6, 10, 16, 24}) {
    FmmOptions o;
    o.order = p;
    o.tolerance = 1e-12;  // core reach only
    const double e = fmmError(src, points(src), o);
    EXPECT_LT(e, prev) << p;
    prev = e;
  }
  EXPECT_LT(prev, 1e-9);
  EXPECT_LT(fmmOrderForTolerance(1e-3), fmmOrderForTolerance(1e-6));
  EXPECT_LT(fmmOrderForTolerance(1e-6), fmmOrderForTolerance(1e-10));
}

TEST(FastFmm, BitIdenticalForAnyThreadCount) {
  const BlobSet src = fasttest::shearLayer(20000, 1e-3, 1e-3, 81);
  PointSet t;
  for (int i = 0; i < 500; ++i) t.push_back(i / 500.0, 0.5);
  for (PointsView view : {points(src), points(t)}) {
    Velocity a, b, c;
    FmmOptions o;
    o.threads = 1;
    fmmVelocity(src, view, a, o);
    o.threads = 2;
    fmmVelocity(src, view, b, o);
    o.threads = 5;
    fmmVelocity(src, view, c, o);
    EXPECT_EQ(a.u, b.u);
    EXPECT_EQ(a.v, b.v);
    EXPECT_EQ(a.u, c.u);
    EXPECT_EQ(a.v, c.v);
  }
}

TEST(FastFmm, MemoryOf1e5BlobStationWellUnder50MB) {
  const BlobSet src = fasttest::uniform(100000, 3e-3, 91);
  Velocity v;
  FmmStats st;
  FmmOptions o;
  o.tolerance = 1e-6;
  fmmVelocity(src, points(src), v, o, &st);
  const std::size_t total = st.bytes + src.bytes() + 2 * v.u.capacity() * sizeof(double);
  RecordProperty("fmm_bytes", static_cast<int>(st.bytes));
  EXPECT_LT(total, 25u * 1024u * 1024u) << "FMM " << st.bytes << " B";
}
