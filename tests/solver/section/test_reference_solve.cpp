// A changed section solved through the reference path (CauchySolver(domain, block, reference),
// FlowSpec::reference_solve): GMRES on the band's Schur complement preconditioned by the factorised
// Schur complement of an earlier section. The solutions must be the dense LU's to round-off, the
// refactorisation rule must act, bad geometry must still be refused, and a sequence rebuilt from a
// checkpointed reference section must repeat bit for bit; the flow keeps an evaluation only for the same state.
#include <gtest/gtest.h>

#include <random>

#include "solver/common/error.hpp"
#include "solver/section/cauchy_solver.hpp"
#include "solver/section/loads.hpp"
#include "solver/section/section_flow.hpp"
#include "support/fixed_lattice.hpp"

using namespace ssfsrvm::section;

namespace {

DomainSpec latticeSpec(int panels = 80) { return test::latticeSpec(panels); }
using test::solutionDifference;

// A plane's sections one after another: growing (a hull entering the plane) or heaving.
std::vector<Contour> growing(int n) {
  std::vector<Contour> v;
  for (int k = 0; k < n; ++k) v.push_back(circleSection(0.12 + 0.0005 * k, 0, 1024));
  return v;
}
std::vector<Contour> heaving(int n) {
  std::vector<Contour> v;
  for (int k = 0; k < n; ++k) v.push_back(circleSection(0.14, 0.02 * std::sin(0.3 * k), 1024));
  return v;
}

// One station step on a flow: the loads' evaluation and an RK4 step of a seeded surface state.
struct Trace {
  Vec3d rest;
  Eigen::VectorXd eta, phi;
  Mat3d added;
};
Trace stepOn(const SectionFlow& flow) {
  Trace t;
  const auto m = static_cast<Eigen::Index>(flow.surfaceSize());
  t.eta.resize(m), t.phi.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double y = flow.surfaceY(static_cast<std::size_t>(i));
    t.eta(i) = 1e-3 * std::sin(7 * y), t.phi(i) = 1e-3 * std::cos(5 * y);
  }
  t.rest = flow.evaluate(0.1, t.eta, t.phi, Vec3d(0.01, -0.02, 0.05)).rest;
  stepSurfaceRk4(flow, 0.1, 0.01, t.eta, t.phi, [](double s) { return Vec3d(0.01, -0.02 + 0.01 * s, 0.05); });
  t.added = flow.addedMass();
  return t;
}

void expectSameBits(const Trace& a, const Trace& b, const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a.rest(k), b.rest(k)) << what << " rest " << k;
  ASSERT_EQ(a.eta.size(), b.eta.size()) << what;
  for (Eigen::Index i = 0; i < a.eta.size(); ++i) {
    ASSERT_EQ(a.eta(i), b.eta(i)) << what << " eta " << i;
    ASSERT_EQ(a.phi(i), b.phi(i)) << what << " phi " << i;
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(a.added(i, j), b.added(i, j)) << what << " added mass " << i << j;
}

}  // namespace

// Over a growing and a heaving sequence (each section from the one before, as a plane passes them on),
// every solution is the dense LU's to 1e-12 (relative max; measured 2026-12-14: up to ~5e-13), the
// added mass too, and the rcond estimate is within the estimators' factor of the dense one.
TEST(ReferenceSolve, ChangedSectionsGiveTheDenseSolution) {
  const DomainSpec s = latticeSpec();
  for (const auto& [name, seq] : {std::pair{"growing", growing(12)}, std::pair{"heaving", heaving(12)}}) {
    const auto block = CauchySolver::fixedBlock(buildDomain(&seq.front(), s));
    ASSERT_TRUE(block);
    std::shared_ptr<const CauchySolver> ref = std::make_shared<CauchySolver>(buildDomain(&seq.front(), s), block);
    int by_reference = 0;
    for (std::size_t k = 1; k < seq.size(); ++k) {
      const Domain d = buildDomain(&seq[k], s);
      const auto c = std::make_shared<CauchySolver>(d, block, ref);
      const CauchySolver dense(d);
      if (c->usesReference()) {
        ++by_reference;
        EXPECT_GT(c->probeIterations(), 0) << name << " " << k;
        EXPECT_LE(c->probeIterations(), CauchySolver::kRefactorIterations) << name << " " << k;
      } else {
        ref = c;  // refactorised: the reference for the next sections
      }
      EXPECT_LT(solutionDifference(*c, dense, 11 + k), 1e-12) << name << " section " << k;
      const Mat3d ad = addedMassMatrix(dense, 0.0, 1000.0), ar = addedMassMatrix(*c, 0.0, 1000.0);
      EXPECT_LT((ad - ar).norm(), 1e-12 * ad.norm()) << name << " " << k;
      EXPECT_GT(c->reciprocalCondition(), 0.3 * dense.reciprocalCondition()) << name << " " << k;
      EXPECT_LT(c->reciprocalCondition(), 3.0 * dense.reciprocalCondition()) << name << " " << k;
      EXPECT_EQ(c->fallbackCount(), 0) << name << " " << k;
    }
    EXPECT_GE(by_reference, 6) << name << ": the reference path should carry most of these small changes";
  }
}

// Several problems side by side on the reference path: each the dense solution to round-off.
TEST(ReferenceSolve, SolvesSideBySide) {
  const DomainSpec s = latticeSpec();
  const Contour c0 = circleSection(0.13, 0, 1024), c1 = circleSection(0.1305, 0, 1024);
  const auto block = CauchySolver::fixedBlock(buildDomain(&c0, s));
  const auto ref = std::make_shared<CauchySolver>(buildDomain(&c0, s), block);
  const Domain d = buildDomain(&c1, s);
  const CauchySolver c(d, block, ref), dense(d);
  ASSERT_TRUE(c.usesReference());
  const std::size_t n = d.size();
  std::vector<std::vector<double>> phi(3, std::vector<double>(n)), psi(3, std::vector<double>(n));
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t i = 0; i < n; ++i)
      phi[k][i] = std::sin(0.1 * static_cast<double>(i * (k + 1))), psi[k][i] = std::cos(0.2 * static_cast<double>(i + k));
  const auto f = c.solve({&phi[0], &phi[1], &phi[2]}, {&psi[0], &psi[1], &psi[2]});
  for (std::size_t k = 0; k < 3; ++k) {
    const auto g = dense.solve(phi[k], psi[k]);
    double diff = 0, scale = 0;
    for (std::size_t i = 0; i < n; ++i) diff = std::max(diff, std::abs(f[k][i] - g[i])), scale = std::max(scale, std::abs(g[i]));
    EXPECT_LT(diff / scale, 1e-12) << k;
  }
}

// The rule: a section far from the reference (a jump of the radius), or of another band layout
// (another body panel count), is factorised; that flow then is its own reference and the next
// flow's. Also the refactorisation limit of the spec is what decides.
TEST(ReferenceSolve, RefactorisationRule) {
  FlowSpec f;
  f.domain = latticeSpec();
  f.reference_solve = true;
  const Contour a = circleSection(0.12, 0, 1024), near = circleSection(0.1205, 0, 1024), far = circleSection(0.20, 0, 1024);
  const SectionFlow first(&a, f);
  ASSERT_TRUE(first.reference());
  EXPECT_FALSE(first.solver().usesReference());
  EXPECT_EQ(first.referenceSection(), nullptr);  // its own
  const SectionFlow second(&near, f, nullptr, first.reference());
  EXPECT_TRUE(second.solver().usesReference());
  ASSERT_NE(second.referenceSection(), nullptr);
  EXPECT_EQ(second.referenceSection()->points, a.points);
  EXPECT_EQ(second.reference(), first.reference());
  const SectionFlow jump(&far, f, nullptr, second.reference());
  EXPECT_FALSE(jump.solver().usesReference()) << "probe " << jump.solver().probeIterations();
  EXPECT_EQ(jump.referenceSection(), nullptr);
  EXPECT_NE(jump.reference(), first.reference());
  // Another body panel count: another band, refactorised without a probe.
  FlowSpec g = f;
  g.domain.body_panels = 90;
  const SectionFlow other(&near, g, nullptr, first.reference());
  EXPECT_FALSE(other.solver().usesReference());
  EXPECT_EQ(other.solver().probeIterations(), 0);
  // The limit: with 1 iteration allowed the small change is factorised too.
  FlowSpec h = f;
  h.reference_iterations = 1;
  EXPECT_FALSE(SectionFlow(&near, h, nullptr, first.reference()).solver().usesReference());
  // Off, or without a block: no reference at all.
  FlowSpec off = f;
  off.reference_solve = false;
  EXPECT_FALSE(SectionFlow(&a, off).reference());
  off = f;
  off.domain.fs_fixed_from = 0;
  EXPECT_FALSE(SectionFlow(&a, off).reference());
}

// Coincident body nodes with a valid reference: refused as on the dense and block paths.
TEST(ReferenceSolve, CoincidentBodyNodesAreRefused) {
  const DomainSpec s = latticeSpec();
  const Contour c = circleSection(0.14, 0, 1024);
  const auto block = CauchySolver::fixedBlock(buildDomain(&c, s));
  const auto ref = std::make_shared<CauchySolver>(buildDomain(&c, s), block);
  for (int other : {11, 30}) {
    Domain d = buildDomain(&c, s);
    d.z[d.body[other]] = d.z[d.body[10]];
    try {
      const CauchySolver cs(d, block, ref);
      FAIL() << "no throw for body nodes 10 and " << other << " at one point (rcond " << cs.reciprocalCondition()
             << ", reference path " << cs.usesReference() << ")";
    } catch (const ssfsrvm::NumericalFault& e) {
      EXPECT_NE(std::string(e.what()).find("ill-conditioned"), std::string::npos) << e.what();
    }
  }
}

// Determinism: the same sequence twice gives the same bits; and a sequence "checkpointed" after
// section k (the flow's body and referenceSection(), what a station would save) and rebuilt from
// them (restoreReference) continues bit for bit, through a refactorisation too.
TEST(ReferenceSolve, RestoredSequenceRepeatsBitForBit) {
  FlowSpec f;
  f.domain = latticeSpec();
  f.reference_solve = true;
  f.reference_iterations = 6;  // so that the 16 sections refactorise at least once
  std::vector<Contour> seq;
  for (int k = 0; k < 16; ++k) seq.push_back(circleSection(0.12 + 0.0015 * k, 0.005 * std::sin(0.4 * k), 1024));
  auto run = [&](std::size_t from, std::unique_ptr<SectionFlow> flow, std::vector<Trace>& out, int& refactorised) {
    for (std::size_t k = from; k < seq.size(); ++k) {
      auto next = std::make_unique<SectionFlow>(&seq[k], f, nullptr, flow ? flow->reference() : nullptr);
      if (flow && !next->solver().usesReference()) ++refactorised;
      out.push_back(stepOn(*next));
      flow = std::move(next);
    }
    return flow;
  };
  std::vector<Trace> a, b;
  int ra = 0, rb = 0;
  run(0, nullptr, a, ra);
  run(0, nullptr, b, rb);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) expectSameBits(a[k], b[k], "repeat, section " + std::to_string(k));
  EXPECT_GE(ra, 1) << "the rule should have refactorised somewhere in the sequence";
  EXPECT_LT(ra, 14) << "and used the reference for most";
  for (std::size_t at : {std::size_t(3), std::size_t(8), std::size_t(12)}) {
    // The original up to section `at`, then its checkpoint: the body and the reference's section.
    std::unique_ptr<SectionFlow> flow;
    for (std::size_t k = 0; k <= at; ++k)
      flow = std::make_unique<SectionFlow>(&seq[k], f, nullptr, flow ? flow->reference() : nullptr);
    const Contour body = seq[at];
    const std::optional<Contour> ref_body =
        flow->referenceSection() ? std::optional<Contour>(*flow->referenceSection()) : std::nullopt;
    flow.reset();
    auto restored = std::make_unique<SectionFlow>(&body, f, nullptr,
                                                  ref_body ? SectionFlow::restoreReference(*ref_body, f) : nullptr);
    EXPECT_EQ(restored->solver().usesReference(), ref_body.has_value()) << at;
    expectSameBits(stepOn(*restored), a[at], "restored at " + std::to_string(at));
    std::vector<Trace> c;
    int rc = 0;
    run(at + 1, std::move(restored), c, rc);
    for (std::size_t k = 0; k < c.size(); ++k) expectSameBits(c[k], a[at + 1 + k], "after a restore at " + std::to_string(at) + ", section " + std::to_string(at + 1 + k));
  }
}

// The existing paths keep their bits: the flow's added mass is addedMassMatrix's to the bit, with
// and without the block, and reference_solve changes nothing for a flow given no reference.
TEST(ReferenceSolve, ExistingPathsKeepTheirBits) {
  FlowSpec f;
  f.domain = latticeSpec();
  const Contour c = circleSection(0.13, 0, 1024);
  for (double fixed_from : {0.25, 0.0}) {
    f.domain.fs_fixed_from = fixed_from;
    f.reference_solve = false;
    const SectionFlow plain(&c, f);
    const Mat3d a = addedMassMatrix(plain.solver(), f.ref, f.rho);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_EQ(plain.addedMass()(i, j), a(i, j)) << fixed_from;
    f.reference_solve = true;
    const SectionFlow first(&c, f);
    expectSameBits(stepOn(first), stepOn(plain), "reference_solve on the first section, fixed_from " + std::to_string(fixed_from));
  }
}

// SectionFlow::evaluate keeps its last result (a station's loads() and its RK4 step's first stage
// evaluate the same state): the same arguments give the same bits as a fresh flow's evaluation, and
// a new body stream function or its rate, or other arguments, are evaluated anew.
TEST(ReferenceSolve, EvaluationKeptOnlyForTheSameState) {
  FlowSpec f;
  f.domain = latticeSpec();
  f.reference_solve = true;
  const Contour c = circleSection(0.13, 0, 1024);
  SectionFlow flow(&c, f);
  const SectionFlow fresh(&c, f);
  const auto m = static_cast<Eigen::Index>(flow.surfaceSize());
  Eigen::VectorXd eta(m), phi(m);
  for (Eigen::Index i = 0; i < m; ++i) eta(i) = 1e-3 * std::sin(7 * flow.surfaceY(static_cast<std::size_t>(i))), phi(i) = 1e-3 * std::cos(3.0 * static_cast<double>(i));
  const Vec3d v(0.01, -0.02, 0.05);
  auto same = [](const SectionFlow::Evaluation& a, const SectionFlow::Evaluation& b) {
    return a.rest == b.rest && a.deta == b.deta && a.dphi == b.dphi;
  };
  const auto a = flow.evaluate(0.1, eta, phi, v);
  const long solves = flow.solver().solveCount();
  EXPECT_TRUE(same(flow.evaluate(0.1, eta, phi, v), a));
  EXPECT_EQ(flow.solver().solveCount(), solves) << "the same state: the kept result, no solve";
  EXPECT_TRUE(same(fresh.evaluate(0.1, eta, phi, v), a));
  EXPECT_FALSE(same(flow.evaluate(0.1, eta, phi, Vec3d(0.01, -0.02, 0.06)), a));
  (void)flow.evaluate(0.2, eta, phi, v);  // another time (the same result here: no patch), solved again
  EXPECT_GT(flow.solver().solveCount(), solves + 2);
  Eigen::VectorXd eta2 = eta;
  eta2(m / 2) += 1e-4;
  EXPECT_FALSE(same(flow.evaluate(0.1, eta2, phi, v), a));
  EXPECT_TRUE(same(flow.evaluate(0.1, eta, phi, v), a));
  // A deforming contour's stream function and its rate change the body data: not the kept result.
  std::vector<double> psi(flow.domain().size(), 0.0), rate(flow.domain().size(), 0.0);
  for (int b : flow.domain().body) psi[b] = 1e-3 * flow.domain().z[b].real(), rate[b] = 2e-3 * flow.domain().z[b].imag();
  flow.setBodyStreamFunction(psi);
  const auto b1 = flow.evaluate(0.1, eta, phi, v);
  EXPECT_FALSE(same(b1, a));
  flow.setBodyStreamFunctionRate(rate);
  const auto b2 = flow.evaluate(0.1, eta, phi, v);
  EXPECT_NE(b2.rest, b1.rest);
  SectionFlow other(&c, f);
  other.setBodyStreamFunction(psi), other.setBodyStreamFunctionRate(rate);
  EXPECT_TRUE(same(other.evaluate(0.1, eta, phi, v), b2));
}

// The band's matrices reuse freed buffers of earlier solvers (CauchySolver::PooledRows): a solver's
// bits must not depend on what those buffers held. The same section after another section's solvers
// (their buffers in the pool) and after none gives the same solution to the bit, on the reference and
// the block path.
TEST(ReferenceSolve, ReusedBuffersDoNotCarryOver) {
  const DomainSpec s = latticeSpec();
  const Contour c0 = circleSection(0.13, 0, 1024), c1 = circleSection(0.1305, 0, 1024), c2 = circleSection(0.131, 0, 1024);
  const auto block = CauchySolver::fixedBlock(buildDomain(&c0, s));
  ASSERT_TRUE(block);
  const auto ref = std::make_shared<CauchySolver>(buildDomain(&c0, s), block);
  ref->prepareAsReference();
  const Domain d1 = buildDomain(&c1, s), d2 = buildDomain(&c2, s);
  std::vector<double> pk(d1.size()), sk(d1.size());
  for (std::size_t i = 0; i < pk.size(); ++i) pk[i] = std::sin(0.1 * static_cast<double>(i)), sk[i] = std::cos(0.3 * static_cast<double>(i));
  auto solveOn = [&](const Domain& d, bool by_reference) {
    const auto c = by_reference ? std::make_unique<CauchySolver>(d, block, ref) : std::make_unique<CauchySolver>(d, block);
    EXPECT_EQ(c->usesReference(), by_reference);
    return c->solve(pk, sk);
  };
  for (const bool by_reference : {true, false}) {
    const auto first = solveOn(d1, by_reference);
    (void)solveOn(d2, by_reference);  // its buffers, holding another section's rows, go to the pool
    const auto again = solveOn(d1, by_reference);
    ASSERT_EQ(first.size(), again.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
      ASSERT_EQ(first[i].real(), again[i].real()) << by_reference << " node " << i;
      ASSERT_EQ(first[i].imag(), again[i].imag()) << by_reference << " node " << i;
    }
  }
}
