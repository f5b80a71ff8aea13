// The boundary solve through a fixed block (CauchySolver::FixedBlock, DomainSpec::fs_fixed_from):
// a section that changes (grows as a hull passes the plane, or heaves) keeps walls, bottom and far
// surface; the Schur complement on the moving band must give the dense LU's solution to round-off.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>

#include "solver/common/error.hpp"
#include "solver/section/cauchy_solver.hpp"
#include "solver/section/loads.hpp"
#include "solver/section/section_flow.hpp"
#include "support/fixed_lattice.hpp"

using namespace ssfsrvm::section;

namespace {

DomainSpec latticeSpec(int panels = 60) { return test::latticeSpec(panels); }
using test::solutionDifference;

}  // namespace

TEST(FixedBlock, LatticeLayoutKeepsTheFarNodesOfEverySection) {
  const DomainSpec s = latticeSpec();
  const Contour small = circleSection(0.10, 0, 512), large = circleSection(0.14, 0, 512);
  const Domain a = buildDomain(&small, s), b = buildDomain(&large, s);
  ASSERT_EQ(a.fixed.size(), a.size());
  std::vector<cplx> fa, fb;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a.fixed[i]) fa.push_back(a.z[i]);
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.fixed[i]) fb.push_back(b.z[i]);
  ASSERT_GT(fa.size(), 100u);
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t k = 0; k < fa.size(); ++k) EXPECT_EQ(fa[k], fb[k]) << k;  // bit for bit
  // The band between the waterline and the fixed nodes is at the near spacing.
  for (const auto& chain : a.fs)
    for (std::size_t k = 1; k < chain.size(); ++k) {
      const double y0 = a.z[chain[k - 1]].real(), y1 = a.z[chain[k]].real();
      if (std::max(std::abs(y0), std::abs(y1)) <= s.fs_fixed_from) {
        EXPECT_LT(std::abs(y1 - y0), 1.5 * s.fs_dx_near);
      }
    }
  const auto block = CauchySolver::fixedBlock(a);
  ASSERT_TRUE(block);
  EXPECT_TRUE(CauchySolver::fits(*block, b));
  EXPECT_FALSE(CauchySolver::fits(*block, buildDomain(&small, [] { auto t = latticeSpec(); t.half_length = 3.1; return t; }())));
}

TEST(FixedBlock, LatticeLayoutErrorsAndFallback) {
  const Contour c = circleSection(0.14, 0, 512);
  DomainSpec s = latticeSpec();
  s.fs_dx_near = 0;
  try {
    buildDomain(&c, s);
    FAIL() << "no error without fs_dx_near";
  } catch (const ssfsrvm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fs_dx_near"), std::string::npos) << e.what();
  }
  // A section wider than the fixed part gets the default layout: no fixed nodes, the dense path.
  s = latticeSpec();
  s.fs_fixed_from = 0.12;
  const Domain d = buildDomain(&c, s);
  EXPECT_TRUE(d.fixed.empty());
  EXPECT_FALSE(CauchySolver::fixedBlock(d));
}

// A growing section (a hull entering the plane) and a heaving one: the block built once, on the first
// section, serves every later one, with the dense LU's solution to round-off and its rcond.
TEST(FixedBlock, SchurSolveEqualsTheDenseLuForGrowingAndHeavingSections) {
  const DomainSpec s = latticeSpec(80);
  std::vector<Contour> sections;
  for (int k = 0; k < 5; ++k) sections.push_back(circleSection(0.10 + 0.01 * k, 0, 512));     // growing
  for (int k = 0; k < 5; ++k) sections.push_back(circleSection(0.14, 0.03 * (k - 2), 512));  // heaving
  const auto block = CauchySolver::fixedBlock(buildDomain(&sections.front(), s));
  ASSERT_TRUE(block);
  for (std::size_t k = 0; k < sections.size(); ++k) {
    const Domain d = buildDomain(&sections[k], s);
    const CauchySolver dense(d), schur(d, block);
    ASSERT_TRUE(schur.usesFixedBlock()) << k;
    EXPECT_FALSE(dense.usesFixedBlock());
    EXPECT_GT(schur.fixedUnknowns(), schur.unknowns() / 2) << k;
    EXPECT_EQ(schur.unknowns(), dense.unknowns());
    const double diff = solutionDifference(schur, dense, 7 + k);
    EXPECT_LT(diff, 1e-12) << "section " << k;
    // rcond: both are L1 estimates of the same matrix (within the estimator's factor).
    EXPECT_GT(schur.reciprocalCondition(), 0.3 * dense.reciprocalCondition()) << k;
    EXPECT_LT(schur.reciprocalCondition(), 3.0 * dense.reciprocalCondition()) << k;
    // The added mass through either path.
    const Mat3d ad = addedMassMatrix(dense, 0.0, 1000.0), as = addedMassMatrix(schur, 0.0, 1000.0);
    EXPECT_LT((ad - as).norm(), 1e-12 * ad.norm()) << k;
  }
}

// A block is a function of the fixed nodes alone: built from another section it gives the same bits
// (a run does not depend on which plane or thread built it, nor on a restore).
TEST(FixedBlock, BlocksFromDifferentSectionsGiveTheSameBits) {
  const DomainSpec s = latticeSpec();
  const Contour c1 = circleSection(0.10, 0, 512), c2 = circleSection(0.14, 0.02, 512), c3 = circleSection(0.12, 0, 512);
  const auto b1 = CauchySolver::fixedBlock(buildDomain(&c1, s)), b2 = CauchySolver::fixedBlock(buildDomain(&c2, s));
  const Domain d = buildDomain(&c3, s);
  const CauchySolver s1(d, b1), s2(d, b2);
  const std::size_t n = d.size();
  std::vector<double> phi(n), psi(n);
  for (std::size_t i = 0; i < n; ++i) phi[i] = std::sin(0.3 * static_cast<double>(i)), psi[i] = std::cos(0.7 * static_cast<double>(i));
  const auto f1 = s1.solve(phi, psi), f2 = s2.solve(phi, psi);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(f1[i], f2[i]) << i;
  EXPECT_EQ(s1.reciprocalCondition(), s2.reciprocalCondition());
}

// The known values' map on the block path gives its solve to round-off.
TEST(FixedBlock, KnownMapOnTheBlockPath) {
  const DomainSpec s = latticeSpec();
  const Contour c = circleSection(0.12, 0, 512);
  const Domain d = buildDomain(&c, s);
  const auto block = CauchySolver::fixedBlock(d);
  const CauchySolver a(d, block);
  CauchySolver b(d, block);
  b.formKnownMap();
  EXPECT_LT(solutionDifference(b, a, 3), 1e-13);
}

// Coincident body nodes: refused on the block path as on the dense one.
TEST(FixedBlock, CoincidentBodyNodesAreRefusedOnTheBlockPath) {
  const DomainSpec s = latticeSpec();
  const Contour c = circleSection(0.14, 0, 512);
  const auto block = CauchySolver::fixedBlock(buildDomain(&c, s));
  for (int other : {11, 30}) {
    Domain d = buildDomain(&c, s);
    d.z[d.body[other]] = d.z[d.body[10]];
    try {
      const CauchySolver cs(d, block);
      FAIL() << "no throw for body nodes 10 and " << other << " at one point (rcond " << cs.reciprocalCondition()
             << ", block path " << cs.usesFixedBlock() << ")";
    } catch (const ssfsrvm::NumericalFault& e) {
      EXPECT_NE(std::string(e.what()).find("ill-conditioned"), std::string::npos) << e.what();
    }
  }
}

// SectionFlow takes the block path by itself when the spec lays fixed nodes (no change for its owner).
TEST(FixedBlock, SectionFlowUsesTheBlockForALatticeSpec) {
  FlowSpec f;
  f.domain = latticeSpec();
  const Contour c = circleSection(0.13, 0, 512);
  const SectionFlow flow(&c, f);
  EXPECT_TRUE(flow.solver().usesFixedBlock());
  const CauchySolver dense(flow.domain());
  const Mat3d ad = addedMassMatrix(dense, f.ref, f.rho);
  EXPECT_LT((flow.addedMass() - ad).norm(), 1e-12 * ad.norm());
  f.domain.fs_fixed_from = 0;
  EXPECT_FALSE(SectionFlow(&c, f).solver().usesFixedBlock());
}

// The lattice layout is a discretisation of the same problem: against a refined default layout (4x the
// body panels, 1/4 of the near spacing, half fs_dx, growth 1.05) its sway and heave added masses are no
// further off than the default layout's at the same resolution (+ 0.05 % of the value). Measured
// (2026-12-14): sway R 0.10 default +0.63 %, lattice +0.38 %; R 0.14 +0.36 % / +0.18 %; heave within 0.03 %.
TEST(FixedBlock, LatticeLayoutIsNoCoarserThanTheDefaultOne) {
  for (double R : {0.10, 0.14}) {
    const Contour c = circleSection(R, 0, 512);
    FlowSpec f;
    f.domain = latticeSpec(80);
    const SectionFlow lattice(&c, f);
    ASSERT_TRUE(lattice.solver().usesFixedBlock());
    f.domain.fs_fixed_from = 0;
    const SectionFlow plain(&c, f);
    f.domain.body_panels = 320, f.domain.fs_dx_near = 0.0025, f.domain.fs_dx = 0.039, f.domain.fs_growth = 1.05;
    const SectionFlow fine(&c, f);
    for (int k = 0; k < 2; ++k) {
      const double ref = fine.addedMass()(k, k), a = plain.addedMass()(k, k), b = lattice.addedMass()(k, k);
      EXPECT_LE(std::abs(b - ref), std::abs(a - ref) + 5e-4 * ref) << "R " << R << " mode " << k << ": default " << a
                                                                       << ", lattice " << b << ", refined " << ref;
    }
  }
}
