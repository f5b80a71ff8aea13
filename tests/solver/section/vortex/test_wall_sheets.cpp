// The wall layer of vortex sheets (solver/section/vortex/wall_sheets): the layer's own unit tests on a
// flat wall (Stokes' first problem, exact solution u = U erf(y / sqrt(4 nu t)), wall vorticity
// U / sqrt(pi nu t)), and the station with sheets: no-slip after creation, the circulation budget,
// repeats and checkpoints bit for bit, corner release.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "solver/common/error.hpp"
#include "solver/section/body_motion.hpp"
#include "solver/section/domain.hpp"
#include "solver/section/shapes2d.hpp"
#include "solver/section/vortex/station_vortices.hpp"
#include "solver/section/vortex/wall_sheets.hpp"
#include "support/circle_tank.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::section;
using cplx = std::complex<double>;

namespace {

// A straight wall of `panels` panels of length `ds` along x, every panel creating, no corners.
vortex::WallChain flatWall(int panels, double ds) {
  vortex::WallChain w;
  for (int k = 0; k <= panels; ++k) w.node.push_back(cplx(k * ds, 0)), w.arc.push_back(k * ds);
  w.tangent.assign(static_cast<std::size_t>(panels), cplx(1, 0));
  w.creates.assign(static_cast<std::size_t>(panels), true);
  w.corner.assign(static_cast<std::size_t>(panels + 1), false);
  return w;
}

// The relative velocity u(y) on panel k: U - the sheets above y, each by its overlap with the panel.
double profile(const vortex::WallSheets& sh, const vortex::WallChain& w, std::size_t k, double U, double y) {
  double u = U;
  for (std::size_t j = 0; j < sh.size(); ++j) {
    if (sh.heights()[j] <= y) continue;
    const double a = sh.arcs()[j] - 0.5 * sh.lengths()[j], b = sh.arcs()[j] + 0.5 * sh.lengths()[j];
    u -= sh.strengths()[j] * std::max(0.0, std::min(b, w.arc[k + 1]) - std::max(a, w.arc[k])) / w.length(k);
  }
  return u;
}

struct StokesFirst {
  double rms_profile_error = 0;   // of the middle panels' mean profile over y in (0, 3 sqrt(4 nu t)], relative to U
  double wall_vorticity = 0;      // the layer's estimate, mean over the middle panels
  double exact_vorticity = 0;     // U / sqrt(pi nu t)
  double slip_after_creation = 0; // largest |U - defect| on the panels right after a creation
};

// The wall slip U (the fluid relative to the wall) switched on at t = 0; `steps` steps of dt.
StokesFirst stokesFirst(std::uint64_t seed, int steps, double split) {
  const double nu = 1e-6, U = 0.01, dt = 0.1, ds = 0.05;
  const int panels = 40;
  const auto w = flatWall(panels, ds);
  vortex::WallSheets sh(nu, 1.0);  // thick: nothing leaves in the test's time
  vortex::RandomWalk walk(seed);
  const std::vector<double> outer(static_cast<std::size_t>(panels), U);
  std::vector<double> u, v;
  std::vector<vortex::SheetRelease> out;
  StokesFirst r;
  for (int n = 0; n < steps; ++n) {
    sh.create(w, outer, U / split);
    if (n + 1 == steps) {
      const auto d = sh.wallDefect(w);
      for (std::size_t k = 0; k < d.size(); ++k) r.slip_after_creation = std::max(r.slip_after_creation, std::abs(U - d[k]));
      break;
    }
    sh.velocities(w, outer, u, v);
    sh.move(w, u, v, dt, walk, out);
  }
  EXPECT_TRUE(out.empty());
  // The state after `steps` creations has diffused for (steps - 1) dt; the wall estimate spreads it one dt more.
  const double t = (steps - 1) * dt, L = std::sqrt(4 * nu * t);
  double e2 = 0;
  int m = 0;
  for (int i = 1; i <= 30; ++i) {  // the profile averaged over the middle panels
    const double y = 3 * L * i / 30.0;
    double mean = 0;
    for (std::size_t k = 10; k < 30; ++k) mean += profile(sh, w, k, U, y) / 20;
    const double e = (mean - U * std::erf(y / L)) / U;
    e2 += e * e, ++m;
  }
  r.rms_profile_error = std::sqrt(e2 / m);
  const auto om = sh.wallVorticity(w, dt);
  for (std::size_t k = 10; k < 30; ++k) r.wall_vorticity += om[k] / 20;
  r.exact_vorticity = U / std::sqrt(std::numbers::pi * nu * (t + dt));
  return r;
}

}  // namespace

// Stokes' first problem (the wall's impulsive tangential start; Batchelor 1967 section 4.3): 60 steps of
// 0.1 s (sqrt(2 nu dt) = 0.45 mm, the profile's thickness sqrt(4 nu t) = 7.7 mm), 40 panels of 5 cm, the
// middle 20 panels (the upstream end loses its sheets downstream at U t = 6 cm). Per seed the profile's rms
// error against U erf(y / sqrt(4 nu t)) over 0 < y < 3 sqrt(4 nu t) and the wall vorticity against
// U / sqrt(pi nu (t + dt)) (the estimate spreads the sheets over one more step). Measured: see the output.
TEST(WallSheets, StokesFirstProblemProfileAndWallVorticity) {
  double err = 0, om = 0, exact = 0;
  const int seeds = 4;
  for (int s = 1; s <= seeds; ++s) {
    const auto r = stokesFirst(static_cast<std::uint64_t>(s), 60, 20);
    fmt::print("Stokes I seed {}: rms profile error {:.4f} U, wall vorticity {:.4f} against {:.4f} 1/s, slip after creation {:.2e}\n", s,
               r.rms_profile_error, r.wall_vorticity, r.exact_vorticity, r.slip_after_creation);
    EXPECT_LT(r.slip_after_creation, 1e-15);  // no-slip exact on every panel after creation
    err += r.rms_profile_error / seeds, om += r.wall_vorticity / seeds, exact = r.exact_vorticity;
  }
  fmt::print("Stokes I, {} seeds: rms profile error {:.4f} U, wall vorticity {:.4f} against {:.4f} ({:+.1f} %)\n", seeds, err, om, exact,
             100 * (om / exact - 1));
  EXPECT_LT(err, 0.03);
  EXPECT_NEAR(om / exact, 1.0, 0.10);
}

namespace {

// A half-immersed circle (R 0.14 m, 60 panels, core 0.01 m) rolling at 1 rad/s with the sheet layer:
// dt 0.02 s (sqrt(2 nu dt) 0.2 mm), the layer 4 of those.
struct SheetCircle {
  Contour body = circleSection(0.14, 0, 1024);
  FlowSpec f = ssfsrvm::test::circleTank();
  std::shared_ptr<vortex::StationVortices> vort;
  std::unique_ptr<SectionFlow> flow;
  Eigen::VectorXd phi;
  static constexpr double dt = 0.02;
  explicit SheetCircle(std::uint64_t seed, double corner = 1.0) {
    vort = std::make_shared<vortex::StationVortices>(1e-6, 0.01, 1000, seed);
    vort->setCentre({0, -0.07});
    vort->setWallLayer(vortex::WallLayer::Sheets, 4 * std::sqrt(2e-6 * dt), corner, 8);
    flow = std::make_unique<SectionFlow>(&body, f, vort);
    phi = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow->surfaceSize()));
  }
  void steps(int n) {
    for (int i = 0; i < n; ++i) vort->step(*flow, phi, Vec3d(0, 0, 1.0), &body, dt);
  }
};

}  // namespace

// The station with sheets: right after creation the slip the load sees (the outer slip less the sheets'
// defect) is zero on the creation panels, so the vortex load's slip term is only the surface band's;
// sheets leave the layer as blobs; the circulation budget (blobs + sheets, created - removed) closes to
// round-off (Kelvin).
TEST(WallSheets, StationCreatesNoSlipSheetsReleasesBlobsAndKeepsKelvin) {
  SheetCircle c(1);
  c.steps(1);
  EXPECT_GT(c.vort->sheets().size(), 40u);
  EXPECT_TRUE(c.vort->positions().empty());  // the first step's sheets are still inside the layer
  EXPECT_NEAR(c.vort->budget().total, c.vort->sheets().circulation(), 1e-15);
  c.steps(29);
  const auto& b = c.vort->budget();
  fmt::print("rolling circle with sheets, 30 steps: {} sheets, {} blobs, total {:.6g}, created {:.6g}, removed {:.6g}, residual {:.2e}; "
             "rms slip before creation {:.4g} m/s\n",
             c.vort->sheets().size(), c.vort->positions().size(), b.total, b.created, b.removed, b.residual(), c.vort->slipBefore());
  EXPECT_GT(c.vort->positions().size(), 0u);  // released from the layer
  EXPECT_LT(std::abs(b.residual()), 1e-13 * b.created_abs);
  double blobs = 0;
  for (double g : c.vort->circulations()) blobs += g;
  EXPECT_NEAR(b.total, blobs + c.vort->sheets().circulation(), 1e-13 * b.created_abs);
  // At a steady roll the outer slip is the wall speed (0.14 m/s) less what the released blobs cancel.
  EXPECT_LT(c.vort->slipBefore(), 0.2);
}

// Repeats bit for bit from its seed (sheets, blobs, load), another seed differs; a checkpoint taken
// mid-run continues bit for bit in a new station; one with blobs only is refused.
TEST(WallSheets, StationRepeatsAndRestoresBitForBit) {
  auto state = [](const vortex::StationVortices& v) {
    std::vector<double> s = v.sheets().arcs();
    for (double y : v.sheets().heights()) s.push_back(y);
    for (double x : v.sheets().strengths()) s.push_back(x);
    for (auto z : v.positions()) s.push_back(z.real()), s.push_back(z.imag());
    for (int k = 0; k < 3; ++k) s.push_back(v.vortexLoad()(k));
    return s;
  };
  SheetCircle a(7), b(7), d(8);
  a.steps(12), b.steps(12), d.steps(12);
  EXPECT_EQ(state(*a.vort), state(*b.vort));
  EXPECT_NE(state(*a.vort), state(*d.vort));
  ssfsrvm::CheckpointWriter w;
  a.vort->save(w);
  SheetCircle r(7);
  ssfsrvm::CheckpointReader rd(w.bytes(), "mem");
  r.vort->restore(rd);
  EXPECT_TRUE(rd.atEnd());
  EXPECT_EQ(a.vort->sheetPositions(), r.vort->sheetPositions());  // drawn where they are, before the next step
  a.steps(6), r.steps(6);
  EXPECT_EQ(state(*a.vort), state(*r.vort));
  auto blobs = std::make_shared<vortex::StationVortices>(1e-6, 0.01, 1000, 7);
  blobs->setCentre({0, -0.07});
  ssfsrvm::CheckpointReader rb(w.bytes(), "mem");
  EXPECT_THROW(blobs->restore(rb), ssfsrvm::InputError);
}

// Bad wall-layer input is an error naming what and where.
TEST(WallSheets, BadInputIsAnErrorNamingIt) {
  EXPECT_THROW(vortex::parseWallLayer("sheet", "numerics.wall_layer"), ssfsrvm::InputError);
  try {
    vortex::parseWallLayer("vortex", "numerics.wall_layer");
  } catch (const ssfsrvm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("numerics.wall_layer"), std::string::npos) << e.what();
  }
  vortex::StationVortices v(1e-6, 0.01, 1000, 1);
  EXPECT_THROW(v.setWallLayer(vortex::WallLayer::Sheets, 0.0), ssfsrvm::InputError);
  vortex::WallSheets sh(1e-6, 1e-3);
  EXPECT_THROW(sh.set({0.0}, {-1.0}, {1.0}, {0.01}), ssfsrvm::InputError);
  EXPECT_THROW(sh.create(flatWall(4, 0.01), std::vector<double>(4, 0.1), 0.0), ssfsrvm::InputError);
}

// Sheets leave at a convex corner as blobs: on a flat wall with one corner node (turning 90 degrees) and
// a slip that carries every sheet across it in one step, all of them are released there (along the
// panel they leave, extended past the corner, at their height), none with the corner angle above 90 degrees.
TEST(WallSheets, SheetsCrossingACornerBecomeBlobsThere) {
  auto run = [](double corner_angle) {
    vortex::WallChain w;
    // Panels 0-1 along +x, then a left turn of 90 degrees up: panels 2-3 along +y.
    w.node = {cplx(0, 0), cplx(0.01, 0), cplx(0.02, 0), cplx(0.02, 0.01), cplx(0.02, 0.02)};
    w.arc = {0, 0.01, 0.02, 0.03, 0.04};
    w.tangent = {cplx(1, 0), cplx(1, 0), cplx(0, 1), cplx(0, 1)};
    w.creates.assign(4, true);
    w.corner.assign(5, false);
    w.corner[2] = corner_angle < std::numbers::pi / 2;
    vortex::WallSheets sh(1e-6, 1e-3);
    sh.set({0.015}, {1e-4}, {0.5}, {0.01});
    vortex::RandomWalk walk(1);
    std::vector<vortex::SheetRelease> out;
    sh.move(w, {1.0}, {0.0}, 0.01, walk, out);  // 1 cm along s: across the corner at s = 0.02
    return std::make_pair(sh.size(), out);
  };
  const auto [kept, out] = run(1.0);
  EXPECT_EQ(kept, 0u);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].circulation, 0.005, 1e-15);
  // Along panel 1 extended past the corner by the rest of the move (0.005 m), y below it (n = -i).
  EXPECT_NEAR(out[0].position.real(), 0.025, 1e-12);
  EXPECT_LT(out[0].position.imag(), 0.0);
  EXPECT_GT(out[0].position.imag(), -1e-3);
  const auto [kept2, out2] = run(2.0);
  EXPECT_EQ(kept2, 1u);
  EXPECT_TRUE(out2.empty());
}

// A bilge keel in roll with the sheet layer sheds the counter-rotating pair at reversal (the roll
// paper's fig. 4-5), the separation coming out at the keel tip's corners: Ikeda's section C (B 0.28 m,
// T 0.112 m, 20 mm bilges) with a 20 mm x 2 mm keel at the middle of each bilge, 60 panels, roll
// velocity 0.2 rad x omega sin(omega t) from rest (omega_hat 0.751, T 1.00 s), 60 steps per period.
// Shed vorticity: the blobs within 1.5 spans of the first keel's tip (with sheets the attached layer is
// sheets, not blobs). At the peak speed (T/4) one sign dominates; after the reversal at T/2 the other
// grows more than it from T/2 to 3T/4 and is at least half of it at 3T/4.
TEST(WallSheets, BilgeKeelShedsACounterRotatingPairAtReversal) {
  Eigen::setNbThreads(1);
  const double B = 0.28, T = 0.112, r = 0.02, span = 0.02, thick = 0.002;
  const int nb = 16;
  Contour body = rectangleSection(B, T, r, 0.06, nb);
  Vec2 tip;
  auto plate = [&](std::size_t i, Vec2 centre, bool keep) {
    const Vec2 p = body.points[i], n = (p - centre).normalized(), t(-n.y(), n.x());
    const std::vector<Vec2> pts = {p - 0.5 * thick * t, p - 0.5 * thick * t + span * n, p + 0.5 * thick * t + span * n,
                                   p + 0.5 * thick * t};
    if (keep) tip = p + span * n;
    body.points.erase(body.points.begin() + static_cast<long>(i));
    body.points.insert(body.points.begin() + static_cast<long>(i), pts.begin(), pts.end());
  };
  plate(1 + (nb + 1) + nb / 2, Vec2(B / 2 - r, -T + r), false);
  plate(1 + nb / 2, Vec2(-B / 2 + r, -T + r), true);
  const double period = 2 * M_PI / (0.751 / std::sqrt(0.14 / 9.81)), w = 2 * M_PI / period, lam = 9.81 * period * period / (2 * M_PI);
  const int per = 60;
  const double dt = period / per;
  FlowSpec f;
  f.domain.depth = lam / 2;
  f.domain.half_length = 4 * lam;
  f.domain.body_panels = 60;
  f.domain.fs_dx = lam / 20;
  f.domain.fs_dx_near = 0.01;
  f.domain.fs_growth = 1.15;
  f.domain.closure_dx_max = lam / 8;
  f.beach = {1.5 * lam, w};
  auto vort = std::make_shared<vortex::StationVortices>(1e-6, 0.504 / 60, 1000, 1);
  vort->setCentre({0, -0.056});
  vort->setFieldTolerance(1e-6);
  vort->setWallLayer(vortex::WallLayer::Sheets, 4 * std::sqrt(2e-6 * dt), vortex::StationVortices::kDefaultSheetCornerDeg * M_PI / 180, 8);
  const SectionFlow flow(&body, f, vort);
  Eigen::VectorXd eta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize())), phi = eta;
  auto velocity = [&](double t) { return Vec3d(0, 0, 0.2 * w * std::sin(w * t)); };
  const cplx tz(tip.x(), tip.y());
  auto shed = [&] {
    std::array<double, 2> s{0, 0};
    for (std::size_t j = 0; j < vort->positions().size(); ++j)
      if (std::abs(vort->positions()[j] - tz) < 1.5 * span) (vort->circulations()[j] > 0 ? s[0] : s[1]) += std::abs(vort->circulations()[j]);
    return s;
  };
  std::array<double, 2> quarter{}, half{}, three{};
  for (int n = 0; n < 3 * per / 4; ++n) {
    const double t = n * dt;
    stepSurfaceRk4(flow, t, dt, eta, phi, [&](double s) { return velocity(t + s * dt); });
    vort->step(flow, phi, velocity(t + dt), &body, dt);
    if (n + 1 == per / 4) quarter = shed();
    if (n + 1 == per / 2) half = shed();
  }
  three = shed();
  const int d = quarter[0] > quarter[1] ? 0 : 1, o = 1 - d;
  fmt::print("keel tip: shed (dominant, other) T/4 ({:.4g}, {:.4g}), T/2 ({:.4g}, {:.4g}), 3T/4 ({:.4g}, {:.4g}) m^2/s; {} blobs, {} sheets\n",
             quarter[d], quarter[o], half[d], half[o], three[d], three[o], vort->positions().size(), vort->sheets().size());
  EXPECT_GT(quarter[d], 2 * quarter[o]);
  EXPECT_GT(three[o] - half[o], three[d] - half[d]);
  EXPECT_GT(three[o], 0.5 * three[d]);
  EXPECT_LT(std::abs(vort->budget().residual()), 1e-13 * vort->budget().created_abs);
}

// The corner angle (StationVortices::kDefaultSheetCornerDeg, 60 degrees) against the wall's turning at
// the nodes of Ikeda's sections as the domain panels them (40, 80, 120 panels): the sharp bilges of A
// turn by 90 degrees at one node each and are the only corners; the 10-30 mm rounded bilges of B-D are
// polygons whose nodes turn by less (printed), so with sheets they separate only through the layer.
TEST(WallSheets, CornerAngleSeparatesTheSharpBilgesFromTheRoundedOnes) {
  const double radius[4] = {0, 0.01, 0.02, 0.03};
  for (int panels : {40, 80, 120}) {
    std::string line = fmt::format("{} panels: largest turn A-D", panels);
    for (int s = 0; s < 4; ++s) {
      const Contour body = rectangleSection(0.28, 0.112, radius[s], 0.06);
      DomainSpec d;
      d.half_length = 10, d.depth = 2, d.body_panels = panels, d.fs_dx = 0.1, d.fs_dx_near = 0.01;
      const Domain dom = buildDomain(&body, d);
      const auto w = vortex::WallChain::of(dom, 0.0, vortex::StationVortices::kDefaultSheetCornerDeg * M_PI / 180);
      double largest = 0;
      int corners = 0;
      for (std::size_t k = 1; k < w.panels(); ++k) {
        const cplx r = w.tangent[k] * std::conj(w.tangent[k - 1]);
        largest = std::max(largest, std::atan2(r.imag(), r.real()) * 180 / M_PI);
        corners += w.corner[k] ? 1 : 0;
      }
      line += fmt::format(" {:.1f}", largest);
      if (s == 0) {
        EXPECT_EQ(corners, 2) << panels;
      } else {
        EXPECT_EQ(corners, 0) << panels << " panels, bilge radius " << radius[s];
      }
    }
    fmt::print("{} deg\n", line);
  }
}

// A closed chain (the circle of the mapped solver) is periodic: a sheet centred on node 0 covers half
// of the last panel and half of the first; its Prandtl velocity sees the sheets across s = 0; a sheet
// moved past the end comes round to the start; creation on a slip leaves no defect on any panel.
TEST(WallSheets, ClosedChainIsPeriodic) {
  const int panels = 16;
  const auto w = vortex::WallChain::circle(1.0, panels);
  const double L = w.arc.back(), ds = w.length(0);
  EXPECT_NEAR(L, 2 * std::numbers::pi, 1e-12);
  EXPECT_EQ(w.wrap(-0.25 * ds), L - 0.25 * ds);
  EXPECT_EQ(w.panelAt(L + 0.5 * ds), 0u);
  vortex::WallSheets sh(1e-6, 1.0);
  // Sheet 0 on node 0; sheet 1 above it on the last panel's second half, up to s = L.
  sh.set({0.0, L - 0.25 * ds}, {1e-4, 2e-4}, {0.4, 0.2}, {ds, 0.5 * ds});
  const auto d = sh.wallDefect(w);
  EXPECT_NEAR(d[0], 0.5 * 0.4, 1e-12);
  EXPECT_NEAR(d[panels - 1], 0.5 * 0.4 + 0.5 * 0.2, 1e-12);
  for (int k = 1; k < panels - 1; ++k) EXPECT_EQ(d[static_cast<std::size_t>(k)], 0.0) << k;
  const std::vector<double> U(static_cast<std::size_t>(panels), 1.0);
  std::vector<double> u, v;
  sh.velocities(w, U, u, v);
  // Sheet 0: U - its own half - sheet 1 above, over the half of its length that sheet 1 covers (across s = 0).
  EXPECT_NEAR(u[0], 1.0 - 0.2 - 0.2 * 0.5, 1e-12);
  EXPECT_NEAR(u[1], 1.0 - 0.1, 1e-12);
  // Moving the sheets by u dt with a tiny walk: both cross s = L or stay near it, none is lost.
  vortex::RandomWalk walk(1);
  std::vector<vortex::SheetRelease> out;
  const double removed = sh.move(w, {-0.5 * ds / 0.1, 0.5 * ds / 0.1}, {0.0, 0.0}, 0.1, walk, out);
  EXPECT_EQ(removed, 0.0);
  EXPECT_TRUE(out.empty());
  ASSERT_EQ(sh.size(), 2u);
  EXPECT_NEAR(sh.arcs()[0], L - 0.5 * ds, 1e-12);
  EXPECT_NEAR(sh.arcs()[1], 0.25 * ds, 1e-12);
  // Creation on a slip that varies round the circle: no defect left on any panel.
  vortex::WallSheets fresh(1e-6, 1.0);
  std::vector<double> slip(static_cast<std::size_t>(panels));
  for (int k = 0; k < panels; ++k) slip[static_cast<std::size_t>(k)] = 2 * std::sin(2 * std::numbers::pi * (k + 0.5) / panels);
  fresh.create(w, slip, 0.3);
  const auto left = fresh.wallDefect(w);
  for (int k = 0; k < panels; ++k) EXPECT_NEAR(left[static_cast<std::size_t>(k)], slip[static_cast<std::size_t>(k)], 1e-12) << k;
  EXPECT_THROW(vortex::WallChain::circle(1.0, 2), ssfsrvm::InputError);
}
