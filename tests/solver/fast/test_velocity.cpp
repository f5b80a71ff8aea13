#include <gtest/gtest.h>

#include "fast_sets.hpp"
#include "solver/fast/direct.hpp"
#include "solver/fast/velocity.hpp"

using namespace ssfsrvm::fast;

TEST(FastVelocity, PicksDirectBelowAndFmmAboveCrossover) {
  const BlobSet small = fasttest::uniform(200, 0.01, 1);
  Velocity v;
  VelocityOptions o;
  EXPECT_EQ(induceVelocity(small, points(small), v, o), Method::Direct);
  const BlobSet big = fasttest::uniform(20000, 0.005, 2);
  EXPECT_EQ(induceVelocity(big, points(big), v, o), Method::Fmm);
  Velocity ref;
  directVelocity(big, points(big), ref, {o.core, 0});
  EXPECT_LT(fasttest::relL2(v, ref), o.tolerance);
  o.method = Method::Direct;
  EXPECT_EQ(induceVelocity(big, points(small), v, o), Method::Direct);
  o.method = Method::Fmm;
  EXPECT_EQ(induceVelocity(small, points(small), v, o), Method::Fmm);
  directVelocity(small, points(small), ref, {o.core, 0});
  EXPECT_LT(fasttest::relL2(v, ref), o.tolerance);
  const Velocity w = induceVelocity(small, points(small), o);
  EXPECT_EQ(w.u, v.u);
}
