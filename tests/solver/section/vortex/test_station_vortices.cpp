// The blob field of a free-surface station (solver/section/vortex/station_vortices) and the parts of
// its vortex-force load that must hold exactly (the surface term, the mode gradients).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <fmt/format.h>
#include <numbers>
#include <random>

#include "solver/common/error.hpp"
#include "solver/section/vortex/station_vortices.hpp"
#include "solver/section/vortex/viscous_roll.hpp"
#include "support/circle_tank.hpp"

using namespace ssfsrvm::section;

namespace {
double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}
}  // namespace

// A half-immersed circle (R 0.14 m, 60 panels) rolling at 1 rad/s in calm water: the slip is
// omega R = 0.14 m/s everywhere. One creation step (blobs one core = 0.01 m off the wall, none within
// 3 cores of the surface) must take the rms slip under half of that (measured 0.047). Four more
// creations keep the slip and the total circulation bounded (within 10% of the first step's).
// Also checked: a cut down to the bottom instead of the counter-vortex left the slip unchanged.
TEST(StationVortices, CreationCancelsMostOfTheSlipOfARollingCircle) {
  const Contour body = circleSection(0.14, 0, 1024);
  FlowSpec f = ssfsrvm::test::circleTank();
  auto vort = std::make_shared<vortex::StationVortices>(1e-6, 0.01, 1000, 1);
  vort->setCentre({0, -0.07});
  const SectionFlow flow(&body, f, vort);
  const Eigen::VectorXd phi = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize()));
  const Vec3d vel(0, 0, 1.0);
  const double before = rms(vort->slip(flow, flow.solveBoundary(phi, vel), vel));
  vort->step(flow, phi, vel, &body, 1e-5);
  const double after = rms(vort->slip(flow, flow.solveBoundary(phi, vel), vel));
  const double circ1 = vort->budget().total;
  for (int i = 0; i < 4; ++i) vort->step(flow, phi, vel, &body, 1e-5);
  const double later = rms(vort->slip(flow, flow.solveBoundary(phi, vel), vel));
  fmt::print("rolling circle: rms slip {:.4f} -> {:.4f} -> {:.4f} m/s, circulation {:.4g} -> {:.4g} m^2/s\n", before, after,
             later, circ1, vort->budget().total);
  EXPECT_NEAR(before, 0.14, 0.005);
  EXPECT_LT(after, 0.5 * before);
  EXPECT_LT(later, 0.5 * before);
  EXPECT_NEAR(vort->budget().total, circ1, 0.1 * std::abs(circ1));
  EXPECT_LT(std::abs(vort->budget().residual()), 1e-12);
}

namespace {
// The rolling circle of the test above, as a flow with its field.
struct RollingCircle {
  Contour body = circleSection(0.14, 0, 1024);
  FlowSpec f = ssfsrvm::test::circleTank();
  std::shared_ptr<vortex::StationVortices> vort;
  std::unique_ptr<SectionFlow> flow;
  explicit RollingCircle(std::uint64_t seed) {
    vort = std::make_shared<vortex::StationVortices>(1e-6, 0.01, 1000, seed);
    vort->setCentre({0, -0.07});
    flow = std::make_unique<SectionFlow>(&body, f, vort);
  }
};
}  // namespace

// The wall potential W (the wall velocity integrated along the wall from the starboard waterline,
// station_vortices.hpp). Without blobs it is the potential phi_p on the body nodes (to round-off).
// With blobs, W(port) - Phi(port) closes the circuit wall + surface + walls + bottom, which runs with
// the fluid on its right (clockwise), so it is minus the circulation of the fluid inside it: the
// blobs' total, less the part of the Gaussian cores that lies inside the body (born one core off
// the wall: (1 - erf(1)) / 2 = 8% of a fresh blob). Measured after 5 creations: 0.05715 against
// -0.06179 (92%); accepted within 15% of the total.
TEST(StationVortices, WallPotentialClosesOnTheCirculation) {
  RollingCircle c(1);
  const Eigen::VectorXd phi = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(c.flow->surfaceSize()));
  const Vec3d vel(0, 0, 1.0);
  const auto f = c.flow->solveBoundary(phi, vel);
  double mis = 1;
  const auto w0 = c.vort->wallPotential(*c.flow, phi, vel, &mis);
  const auto& body = c.flow->domain().body;
  double worst = 0;
  for (std::size_t k = 0; k < body.size(); ++k) worst = std::max(worst, std::abs(w0[k] - f[body[k]].real()));
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(std::abs(mis), 1e-12);
  for (int i = 0; i < 5; ++i) c.vort->step(*c.flow, phi, vel, &c.body, 1e-3);
  c.vort->wallPotential(*c.flow, phi, vel, &mis);
  const double total = c.vort->budget().total;
  fmt::print("wall circuit {:.5g} m^2/s, blobs' total {:.5g} m^2/s\n", mis, total);
  EXPECT_GT(std::abs(total), 1e-3);
  EXPECT_NEAR(-mis, total, 0.15 * std::abs(total));
  EXPECT_LT(std::abs(c.vort->budget().residual()), 1e-12 * c.vort->budget().created_abs);
}

// A run repeats bit for bit from its seed (creation, Heun, walk, reflection), and another seed differs.
TEST(StationVortices, RepeatsBitForBitFromItsSeed) {
  auto run = [](std::uint64_t seed) {
    RollingCircle c(seed);
    const Eigen::VectorXd phi = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(c.flow->surfaceSize()));
    for (int i = 0; i < 4; ++i) c.vort->step(*c.flow, phi, Vec3d(0, 0, 1.0), &c.body, 1e-3);
    return std::make_pair(c.vort->positions(), c.vort->wallLoad());
  };
  const auto a = run(7), b = run(7), d = run(8);
  ASSERT_EQ(a.first.size(), b.first.size());
  ASSERT_FALSE(a.first.empty());
  for (std::size_t j = 0; j < a.first.size(); ++j) EXPECT_EQ(a.first[j], b.first[j]);
  EXPECT_EQ(a.second, b.second);
  bool differs = false;
  for (std::size_t j = 0; j < std::min(a.first.size(), d.first.size()); ++j) differs = differs || a.first[j] != d.first[j];
  EXPECT_TRUE(differs);
}

// Reflection keeps every blob out of the body (reflect tests only the body segments at the heights of
// each move, from bins by height: the same first crossing and the same inside-parity as the loops over
// all segments). A strong random walk (sqrt(2 nu dt) = 0.45 core a step) pushes many blobs at the wall.
TEST(StationVortices, ReflectionKeepsEveryBlobOutOfTheBody) {
  const Contour body = circleSection(0.14, 0, 1024);
  auto vort = std::make_shared<vortex::StationVortices>(1e-3, 0.01, 1000, 3);
  vort->setCentre({0, -0.07});
  const SectionFlow flow(&body, ssfsrvm::test::circleTank(), vort);
  const Eigen::VectorXd phi = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize()));
  for (int i = 0; i < 12; ++i) vort->step(flow, phi, Vec3d(0, 0, 1.0), &body, 1e-2);
  auto inBody = [&](cplx p) {  // the ray test over every segment
    bool in = false;
    const auto& q = body.points;
    for (std::size_t i = 0, j = q.size() - 1; i < q.size(); j = i++)
      if ((q[i].y() > p.imag()) != (q[j].y() > p.imag()) &&
          p.real() < q[j].x() + (p.imag() - q[j].y()) / (q[i].y() - q[j].y()) * (q[i].x() - q[j].x()))
        in = !in;
    return in;
  };
  ASSERT_GT(vort->positions().size(), 500u);
  std::size_t near = 0;
  for (cplx p : vort->positions()) {
    EXPECT_FALSE(inBody(p)) << p;
    near += std::abs(p) < 0.14 + 0.005;
  }
  EXPECT_GT(near, 50u);  // the walk did bring blobs to the wall
}

namespace {
SectionFlow halfCircleFlow() {
  const Contour body = circleSection(0.14, 0, 1024);
  return SectionFlow(&body, ssfsrvm::test::circleTank());
}
}  // namespace

// The pressure term of the vortex-force load (SectionFlow::surfaceRest, Green's reciprocity with the
// mode potentials) equals the potential formula's rest force without blobs, for a surface that is
// not calm (a seeded random eta and phi): the two are one load written two ways.
TEST(StationVortices, SurfaceRestIsThePotentialRestWithoutBlobs) {
  const SectionFlow flow = halfCircleFlow();
  const auto m = static_cast<Eigen::Index>(flow.surfaceSize());
  std::srand(7);
  Eigen::VectorXd eta = 0.01 * Eigen::VectorXd::Random(m), phi = 0.01 * Eigen::VectorXd::Random(m);
  const Vec3d vel(0.1, -0.05, 0.3);
  const Vec3d a = flow.surfaceRest(0.3, eta, phi), b = flow.evaluate(0.3, eta, phi, vel).rest;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a(k), b(k), 1e-9 * b.norm()) << k;
  EXPECT_GT(b.norm(), 0.0);
}

// grad X_k at points in the fluid (SectionFlow::modeVelocity): the central difference of the mode
// potential (CauchySolver::potentialAt) within 1e-5 of |grad X|, the treecode within 1e-6 of the direct sums;
// and dX_k/dn = n_k next to the body (the roll mode of a circle about its centre is zero).
TEST(StationVortices, ModeVelocityIsTheGradientOfTheModePotential) {
  const SectionFlow flow = halfCircleFlow();
  const std::vector<cplx> pts = {{0.2, -0.05}, {-0.17, -0.12}, {0.05, -0.25}, {0.6, -0.3}};
  const auto w = flow.modeVelocity(pts), wt = flow.modeVelocity(pts, 1e-8);
  const double h = 1e-6;
  for (int k = 0; k < 2; ++k)
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto& f = flow.modePotential(k);
      const double gy = (flow.solver().potentialAt(f, pts[i] + h).real() - flow.solver().potentialAt(f, pts[i] - h).real()) / (2 * h);
      const double gz = (flow.solver().potentialAt(f, pts[i] + cplx(0, h)).real() -
                         flow.solver().potentialAt(f, pts[i] - cplx(0, h)).real()) / (2 * h);
      EXPECT_NEAR(w[k][i].real(), gy, 1e-5 * std::abs(w[k][i])) << k << " " << i;
      EXPECT_NEAR(-w[k][i].imag(), gz, 1e-5 * std::abs(w[k][i])) << k << " " << i;
      EXPECT_NEAR(std::abs(wt[k][i] - w[k][i]), 0.0, 1e-6 * std::abs(w[k][i])) << k << " " << i;
    }
  // The shared traversal of the three modes gives each single treecode call to the bit.
  for (int k = 0; k < 3; ++k) {
    const auto single = flow.solver().velocityAt(flow.modePotential(k), pts, 1e-8);
    for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(wt[k][i], single[i]) << k << " " << i;
  }
  // Just off the body at angle theta below the surface: the normal component is n_k.
  const double th = -1.0;
  const cplx n = std::exp(cplx(0, th)), p = 0.1405 * n;
  const auto wn = flow.modeVelocity({p});
  EXPECT_NEAR((std::conj(wn[0][0]) * std::conj(n)).real(), n.real(), 0.02);
  EXPECT_NEAR((std::conj(wn[1][0]) * std::conj(n)).real(), n.imag(), 0.02);
  EXPECT_LT(std::abs(wn[2][0]), 0.02);
}

// The population control (population.hpp, StationVortices::kDefault*) in a forced roll of Ikeda's
// rectangle A at a coarse resolution (32 panels, 40 steps per period, 2 periods; viscous_roll.hpp):
// the merging keeps Kelvin's total, so the circulation of the blobs stays the budget's created minus
// removed to round-off, with the earlier control (fixed 1-core cells beyond 6 cores) and with the
// default one (0.0625-core cells in the wall layer, cells doubling with the distance beyond); and the
// default holds fewer blobs than the earlier control, which does not reach the wall layer, where
// the blobs accumulate (measured here 927 against 1 554 after 3 periods; bench_population at 120
// panels and 120 steps per period: 6 300-6 700 against 14 800 after 3). The bound on a merged blob's
// strength (kDefaultMergeMaxReynolds) keeps strong cells apart: 1 297 here, still under the earlier control.
TEST(StationVortices, PopulationControlKeepsKelvinAndBoundsTheWallLayer) {
  constexpr double kUnbounded = std::numeric_limits<double>::infinity();
  auto run = [](int levels, double near, double max_re) {
    std::size_t merged = 0;
    const auto r = ssfsrvm::section::test::viscousRoll(
        32, 40, 2, 3, 0.23, 3, 10, 1, 0,
        [&](vortex::StationVortices& v) {
          v.setMergeLevels(levels);
          v.setMergeNearCell(near);
          v.setMergeMaxReynolds(max_re);
        },
        [&](int, const vortex::StationVortices& v, const Contour&) { merged = v.mergedAway(); });
    return std::make_pair(r, merged);
  };
  using SV = vortex::StationVortices;
  const auto [earlier, merged_earlier] = run(0, 0.0, kUnbounded);  // fixed 1-core cells beyond 6 cores
  const auto [cells, merged_cells] = run(SV::kDefaultMergeLevels, SV::kDefaultMergeNearCell, kUnbounded);
  const auto [now, merged_now] = run(SV::kDefaultMergeLevels, SV::kDefaultMergeNearCell, SV::kDefaultMergeMaxReynolds);
  for (const auto* r : {&earlier, &cells, &now}) {
    EXPECT_NEAR(r->budget.residual(), 0.0, 1e-13 * r->budget.created_abs);
    EXPECT_GT(r->budget.created_abs, 0.0);
  }
  fmt::print("blobs after 3 periods: earlier control {}, the cells unbounded {}, with the strength bound {}\n", earlier.blobs,
             cells.blobs, now.blobs);
  EXPECT_GT(merged_cells, merged_earlier);
  EXPECT_LT(cells.blobs, 3 * earlier.blobs / 4) << "earlier control " << earlier.blobs;
  EXPECT_GT(merged_now, merged_earlier);
  EXPECT_LT(now.blobs, earlier.blobs);
  EXPECT_GT(now.blobs, cells.blobs);  // the bound keeps strong cells apart
}

namespace {

// The box section (B 0.4 m, d 0.2 m) of the wall-vorticity tests in its 1 m deep tank.
FlowSpec boxTankFlowSpec() {
  FlowSpec f;
  f.domain.depth = 1.0;
  f.domain.half_length = 3.0;
  f.domain.body_panels = 80;
  f.domain.fs_dx = 0.05;
  f.domain.fs_dx_near = 0.01;
  f.domain.fs_growth = 1.15;
  f.domain.closure_dx_max = 0.2;
  f.beach = {1.0, 6.0};
  return f;
}

}  // namespace

// The wall vorticity (friction and the viscous wall term) against a known field: blobs of core 5 mm on a
// 1 mm lattice filling a layer of uniform vorticity omega0 = 10 1/s, 0.06 m thick, under the flat bottom
// of a box section (B 0.4 m, d 0.2 m), from 0.15 m to port to 0.15 m to starboard. At the bottom's panel
// midpoints within 0.1 m of the centre the wall vorticity is omega0: the same-sign mirror images give it
// within 1 % (the lattice and the layer's edges 10 cores away); the one-sided kernel sum alone reads
// omega0 / 2 there (the half of each core inside the body), which fails this test.
TEST(StationVortices, WallVorticityOfAUniformLayerAtAFlatWall) {
  const Contour body = rectangleSection(0.40, 0.20, 0.0, 0.05);
  const FlowSpec f = boxTankFlowSpec();
  const double core = 0.005, a = 0.001, omega0 = 10.0;
  auto vort = std::make_shared<vortex::StationVortices>(1e-6, core, 1000, 1);
  vort->setCentre({0, -0.1});
  std::vector<cplx> z;
  std::vector<double> g;
  for (double y = -0.15 + a / 2; y < 0.15; y += a)
    for (double h = a / 2; h < 0.06; h += a) z.emplace_back(y, -0.20 - h), g.push_back(omega0 * a * a);
  vort->setBlobs(z, g);
  const SectionFlow flow(&body, f, vort);
  const Domain& d = flow.domain();
  const auto om = vort->wallVorticity(flow);
  int checked = 0;
  double worst = 0;
  for (std::size_t k = 0; k + 1 < d.body.size(); ++k) {
    const cplx m = 0.5 * (d.z[d.body[k]] + d.z[d.body[k + 1]]);
    if (std::abs(m.imag() + 0.20) > 1e-9 || std::abs(m.real()) > 0.1) continue;
    worst = std::max(worst, std::abs(om[k] / omega0 - 1));
    ++checked;
  }
  fmt::print("uniform layer at the bottom: {} midpoints, worst |omega_wall / omega0 - 1| = {:.4f}\n", checked, worst);
  EXPECT_GE(checked, 10);
  EXPECT_LT(worst, 0.01);
  EXPECT_THROW(vort->setBlobs({cplx(0, -0.3)}, {}), ssfsrvm::InputError);
}

// The wall vorticity visits only the panels within sqrt(750) cores of each blob (beyond, exp(-x) = 0
// exactly in double) with the blobs as the outer loop: every panel's sum must be the full loop's to the
// bit. Seeded blobs from the wall layer out to 60 cores, of both signs.
TEST(StationVortices, WallVorticityIsTheFullLoopsSumToTheBit) {
  const Contour body = rectangleSection(0.40, 0.20, 0.0, 0.05);
  const FlowSpec f = boxTankFlowSpec();
  const double core = 0.005;
  auto vort = std::make_shared<vortex::StationVortices>(1e-6, core, 1000, 1);
  vort->setCentre({0, -0.1});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<cplx> z;
  std::vector<double> g;
  for (int j = 0; j < 3000; ++j) {
    const double reach = j % 3 == 0 ? 60 * core : 3 * core;  // a third far out, the rest in the layer
    const cplx p(0.2 * u(rng) + reach * u(rng), -0.1 + 0.1 * u(rng) + reach * u(rng));
    z.push_back(p), g.push_back(1e-4 * u(rng));
  }
  vort->setBlobs(z, g);
  const SectionFlow flow(&body, f, vort);
  const Domain& d = flow.domain();
  const auto om = vort->wallVorticity(flow);
  ASSERT_EQ(om.size() + 1, d.body.size());
  const double d2 = core * core;
  std::size_t nonzero = 0;
  for (std::size_t k = 0; k < om.size(); ++k) {
    const cplx a = d.z[d.body[k]], b = d.z[d.body[k + 1]], m = 0.5 * (a + b), n = -cplx(0, 1) * (b - a);
    double s = 0;
    for (std::size_t j = 0; j < z.size(); ++j) {
      const double kernel = g[j] * std::exp(-std::norm(m - z[j]) / d2) / (std::numbers::pi * d2);
      s += ((z[j] - m) * std::conj(n)).real() > 0 ? 2 * kernel : kernel;
    }
    EXPECT_EQ(om[k], s) << k;
    nonzero += s != 0;
  }
  EXPECT_GT(nonzero, om.size() / 2);
}

// The distance to the body through the segments' height bins (the merging's) is distanceToContour's to
// the bit, at seeded points inside, near and far from the rolling circle's section.
TEST(StationVortices, DistanceToBodyIsDistanceToContour) {
  const Contour body = circleSection(0.14, 0, 1024);
  auto vort = std::make_shared<vortex::StationVortices>(1e-3, 0.01, 1000, 3);
  vort->setCentre({0, -0.07});
  const SectionFlow flow(&body, ssfsrvm::test::circleTank(), vort);
  const Eigen::VectorXd phi = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize()));
  vort->step(flow, phi, Vec3d(0, 0, 1.0), &body, 1e-2);  // gives it the body (its bins)
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 4000; ++i) {
    const double r = i % 2 ? 0.5 : 0.16;
    const cplx p(r * u(rng), r * 0.5 * (u(rng) - 1));
    EXPECT_EQ(vort->distanceToBody(body, p), vortex::StationVortices::distanceToContour(body, p)) << p;
  }
}

// The field's kept values (station_field.cpp) are the sums' own and go with any change of the blobs:
// after setBlobs the potential and velocity are those of a fresh station with the new blobs.
TEST(StationVortices, KeptFieldValuesFollowTheBlobs) {
  auto make = [](const std::vector<cplx>& z) {
    auto v = std::make_shared<vortex::StationVortices>(1e-6, 0.01, 1000, 1);
    v->setCentre({0, -0.1});
    v->setFieldTolerance(1e-6);
    v->setBlobs(z, std::vector<double>(z.size(), 1e-3));
    return v;
  };
  std::vector<cplx> z1, z2, pts;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int j = 0; j < 400; ++j) z1.emplace_back(0.3 * u(rng), -0.3 + 0.1 * u(rng)), z2.emplace_back(0.3 * u(rng), -0.3 + 0.1 * u(rng));
  for (int i = 0; i < 200; ++i) pts.emplace_back(0.5 * u(rng), -0.5 + 0.4 * u(rng));
  auto a = make(z1);
  std::vector<cplx> f1, w1, f1again, w1again, f2, w2, g2, x2;
  a->potential(pts, f1), a->velocity(pts, w1);
  a->potential(pts, f1again), a->velocity(pts, w1again);
  EXPECT_EQ(f1, f1again);
  EXPECT_EQ(w1, w1again);
  a->setBlobs(z2, std::vector<double>(z2.size(), 1e-3));
  a->potential(pts, f2), a->velocity(pts, w2);
  auto b = make(z2);
  b->potential(pts, g2), b->velocity(pts, x2);
  EXPECT_EQ(f2, g2);
  EXPECT_EQ(w2, x2);
  EXPECT_NE(f1, f2);
  EXPECT_NE(w1, w2);
}
