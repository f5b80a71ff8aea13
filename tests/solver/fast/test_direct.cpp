#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fast_sets.hpp"
#include "solver/fast/direct.hpp"

using namespace ssfsrvm::fast;
using fasttest::relL2;

namespace {
BlobSetF toFloat(const BlobSet& b) {
  BlobSetF f;
  for (std::size_t i = 0; i < b.size(); ++i)
    f.push_back(static_cast<float>(b.x[i]), static_cast<float>(b.y[i]),
                static_cast<float>(b.gamma[i]), static_cast<float>(b.core[i]));
  return f;
}
}  // namespace

TEST(FastDirect, SingleBlobMatchesClosedForm) {
  BlobSet b;
  b.push_back(0.0, 0.0, 2.0 * std::numbers::pi, 0.1);
  PointSet t;
  t.push_back(0.05, 0.0);  // inside the core
  t.push_back(0.0, 0.3);
  t.push_back(0.0, 0.0);   // at the centre: no self-induced velocity
  Velocity va, vg;
  directVelocity(b, points(t), va, {CoreKind::Algebraic, 1});
  directVelocity(b, points(t), vg, {CoreKind::Gaussian, 1});
  // counter-clockwise: at (r, 0) the velocity is +v; magnitude r f / r^2 with Gamma / (2 pi) = 1
  EXPECT_NEAR(va.v[0], 0.05 / (0.0025 + 0.01), 1e-13);
  EXPECT_NEAR(vg.v[0], (1 - std::exp(-0.25)) / 0.05, 1e-13);
  EXPECT_NEAR(va.u[1], -0.3 / (0.09 + 0.01), 1e-13);
  EXPECT_NEAR(vg.u[1], -(1 - std::exp(-9.0)) / 0.3, 1e-13);
  EXPECT_EQ(va.u[2], 0.0);
  EXPECT_EQ(va.v[2], 0.0);
  EXPECT_EQ(vg.u[2], 0.0);
  EXPECT_EQ(vg.v[2], 0.0);
}

TEST(FastDirect, GaussianCoreNearCentreHasNoCancellation) {
  // phi(s) = (1 - e^-s)/s for tiny s: velocity ~ r / delta^2 exactly to first order.
  BlobSet b;
  b.push_back(0.0, 0.0, 2.0 * std::numbers::pi, 1.0);
  for (double r : {1e-12, 1e-8, 1e-4, 0.3, 0.6, 1.0, 3.0, 30.0}) {
    PointSet t;
    t.push_back(r, 0.0);
    Velocity v;
    directVelocity(b, points(t), v, {CoreKind::Gaussian, 1});
    const double expect = -std::expm1(-r * r) / r;
    EXPECT_NEAR(v.v[0], expect, 4e-16 * std::abs(expect) + 1e-300) << r;
  }
}

TEST(FastDirect, MatchesScalarReferenceBothCoresDoubleAndFloat) {
  const BlobSet src = fasttest::uniform(1500, 0.02, 7);
  const BlobSet tg = fasttest::uniform(333, 0.02, 8);  // separate targets (boundary points)
  const BlobSetF srcF = toFloat(src), tgF = toFloat(tg);
  for (CoreKind core : {CoreKind::Algebraic, CoreKind::Gaussian}) {
    Velocity ref, got;
    directVelocityScalar(src, points(tg), ref, core);
    directVelocity(src, points(tg), got, {core, 0});
    EXPECT_LT(relL2(got, ref), 1e-14);
    for (std::size_t i = 0; i < ref.size(); ++i) {
      ASSERT_NEAR(got.u[i], ref.u[i], 1e-12 * (1 + std::abs(ref.u[i])));
      ASSERT_NEAR(got.v[i], ref.v[i], 1e-12 * (1 + std::abs(ref.v[i])));
    }
    // self-interaction: targets = sources
    directVelocityScalar(src, points(src), ref, core);
    directVelocity(src, points(src), got, {core, 0});
    EXPECT_LT(relL2(got, ref), 1e-14);

    VelocityF gotF;
    directVelocity(srcF, points(tgF), gotF, {core, 0});
    Velocity asD;
    asD.u.assign(gotF.u.begin(), gotF.u.end());
    asD.v.assign(gotF.v.begin(), gotF.v.end());
    directVelocityScalar(src, points(tg), ref, core);
    EXPECT_LT(relL2(asD, ref), 2e-5);  // float inputs (rounded positions) + float sums
    VelocityF refF;
    directVelocityScalar(srcF, points(tgF), refF, core);
    for (std::size_t i = 0; i < refF.size(); ++i) {
      ASSERT_NEAR(gotF.u[i], refF.u[i], 1e-3f * (1 + std::abs(refF.u[i])));
    }
  }
}

TEST(FastDirect, BitIdenticalForAnyThreadCount) {
  const BlobSet src = fasttest::uniform(3000, 0.01, 11);
  for (CoreKind core : {CoreKind::Algebraic, CoreKind::Gaussian}) {
    Velocity a, b, c;
    directVelocity(src, points(src), a, {core, 1});
    directVelocity(src, points(src), b, {core, 2});
    directVelocity(src, points(src), c, {core, 3});
    EXPECT_EQ(a.u, b.u);
    EXPECT_EQ(a.v, b.v);
    EXPECT_EQ(a.u, c.u);
    EXPECT_EQ(a.v, c.v);
  }
}

TEST(FastDirect, EmptyInputs) {
  BlobSet none;
  PointSet t;
  t.push_back(1.0, 2.0);
  Velocity v;
  directVelocity(none, points(t), v);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v.u[0], 0.0);
  const BlobSet src = fasttest::uniform(10, 0.1, 1);
  directVelocity(src, PointsView{}, v);
  EXPECT_EQ(v.size(), 0u);
}
