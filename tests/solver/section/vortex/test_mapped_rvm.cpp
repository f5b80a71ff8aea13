// The random vortex method around circle-mapped bodies (solver/section/vortex/mapped_rvm):
// repeatability, the circulation budget, no-slip after creation, shedding at a plate's edges.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fmt/format.h>

#include "solver/common/error.hpp"
#include "solver/section/vortex/mapped_rvm.hpp"

using namespace ssfsrvm::section::vortex;

namespace {
MappedRvmSpec smallCylinder(std::uint64_t seed) {
  MappedRvmSpec s;
  s.panels = 64;
  s.dt = 0.05;
  s.nu = 2.0 / 550;
  s.seed = seed;
  s.merge_every = 2;
  s.merge_from = 0.3;
  s.remove_beyond = 1.6;  // small, so that removals happen within the run
  return s;
}
}  // namespace

// Same seed: the same blobs bit for bit; another seed: a different walk.
TEST(MappedRvm, RepeatsBitForBitFromItsSeed) {
  MappedRvm a(smallCylinder(3)), b(smallCylinder(3)), c(smallCylinder(4));
  for (int n = 0; n < 20; ++n) a.step({-1, 0}, {-1, 0}), b.step({-1, 0}, {-1, 0}), c.step({-1, 0}, {-1, 0});
  ASSERT_EQ(a.size(), b.size());
  const auto za = a.positions(), zb = b.positions();
  for (std::size_t j = 0; j < za.size(); ++j) {
    ASSERT_EQ(za[j], zb[j]) << j;
    ASSERT_EQ(a.circulations()[j], b.circulations()[j]) << j;
  }
  EXPECT_EQ(a.impulse(), b.impulse());
  EXPECT_NE(a.impulse(), c.impulse());
}

// Kelvin: the blobs' total is zero to round-off after each creation while blobs are created, merged
// and removed (after a step it is minus what that step removed), and the budget closes: total =
// created - removed (residual within 1e-12 of the created |Gamma|).
TEST(MappedRvm, CirculationBudgetCloses) {
  MappedRvm m(smallCylinder(1));
  for (int n = 0; n < 40; ++n) m.step({-1, 0}, {-1, 0});
  const auto& b = m.budget();
  fmt::print("budget: created {:.3g} (|.| {:.3g}), removed {:.3g}, corrections {:.3g}, total {:.3g}, residual {:.3g}, {} blobs\n",
             b.created, b.created_abs, b.removed, b.correction, b.blobs_total, b.residual(), m.size());
  EXPECT_GT(std::abs(b.removed), 0.0);  // removals did happen
  EXPECT_LT(std::abs(b.residual()), 1e-12 * b.created_abs);
  EXPECT_LT(std::abs(b.blobs_total + b.removed_last), 1e-12 * b.created_abs);
}

// No-slip: right after the first creation (inviscid, a step too short for the blobs to move) the
// velocity on the wall, between the collocation points, is under 2.5% of the potential flow's 2 U.
TEST(MappedRvm, CreationCancelsTheSlip) {
  MappedRvmSpec s;
  s.panels = 128;
  s.dt = 1e-4;  // the blobs barely move: the wall sees the created layer
  s.diffuse = false;
  MappedRvm m(s);
  m.step({-1, 0}, {-1, 0});
  std::vector<cplx> p;
  for (int k = 0; k < 16; ++k) p.push_back(std::exp(cplx(0, 2 * M_PI * (k + 0.25) / 16)));
  const auto w = m.velocityAt(p, {1, 0});
  double worst = 0;
  for (std::size_t k = 0; k < p.size(); ++k) worst = std::max(worst, std::abs(w[k]));
  fmt::print("slip after creation: max |u| {:.3g} U (potential flow: up to 2 U)\n", worst);
  EXPECT_LT(worst, 0.05);
}

// A flat plate (a bilge keel alone, chord 4R = 0.2 m) oscillating normal to itself,
// V = V0 sin(omega t), KC = V0 T / chord = 2, nu = 1e-6. Shed vorticity = blobs more than a tenth
// of the chord off the plate's line (the attached layers of both faces excluded). At the peak speed
// (T/4) each edge's shed vorticity has a dominant sign (the starting vortex; the other sign, the
// secondary vorticity it induces, is measured at about a third of it). After the reversal at T/2 the
// edge sheds mainly the other sign: from T/2 to 3T/4 it grows more than the dominant one, and at
// 3T/4 it is at least half of it: the counter-rotating pair of the roll paper's fig. 4-5, from the
// creation alone (no shedding model).
TEST(MappedRvm, PlateShedsAPairAtReversal) {
  MappedRvmSpec s;
  s.shape = MappedShape::Plate;
  s.radius = 0.05;
  s.panels = 64;
  s.nu = 1e-6;
  const double chord = 0.2, period = 2.0, v0 = 2 * chord / period;
  s.dt = period / 120;
  MappedRvm m(s);
  auto shed = [&](int side) {
    double pos = 0, neg = 0;
    const auto z = m.positions();
    for (std::size_t j = 0; j < z.size(); ++j)
      if (side * z[j].real() > 0 && std::abs(z[j].imag()) > 0.1 * chord) (m.circulations()[j] > 0 ? pos : neg) += m.circulations()[j];
    return std::array<double, 2>{pos, -neg};
  };
  std::array<std::array<double, 2>, 2> at_quarter{}, at_half{};
  std::array<int, 2> dominant{};
  for (int n = 0; n < 90; ++n) {
    const double t0 = n * s.dt, t1 = t0 + s.dt;
    m.step({0, v0 * std::sin(2 * M_PI * t0 / period)}, {0, v0 * std::sin(2 * M_PI * t1 / period)});
    for (int e = 0; e < 2; ++e) {
      const auto v = shed(2 * e - 1);
      if (n + 1 == 30) at_quarter[e] = v, dominant[e] = v[0] > v[1] ? 0 : 1;
      if (n + 1 == 60) at_half[e] = v;
      if (n + 1 == 90) {
        const int d = dominant[e], o = 1 - d;
        fmt::print("plate edge {:+d}: shed (dominant, other) T/4 ({:.4g}, {:.4g}), T/2 ({:.4g}, {:.4g}), 3T/4 ({:.4g}, {:.4g}) m^2/s\n",
                   2 * e - 1, at_quarter[e][d], at_quarter[e][o], at_half[e][d], at_half[e][o], v[d], v[o]);
        EXPECT_GT(v[o] - at_half[e][o], v[d] - at_half[e][d]);
        EXPECT_GT(v[o], 0.5 * v[d]);
      }
    }
  }
  EXPECT_LT(std::abs(m.budget().blobs_total + m.budget().removed_last), 1e-12 * m.budget().created_abs);
}

TEST(MappedRvm, BadSpecIsAnInputError) {
  MappedRvmSpec s;
  s.dt = 0;
  EXPECT_THROW(MappedRvm{s}, ssfsrvm::InputError);
  s.dt = 0.1;
  s.panels = 33;
  EXPECT_THROW(MappedRvm{s}, ssfsrvm::InputError);
  s.panels = 32;
  s.wall_sheets = true;
  s.shape = MappedShape::Plate;  // the sheet layer is the circle's
  EXPECT_THROW(MappedRvm{s}, ssfsrvm::InputError);
  s.shape = MappedShape::Circle;
  s.nu = 0;  // sheets need diffusion
  EXPECT_THROW(MappedRvm{s}, ssfsrvm::InputError);
}

namespace {
MappedRvmSpec sheetCylinder(std::uint64_t seed) {
  MappedRvmSpec s = smallCylinder(seed);
  s.wall_sheets = true;
  return s;
}
}  // namespace

// The sheet layer: same seed, the same blobs and sheets bit for bit; another seed, another walk.
TEST(MappedRvm, SheetLayerRepeatsBitForBitFromItsSeed) {
  MappedRvm a(sheetCylinder(3)), b(sheetCylinder(3)), c(sheetCylinder(4));
  for (int n = 0; n < 20; ++n) a.step({-1, 0}, {-1, 0}), b.step({-1, 0}, {-1, 0}), c.step({-1, 0}, {-1, 0});
  ASSERT_GT(a.sheetCount(), 0u);
  ASSERT_GT(a.size(), 0u);  // sheets were released as blobs
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.sheetCount(), b.sheetCount());
  const auto za = a.positions(), zb = b.positions(), sa = a.sheetPositions(), sb = b.sheetPositions();
  for (std::size_t j = 0; j < za.size(); ++j) {
    ASSERT_EQ(za[j], zb[j]) << j;
    ASSERT_EQ(a.circulations()[j], b.circulations()[j]) << j;
  }
  for (std::size_t j = 0; j < sa.size(); ++j) ASSERT_EQ(sa[j], sb[j]) << j;
  EXPECT_EQ(a.impulse(), b.impulse());
  EXPECT_EQ(a.vortexForce(), b.vortexForce());
  EXPECT_NE(a.impulse(), c.impulse());
}

// The sheet layer keeps Kelvin (blobs + sheets total zero after each creation; after a step minus
// what it removed) and the budget closes, with removals; the sheets stay within delta_L =
// 4 sqrt(2 nu dt) of the wall, and sheets made at the wall put no impulse in (no creation jump).
TEST(MappedRvm, SheetLayerKeepsKelvinAndItsThickness) {
  const MappedRvmSpec s = sheetCylinder(1);
  MappedRvm m(s);
  const double delta_l = 4 * std::sqrt(2 * s.nu * s.dt);
  EXPECT_DOUBLE_EQ(m.sheetThickness(), delta_l);
  for (int n = 0; n < 40; ++n) {
    m.step({-1, 0}, {-1, 0});
    EXPECT_EQ(m.creationImpulse(), cplx(0, 0));
  }
  const auto& b = m.budget();
  fmt::print("sheet layer: {} sheets ({:.3g} m^2/s), {} blobs; created {:.3g} (|.| {:.3g}), removed {:.3g}, corrections {:.3g}, "
             "total {:.3g}, residual {:.3g}\n",
             m.sheetCount(), m.sheetCirculation(), m.size(), b.created, b.created_abs, b.removed, b.correction, b.blobs_total,
             b.residual());
  EXPECT_GT(std::abs(b.removed), 0.0);
  EXPECT_LT(std::abs(b.residual()), 1e-12 * b.created_abs);
  EXPECT_LT(std::abs(b.blobs_total + b.removed_last), 1e-12 * b.created_abs);
  double highest = 0;
  for (cplx p : m.sheetPositions()) highest = std::max(highest, std::abs(p) - s.radius);
  EXPECT_LE(highest, delta_l);
  EXPECT_GT(highest, 0.25 * delta_l);  // they do walk up
}
