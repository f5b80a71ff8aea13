// The flow station (solver/section/flow_station): a station plane as the ship driver steps it.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <omp.h>

#include "solver/common/checkpoint.hpp"
#include "solver/common/error.hpp"
#include "solver/section/flow_station.hpp"
#include "solver/section/vortex/station_vortices.hpp"
#include "support/station_restart.hpp"

using namespace ssfsrvm::section;
using ssfsrvm::section::test::driveHeave;
using ssfsrvm::section::test::expectSameViews;
using ssfsrvm::section::test::restartAfter;

namespace {

// A deep-ish tank for a 2 m wide box: roll period ~3.7 s, wavelength ~21 m.
FlowSpec boxTank() {
  FlowSpec f;
  const double lam = 21.0;
  f.domain.depth = lam / 2;
  f.domain.half_length = 1 + 5 * lam;
  f.domain.body_panels = 60;
  f.domain.fs_dx = lam / 20;
  f.domain.fs_dx_near = lam / 60;
  f.domain.fs_growth = 1.15;
  f.domain.closure_dx_max = lam / 8;
  f.beach = {2 * lam, 2 * M_PI / 3.7};
  f.ref = cplx(0, -0.4);
  return f;
}

// The explicit driver of station_model.hpp: loads -> accelerations -> body (Adams-Bashforth 2 on the
// velocity, trapezoid on the displacement) -> advance the fluid along the Hermite of that step.
std::vector<Eigen::Vector3d> driveFree(StationModel& st, const std::vector<Contour>& loops, cplx g_point,
                                       const FreeBody& b, const Kinematics& init, double dt, int steps, double g) {
  Mat3d M = Mat3d::Zero();
  M.diagonal() << b.mass, b.mass, b.inertia;
  Kinematics k = init;
  Eigen::Vector3d a_prev = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> xs;
  for (int n = 0; n <= steps; ++n) {
    const double t = n * dt;
    st.setSection(loops, g_point);  // every step, as with forward speed: unchanged here
    const SectionLoads l = st.loads(t, k);
    const Eigen::Vector3d a = (M + l.added_mass).partialPivLu().solve(l.rest + Eigen::Vector3d(0, -b.mass * g, 0));
    xs.push_back(k.x);
    if (n == steps) break;
    if (n == 0) a_prev = a;
    StepMotion m;
    m.dt = dt;
    m.start = k;
    m.end.v = k.v + dt * (1.5 * a - 0.5 * a_prev);
    m.end.x = k.x + 0.5 * dt * (k.v + m.end.v);
    st.advance(t, dt, m);
    a_prev = a;
    k = m.end;
  }
  return xs;
}

}  // namespace

// Free roll of a box (B 2 m, T 1 m, bilge radius 0.2 m, G 0.6 m above the keel, gyradius 0.4 B)
// released at 5 degrees: the station driven by the explicit loop above against runFree (RK4 on the
// same SectionFlow) over two roll periods. The loop is second order: halving dt = T_roll / 60 must
// cut the largest roll difference by 4 (3 to 5.5 accepted), and at T_roll / 120 it is under 1% of
// the initial heel (measured: 1.88e-3 rad at 60 steps per period, 4.7e-4 rad at 120).
TEST(FlowStation, FreeRollReproducesRunFree) {
  const Contour box = rectangleSection(2.0, 1.0, 0.2, 0.6);
  const FlowSpec f = boxTank();
  const double area = 2.0 - (4 - M_PI) * 0.04;
  FreeBody b;
  b.mass = 1000 * area;
  b.inertia = b.mass * 0.8 * 0.8;
  Kinematics init;
  init.x(2) = 5 * M_PI / 180;
  const SectionFlow flow(&box, f);
  double worst[2] = {0, 0};
  for (int level = 0; level < 2; ++level) {
    const int per_period = 60 << level;
    const double dt = 3.7 / per_period;
    const int steps = 2 * per_period;
    const Record r = runFree(flow, b, init, steps * dt, dt, {});
    StationSpec s;
    s.flow = f;
    auto st = makeFlowStation(s);
    const auto xs = driveFree(*st, {box}, f.ref, b, init, dt, steps, f.g);
    ASSERT_EQ(xs.size(), r.x.size());
    double range = 0;
    for (std::size_t n = 0; n < xs.size(); ++n) {
      worst[level] = std::max(worst[level], std::abs(xs[n](2) - r.x[n](2)));
      range = std::max(range, std::abs(r.x[n](2)));
    }
    fmt::print("roll, {} steps per period: station vs runFree max difference {:.3g} rad of {:.3g} rad\n", per_period,
               worst[level], init.x(2));
    EXPECT_GT(range, 0.5 * init.x(2));  // it did roll
  }
  EXPECT_GT(worst[0] / worst[1], 3.0);
  EXPECT_LT(worst[0] / worst[1], 5.5);
  EXPECT_LT(worst[1], 0.01 * init.x(2));
}

// A half-immersed circle growing from radius 1.0 to 1.1 m (forward speed makes a station's section
// change like this): its deformation velocity is in the body condition, so the fluid it displaces,
// pi (1.1^2 - 1) / 2 = 0.330 m^2, must appear as the surface's rise int eta dy (linear surface, the
// mass has not reached the beaches; shallow tank h = 2 m, c = 4.4 m/s, 3.5 s, beaches from 40 m).
// Tolerance 3% (first-order contour rate, the surface interpolation onto the new nodes near the
// waterlines). Without the deformation term the rise would be zero.
TEST(FlowStation, GrowingSectionDisplacesItsArea) {
  FlowSpec f;
  f.domain.depth = 2.0;
  f.domain.half_length = 60;
  f.domain.body_panels = 60;
  f.domain.fs_dx = 0.5;
  f.domain.fs_dx_near = 0.1;
  f.domain.fs_growth = 1.2;
  f.domain.closure_dx_max = 0.5;
  f.beach = {20, 2.0};
  StationSpec s;
  s.flow = f;
  auto st = makeFlowStation(s);
  const double dt = 0.05, t_grow = 2.0;
  const int steps = 70;
  auto radius = [&](double t) { return 1.0 + 0.1 * (t < t_grow ? 0.5 * (1 - std::cos(M_PI * t / t_grow)) : 1.0); };
  Kinematics rest;
  for (int n = 0; n < steps; ++n) {
    st->setSection({circleSection(radius(n * dt), 0.0, 512)}, 0);
    (void)st->loads(n * dt, rest);
    st->advance(n * dt, dt, StepMotion{rest, rest, dt});
  }
  st->setSection({circleSection(radius(steps * dt), 0.0, 512)}, 0);
  const StationView v = st->view();
  double rise = 0;
  for (std::size_t i = 0; i + 1 < v.surface.size(); ++i) {
    const auto& a = v.surface[i];
    const auto& b = v.surface[i + 1];
    if (a[0] < 0 && b[0] > 0) continue;  // the body gap
    rise += 0.5 * (a[1] + b[1]) * (b[0] - a[0]);
  }
  const double expected = M_PI * (1.21 - 1.0) / 2;
  fmt::print("growing circle: int eta dy {:.4f} m^2, displaced {:.4f} m^2\n", rise, expected);
  EXPECT_NEAR(rise, expected, 0.03 * expected);
}

// No section: the plane is a tank. With a pressure patch it is the body-less SectionFlow driven by
// runPrescribed (same RK4): probes agree to round-off; loads are zero. Then a heaving circle appears
// and vanishes again: its waves stay in the plane.
TEST(FlowStation, EmptySectionIsATank) {
  FlowSpec f;
  f.domain.depth = 5.0;
  f.domain.half_length = 40;
  f.domain.fs_dx = 0.5;
  f.domain.closure_dx_max = 1.0;
  f.beach = {10, 2.5};
  f.patch = PressurePatch{100.0, 2.5, -5.0, 1.0, 0.0, 2.0};
  const double dt = 0.05;
  const int steps = 80;
  const SectionFlow tank(nullptr, f);
  const Record r = runPrescribed(tank, [](double) { return Kinematics{}; }, steps * dt, dt, {5.0});
  StationSpec s;
  s.flow = f;
  auto st = makeFlowStation(s);
  Kinematics rest;
  for (int n = 0; n < steps; ++n) {
    st->setSection({}, 0);
    const auto l = st->loads(n * dt, rest);
    EXPECT_EQ(l.rest.norm() + l.added_mass.norm(), 0.0);
    st->advance(n * dt, dt, StepMotion{rest, rest, dt});
  }
  const auto v = st->view();
  double eta = 0;
  for (const auto& p : v.surface)
    if (std::abs(p[0] - r.probe_y[0]) < 1e-12) eta = p[1];
  EXPECT_NEAR(eta, r.probe[0].back(), 1e-12 * (1 + std::abs(eta)));
  EXPECT_GT(std::abs(eta), 1e-4);  // waves got there

  // A heaving circle for 2 s, then gone.
  f.patch.reset();
  s.flow = f;
  auto st2 = makeFlowStation(s);
  const auto motion = harmonicMotion(1, 0.05, 2.5, 0.5);
  const Contour c = circleSection(1.0, 0.0, 512);
  for (int n = 0; n < 40; ++n) {
    st2->setSection({c}, 0);
    st2->advance(n * dt, dt, StepMotion{motion(n * dt), motion((n + 1) * dt), dt});
  }
  double before = 0;
  for (const auto& p : st2->view().surface) before = std::max(before, std::abs(p[1]));
  st2->setSection({}, 0);
  const auto l = st2->loads(40 * dt, rest);
  EXPECT_EQ(l.rest.norm(), 0.0);
  double after = 0;
  for (const auto& p : st2->view().surface) after = std::max(after, std::abs(p[1]));
  EXPECT_GT(before, 1e-3);
  EXPECT_NEAR(after, before, 0.05 * before);  // interpolated onto the tank's nodes
  EXPECT_TRUE(st2->view().body.empty());
  for (int n = 40; n < 60; ++n) st2->advance(n * dt, dt, StepMotion{rest, rest, dt});
  double later = 0;
  for (const auto& p : st2->view().surface) later = std::max(later, std::abs(p[1]));
  EXPECT_GT(later, 0.2 * before);  // the waves travel on
  EXPECT_LT(later, 2 * before);
}

TEST(FlowStation, UnsupportedLoopsAreInputErrors) {
  StationSpec s;
  s.flow = boxTank();
  auto st = makeFlowStation(s);
  const Contour hull = rectangleSection(2.0, 1.0, 0.2, 0.6);
  const Contour bulb = circleSection(0.2, -2.0, 64);
  const Contour dry = circleSection(0.2, 3.0, 64);
  EXPECT_THROW(st->setSection({hull, bulb}, 0), ssfsrvm::InputError);
  EXPECT_THROW(st->setSection({hull, hull}, 0), ssfsrvm::InputError);
  EXPECT_NO_THROW(st->setSection({hull, dry}, 0));
  EXPECT_EQ(st->view().body.size(), 2u);
  // The viscous mode needs a positive viscosity and a non-negative core.
  s.viscous = true;
  s.nu = 0;
  EXPECT_THROW(makeFlowStation(s), ssfsrvm::InputError);
  s.nu = 1e-6, s.core = -1;
  EXPECT_THROW(makeFlowStation(s), ssfsrvm::InputError);
}

namespace {
// The checkpoint tests' motion: the rounded box heaving 0.05 m at 2 rad/s, steps of 0.05 s.
void boxHeave(StationModel& st, int from, int to) {
  static const Contour hull = rectangleSection(2.0, 1.0, 0.2, 0.6);
  driveHeave(st, hull, cplx(0, -0.4), 0.05, 2.0, 0.05, from, to);
}
}  // namespace

class FlowStationCheckpoint : public ::testing::TestWithParam<bool> {};

TEST_P(FlowStationCheckpoint, SavedAndRestoredIntoAFreshStationItContinuesBitForBit) {
  StationSpec s;
  s.flow = boxTank();
  s.viscous = GetParam();  // with the vortices: blobs, generator and the last creation's wall potential
  s.dt = 0.05;
  const auto restart = restartAfter(s, 10, boxHeave);
  const auto &a = restart.original, &b = restart.restored;
  const auto& w = restart.checkpoint;
  expectSameViews(*a, *b);
  if (s.viscous) {
    EXPECT_GT(a->view().blobs.size(), 10u);
  }
  Kinematics k;
  k.v = Eigen::Vector3d(0.01, 0, 0.02);
  EXPECT_EQ(a->loads(1.0, k).rest, b->loads(1.0, k).rest);
  // Another seed's checkpoint is refused, naming the source.
  s.seed = 99;
  auto c = makeFlowStation(s);
  ssfsrvm::CheckpointReader r2(w.bytes(), "mem");
  EXPECT_THROW(c->restore(r2), ssfsrvm::InputError);
}

INSTANTIATE_TEST_SUITE_P(InviscidAndViscous, FlowStationCheckpoint, ::testing::Bool());

TEST(FlowStation, ANonFiniteFreeSurfaceIsANumericalFaultWithASuggestion) {
  StationSpec s;
  s.flow = boxTank();
  auto st = makeFlowStation(s);
  st->setSection({rectangleSection(2.0, 1.0, 0.2, 0.6)}, cplx(0, -0.4));
  StepMotion m;
  m.dt = 0.05;
  m.end.v = Eigen::Vector3d(NAN, 0, 0);  // a body velocity gone bad drives the surface to NaN
  try {
    st->advance(0, 0.05, m);
    FAIL() << "no fault";
  } catch (const ssfsrvm::NumericalFault& f) {
    EXPECT_NE(std::string(f.what()).find("non-finite free surface (eta or phi) at y = "), std::string::npos) << f.what();
    EXPECT_NE(f.suggestion().find("reduce numerics.dt"), std::string::npos);
  }
}

TEST(FlowStation, TheStatedStabilityLimitSeparatesStableFromUnstableSteps) {
  // The limit of flow_station.cpp, dt < 2 sqrt(dx / g) for the smallest surface spacing dx: just
  // under it a disturbed surface stays bounded; at twice it the explicit step blows up. Measured in
  // this tank (peak |eta| late in 400 steps): 1.2 x the limit 1e-7 m, 1.44 x 1e-8 m, 1.56 x 1e-4 m
  // (growing), 1.68 x 1e83 m: the onset is near 1.5 times the stated limit.
  StationSpec s;
  s.flow = boxTank();
  const double dx = s.flow.domain.fs_dx_near, limit = 2.0 * std::sqrt(dx / s.flow.g);
  auto peakAfter = [&](double dt, bool& fault) {
    auto st = makeFlowStation(s);  // spec.dt = 0: the station does not check; this test steps beyond
    st->setSection({rectangleSection(2.0, 1.0, 0.2, 0.6)}, cplx(0, -0.4));
    double peak = 0, t = 0;
    fault = false;
    try {
      for (int n = 0; n < 300; ++n, t += dt) {
        StepMotion m;
        m.dt = dt;
        const double w = 2.0;  // a short roll push, then at rest
        if (t < 1.5) {
          m.start.x = Eigen::Vector3d(0, 0, 0.02 * std::sin(w * t));
          m.start.v = Eigen::Vector3d(0, 0, 0.02 * w * std::cos(w * t));
          m.end.x = Eigen::Vector3d(0, 0, 0.02 * std::sin(w * (t + dt)));
          m.end.v = Eigen::Vector3d(0, 0, 0.02 * w * std::cos(w * (t + dt)));
        }
        st->advance(t, dt, m);
        if (n > 250)
          for (const auto& p : st->view().surface) peak = std::max(peak, std::abs(p[1]));
      }
    } catch (const ssfsrvm::NumericalFault&) {
      fault = true;
    }
    return peak;
  };
  bool fault = false;
  const double under = peakAfter(0.95 * limit, fault);
  EXPECT_FALSE(fault);
  EXPECT_LT(under, 0.02);  // below the push's own wave height (0.02 rad on a 2 m beam)
  const double over = peakAfter(2.0 * limit, fault);
  EXPECT_TRUE(fault || over > 1.0) << "peak " << over << " m at twice the limit";
  std::cout << "peak |eta| after 250 steps: " << under << " m at 0.95 x the limit; "
            << (fault ? std::string("a numerical fault") : fmt::format("{:.3g} m", over)) << " at 2 x\n";
}

namespace {

// A half-immersed circle (R 1 m) in a tank of the given depth and half length, calm at t = 0.
SectionFlow semicircleFlow(double depth, int panels, double half_length = 20) {
  static const Contour circle = circleSection(1.0, 0.0, 2048);
  FlowSpec f;
  f.domain.depth = depth;
  f.domain.half_length = half_length;
  f.domain.body_panels = panels;
  f.domain.fs_dx = 0.25;
  f.domain.fs_dx_near = 0.05;
  f.domain.fs_growth = 1.1;
  f.domain.closure_dx_max = 0.5;
  f.body_quadratic = true;
  return SectionFlow(&circle, f);
}

}  // namespace

// The quadratic body pressure -rho |u|^2 / 2 (FlowSpec::body_quadratic; squat). A half-immersed
// circle heaving at V with the surface calm (phi = 0 on z = 0): phi odd in z is the whole circle
// translating in an unbounded fluid, phi = V R^2 z / r^2, whose speed on the wall is V everywhere.
// So p_q = -rho V^2 / 2 on the wetted half and its load is rho V^2 / 2 int N ds = (0, -rho V^2 R, 0):
// suction down, for either sign of V. Closed form; the tank (h = walls = 60 R) adds O((R / h)^2).
// Measured: -0.11 % at 40 panels, -0.012 % at 120 (with walls and bottom at 20 R: +0.14 %, +0.24 %,
// the tank's confinement). Tolerance 0.1 % at 120 panels, and the error must fall from 40 to 120.
TEST(FlowStation, QuadraticPressureOfAHeavingSemicircleIsTheTranslatingCirclesSuction) {
  const double rho = 1000, R = 1.0;
  double err[2] = {0, 0};
  for (int level = 0; level < 2; ++level) {
    const SectionFlow flow = semicircleFlow(60.0, level == 0 ? 40 : 120, 60.0);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize()));
    for (double V : {1.0, -0.5}) {
      const auto ev = flow.evaluate(0, zero, zero, Vec3d(0, V, 0));
      const double exact = -rho * V * V * R;
      fmt::print("heaving semicircle, {} panels, V {:+.1f}: quadratic ({:+.3f}, {:+.3f}, {:+.4f}), exact heave {:+.3f}\n",
                 flow.domain().body.size() - 1, V, ev.quadratic(0), ev.quadratic(1), ev.quadratic(2), exact);
      EXPECT_NEAR(ev.quadratic(0), 0, 1e-6 * rho * V * V);  // symmetric flow
      EXPECT_NEAR(ev.quadratic(2), 0, 1e-6 * rho * V * V);
      if (V == 1.0) err[level] = std::abs(ev.quadratic(1) / exact - 1);
      if (level == 1) {
        EXPECT_NEAR(ev.quadratic(1), exact, 1e-3 * std::abs(exact));
      }
    }
  }
  EXPECT_LT(err[1], err[0]);
}

// The squat mechanism in one plane: the same heaving semicircle over a bottom that comes closer
// (h / R = 20, 3, 1.5) squeezes the flow under the keel, so the suction grows; it is the body's
// quadratic term that holds it (the linear -rho phi_t of a body at rest in calm water is zero here).
// The suction ratio to the deep closed form is printed; asserted: it grows monotonically and exceeds
// 1.2 at h / R = 1.5.
TEST(FlowStation, QuadraticSuctionGrowsAsTheBottomComesCloser) {
  double prev = 0, last = 0;
  for (double h : {20.0, 3.0, 1.5}) {
    const SectionFlow flow = semicircleFlow(h, 120);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize()));
    const auto ev = flow.evaluate(0, zero, zero, Vec3d(0, 1.0, 0));
    const double ratio = ev.quadratic(1) / (-1000.0);
    fmt::print("heaving semicircle over h / R = {}: suction / rho V^2 R = {:.4f}, linear rest {:+.3e} N/m\n", h, ratio,
               ev.rest(1) - ev.quadratic(1));
    EXPECT_GT(ratio, prev) << "h / R " << h;
    prev = last = ratio;
  }
  EXPECT_GT(last, 1.2);
}

// The station adds the quadratic term to rest when inviscid (StationSpec::quadratic_pressure, off by
// default) and not otherwise: a heaving semicircle's loads differ between the two by exactly the
// flow's quadratic load.
TEST(FlowStation, InviscidStationCarriesTheQuadraticPressure) {
  const Contour c = circleSection(1.0, 0.0, 512);
  Kinematics k;
  k.v = Vec3d(0, 0.8, 0);
  Vec3d rest[2];
  for (int on = 0; on < 2; ++on) {
    StationSpec s;
    s.flow = semicircleFlow(20.0, 60).spec();
    s.flow.body_quadratic = false;  // the station decides
    s.quadratic_pressure = on == 1;
    auto st = makeFlowStation(s);
    st->setSection({c}, 0);
    rest[on] = st->loads(0, k).rest;
  }
  FlowSpec f = semicircleFlow(20.0, 60).spec();
  const SectionFlow flow(&c, f);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize()));
  const Vec3d q = flow.evaluate(0, zero, zero, k.v).quadratic;
  fmt::print("station rest with - without the quadratic term: {:+.4f} N/m heave (flow's {:+.4f})\n",
             rest[1](1) - rest[0](1), q(1));
  EXPECT_LT(q(1), -0.9 * 1000 * 0.64);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(rest[1](j) - rest[0](j), q(j), 1e-9 * 1000) << j;
  }
}

// The deforming contour's normal acceleration in phi_t's body condition (StationSpec::
// deformation_rate). A half-immersed circle growing with R(t) = 1 + a t^2 / 2 (a = 0.1 m/s^2) has
// d V_n / dt = a on its wetted half. The loads with and without the rate differ by rho oint chi N ds,
// chi harmonic with d chi / dn = a on the body and chi = 0 on the calm surface (the surface state is
// the same in both runs: the rate does not feed back). By chi odd in z, the whole circle with
// d chi / dr = -a sign(z): chi(R, theta) = sum over odd n of 4 a R / (pi n^2) sin(n theta), whose
// heave load on the wetted half is 2 rho a R^2 (up: the expansion's acceleration pushes back).
// Measured: +0.24 % at most over 0.3-0.6 s (d V_n / dt at a fixed fraction of the girth instead of a
// fixed point read +3.5 %: the girth's growth). Tolerance 1 %; sway and roll zero.
TEST(FlowStation, GrowthRateChangeLoadsTheSectionAsTheSourceAccelerationPotential) {
  FlowSpec f;
  f.domain.depth = 20.0;
  f.domain.half_length = 40;
  f.domain.body_panels = 80;
  f.domain.fs_dx = 0.25;
  f.domain.fs_dx_near = 0.05;
  f.domain.fs_growth = 1.1;
  f.domain.closure_dx_max = 1.0;
  f.beach = {10, 2.0};
  const double a = 0.1, rho = 1000, dt = 0.02;
  std::unique_ptr<StationModel> st[2];
  for (int on = 0; on < 2; ++on) {
    StationSpec s;
    s.flow = f;
    s.dt = dt;
    s.quadratic_pressure = false;
    s.deformation_rate = on == 1;
    st[on] = makeFlowStation(s);
  }
  Kinematics rest;
  double worst = 0;
  for (int n = 0; n <= 30; ++n) {
    const double t = n * dt, R = 1 + 0.5 * a * t * t;
    Vec3d l[2];
    for (int on = 0; on < 2; ++on) {
      st[on]->setSection({circleSection(R, 0.0, 512)}, 0);
      l[on] = st[on]->loads(t, rest).rest;
      st[on]->advance(t, dt, StepMotion{rest, rest, dt});
    }
    if (t < 0.3 - 1e-9) continue;
    const Vec3d d = l[1] - l[0];
    const double exact = 2 * rho * a * R * R;
    if (n % 5 == 0) fmt::print("growing circle t {:.2f} s: rate load ({:+.4f}, {:+.3f}, {:+.4f}) N/m, 2 rho a R^2 {:.3f}\n", t, d(0), d(1), d(2), exact);
    worst = std::max(worst, std::abs(d(1) / exact - 1));
    EXPECT_NEAR(d(0), 0, 1e-3 * exact);
    EXPECT_NEAR(d(2), 0, 1e-3 * exact);
  }
  fmt::print("largest relative error of the rate load over 0.3-0.6 s: {:.4f}\n", worst);
  EXPECT_LT(worst, 0.01);
}

namespace {
// The viscous station with the wall layer of sheets (vortex/wall_sheets.hpp), for the checkpoint test's heave.
StationSpec sheetStation() {
  StationSpec s;
  s.flow = boxTank();
  s.viscous = true;
  s.dt = 0.05;
  s.wall_layer = "sheets";
  return s;
}
}  // namespace

// With sheets a checkpoint continues bit for bit (the sheets and the largest sheet strength are in it),
// the view carries the sheets as points, and the run does not depend on the thread count.
TEST(FlowStation, WallSheetsCheckpointContinuesBitForBitAndThreadsDoNotMatter) {
  const StationSpec s = sheetStation();
  const auto restart = restartAfter(s, 10, boxHeave);
  const auto &a = restart.original, &b = restart.restored;
  const auto& w = restart.checkpoint;
  expectSameViews(*a, *b);
  EXPECT_GT(a->view().blobs.size(), a->blobCount());  // the sheets are drawn too
  Kinematics k;
  k.v = Eigen::Vector3d(0.01, 0, 0.02);
  EXPECT_EQ(a->loads(1.0, k).rest, b->loads(1.0, k).rest);
  // A blob-layer station refuses the checkpoint.
  StationSpec sb = s;
  sb.wall_layer = "blobs";
  auto c = makeFlowStation(sb);
  ssfsrvm::CheckpointReader r2(w.bytes(), "mem");
  EXPECT_THROW(c->restore(r2), ssfsrvm::InputError);
  // One thread against two.
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    auto st = makeFlowStation(s);
    boxHeave(*st, 0, 12);
    return st->view().blobs;
  };
  const auto one = run(1), two = run(2);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one, two);
}

TEST(FlowStation, AnUnknownWallLayerIsAnErrorNamingIt) {
  StationSpec s = sheetStation();
  s.wall_layer = "sheet";
  auto st = makeFlowStation(s);
  try {
    st->setSection({rectangleSection(2.0, 1.0, 0.2, 0.6)}, cplx(0, -0.4));
    FAIL() << "no error";
  } catch (const ssfsrvm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wall_layer"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sheet"), std::string::npos) << e.what();
  }
}

namespace {

// A viscous station in the default case's tank for its roll period T (the ship case's surface spacing
// by the body, 2 cm; roll about 17 mm above the waterline).
StationSpec shipTankViscousSpec(double T, double dt, std::uint64_t seed) {
  const double lam = 9.81 * T * T / (2 * M_PI);
  StationSpec s;
  s.flow.domain.depth = lam / 2;
  s.flow.domain.half_length = 0.2 + 5 * lam;
  s.flow.domain.body_panels = 80;
  s.flow.domain.fs_dx = lam / 20;
  s.flow.domain.fs_dx_near = 0.02;  // the ship case's min(lambda / 60, hull beam / 20) for the default hull
  s.flow.domain.fs_growth = 1.15;
  s.flow.domain.closure_dx_max = lam / 8;
  s.flow.beach = {2 * lam, 2 * M_PI / T};
  s.flow.ref = cplx(0, 0.017);
  s.viscous = true;
  s.dt = dt;
  s.seed = seed;
  return s;
}

// The largest |viscous sway force| over `steps` steps of forced roll theta_0 cos(2 pi t / T).
double largestViscousSwayInForcedRoll(StationModel& st, double theta0, double T, double dt, int steps) {
  const double w = 2 * M_PI / T;
  auto roll = [&](double t) {
    Kinematics k;
    k.x(2) = theta0 * std::cos(w * t), k.v(2) = -theta0 * w * std::sin(w * t);
    return k;
  };
  double worst = 0;
  for (int n = 0; n < steps; ++n) {
    const double t = n * dt;
    worst = std::max(worst, std::abs(st.loads(t, roll(t)).viscous(0)));
    StepMotion m;
    m.dt = dt, m.start = roll(t), m.end = roll(t + dt);
    st.advance(t, dt, m);
  }
  return worst;
}

}  // namespace

// The default hull's bow planes (a thin deep section, 3.5 cm by 7.6 cm, under the ship's 2 cm surface
// spacing) in forced roll, 10 deg at 1.71 s, with the random vortex method. The blobs' velocity sampled
// at the surface nodes (before 2026-12-15) left a spurious flux at the waterline node: its potential
// drifted from the body's, the top panels' slip grew every cycle and the viscous sway force with it,
// 0.02 -> 22 N/m over these 250 steps (157 N/m at 300; the default hull's viscous decay diverged). With
// the kinematic condition from the total stream function it stays at the flow's own scale, measured
// 0.051 N/m (0.067 with ae1b9c9's bound on a merged blob's strength); rho (omega theta_0 T)^2 T =
// 0.18 N/m. Bound 1 N/m.
TEST(FlowStation, ViscousThinSectionsWaterlineSlipStaysBounded) {
  const double T = 1.71, dt = 0.01;
  auto st = makeFlowStation(shipTankViscousSpec(T, dt, 7));
  st->setSection({rectangleSection(0.035, 0.076, 0.45 * 0.035, 0.05)}, cplx(0, 0.017));
  const double worst = largestViscousSwayInForcedRoll(*st, 10 * M_PI / 180, T, dt, 250);
  fmt::print("thin section, 250 steps of forced roll: largest viscous sway force {:.4f} N/m, {} blobs\n", worst, st->blobCount());
  EXPECT_GT(st->blobCount(), 1000u);  // it is viscous
  EXPECT_LT(worst, 1.0);
}

// The default hull's stem plane (plane 20 of the default case: 3.6 mm wide at the waterline, 65 mm
// deep, its half-width below; sides straight up to 0.13 m) alone in forced roll, 9 deg at 1.71 s. With
// merging unbounded in strength its wake gathered into a few blobs of |Gamma| / nu ~ 5000 that walked
// as one, and the noise fed the creation: the viscous sway force passed 1 N/m at 5 s, 6 N/m at 6 s and
// 129 N/m by 10 s (and the default case's viscous decay turned erratic after 8 cycles). Here, 700
// steps: 1.21 N/m with the default bound (300), 52.7 N/m unbounded. The physical scale is
// rho (omega theta_0 r_tip)^2 r_tip = 0.18 N/m; no merging gave 0.51 N/m to 8 s.
TEST(FlowStation, ViscousStemPlaneStaysBoundedWithTheMergedStrengthBounded) {
  EXPECT_EQ(StationSpec{}.merge_max_re, vortex::StationVortices::kDefaultMergeMaxReynolds);
  const double T = 1.71, dt = 0.01, depth = 0.065;
  // Half-width at depth fractions 0, 0.062, ... 1 of the draft (the default hull's section there).
  const double zf[] = {0, 0.062, 0.153, 0.256, 0.365, 0.475, 0.583, 0.683, 0.774, 0.852, 0.916, 0.962, 0.990, 1};
  const double hw[] = {1.784e-3, 1.767e-3, 1.716e-3, 1.633e-3, 1.520e-3, 1.381e-3, 1.219e-3,
                       1.039e-3, 0.848e-3, 0.651e-3, 0.456e-3, 0.272e-3, 0.110e-3, 0};
  Contour c;
  c.closed = true;
  const int n = static_cast<int>(std::size(zf));
  for (int k = n - 1; k >= 0; --k) c.points.push_back(Vec2(hw[k], -zf[k] * depth));  // keel to waterline, +y side
  c.points.push_back(Vec2(hw[0], 0.13)), c.points.push_back(Vec2(-hw[0], 0.13));
  for (int k = 0; k < n - 1; ++k) c.points.push_back(Vec2(-hw[k], -zf[k] * depth));
  auto st = makeFlowStation(shipTankViscousSpec(T, dt, 21));
  st->setSection({c}, cplx(0, 0.017));
  const double worst = largestViscousSwayInForcedRoll(*st, 9 * M_PI / 180, T, dt, 700);
  fmt::print("stem plane, 700 steps of forced roll: largest viscous sway force {:.4f} N/m, {} blobs\n", worst, st->blobCount());
  EXPECT_GT(st->blobCount(), 1000u);
  EXPECT_LT(worst, 2.0);  // unbounded merging: 52.7 N/m
}
