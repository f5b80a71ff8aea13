// The slender-ship driver with quasi-static stations (hydrostatics of the displaced section plus the
// infinite-frequency added mass): equilibrium, the righting moment against the mesh GZ curve, the
// natural roll period against stiffness and added inertia, forward speed on a prismatic hull, and
// independence of the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <omp.h>

#include "solver/common/error.hpp"
#include "solver/geometry/default_hull.hpp"
#include "solver/geometry/hydrostatics.hpp"
#include "solver/geometry/shapes.hpp"
#include "solver/ship/quasi_static_station.hpp"
#include "solver/ship/ship_run.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::ship;
using geometry::Vec3;

namespace {

constexpr double kRho = 1000.0, kG = 9.81, kDeg = std::numbers::pi / 180.0;

struct Floating {
  ShipModel model;
  geometry::Hydrostatics hydro;
  double kg = 0;
};

Floating floating(geometry::TriMesh mesh, double draft, double kg, double kxx_of_beam = 0.4) {
  Floating s;
  s.kg = kg;
  const geometry::Box3 b = mesh.bounds();
  s.model.calm.draft = draft;
  s.model.calm.x_ref = 0.5 * (b.lo.x() + b.hi.x());
  s.hydro = geometry::computeHydrostatics(mesh, s.model.calm);
  const Vec3 g(s.hydro.centre_of_buoyancy.x(), 0, kg);
  s.model.hull = std::move(mesh);
  s.model.centre = s.model.gravity_centre = g;
  s.model.mass = kRho * s.hydro.volume;
  const double kxx = kxx_of_beam * s.hydro.waterline_beam, kyy = 0.25 * s.hydro.waterline_length;
  s.model.roll_inertia = s.model.mass * kxx * kxx;
  s.model.pitch_inertia = s.model.mass * kyy * kyy;
  return s;
}

Floating defaultHull(bool keels = true) {
  geometry::DefaultHull d = geometry::makeDefaultHull();
  Floating s = floating(d.mesh, d.design_draft, d.kg);
  if (keels)
    for (auto k : d.keels) s.model.keels.push_back(geometry::layBilgeKeel(s.model.hull, k));
  return s;
}

StationFactory quasiStatic(bool added_mass = true) {
  QuasiStaticSpec q;
  q.rho = kRho;
  q.g = kG;
  q.added_mass = added_mass;
  return [q](long id) { return std::make_unique<QuasiStaticStation>(id, q); };
}

}  // namespace

TEST(ShipDriver, StripEquilibriumIsCloseToTheMeshHydrostaticsAndAReleasedHullStaysThere) {
  Floating s = defaultHull();
  DriverSpec d;
  d.stations = 40;
  d.spacing = geometry::Spacing::Cosine;
  d.dt = 0.01;
  const Eigen::Vector2d eq = stripEquilibrium(s.model, d, kRho);
  const double draft = s.model.calm.draft;
  std::printf("strip equilibrium vs mesh hydrostatics (40 cosine stations): heave %.3g m = %.3f %% of the draft, pitch %.3g deg\n",
              eq(0), 100 * eq(0) / draft, eq(1) / kDeg);
  // The strip quadrature of the buoyancy and its moment: the equilibria differ by little.
  EXPECT_LT(std::abs(eq(0)), 0.005 * draft);
  EXPECT_LT(std::abs(eq(1)), 0.05 * kDeg);

  d.initial_position = Eigen::Vector4d(0, eq(0), 0, eq(1));
  ShipDriver drv(s.model, d, quasiStatic());
  double drift = 0, roll = 0, sway = 0;
  while (drv.time() < 10.0 - 1e-9) {
    drv.step();
    drift = std::max(drift, std::abs(drv.state().position(Heave)));  // from the mesh's hydrostatic draft
    roll = std::max(roll, std::abs(drv.state().position(Roll)));
    sway = std::max(sway, std::abs(drv.state().position(Sway)));
  }
  std::printf("released upright at the strip equilibrium: max |heave| from the hydrostatic draft over 10 s %.3g m (%.4f %% of the draft)\n",
              drift, 100 * drift / draft);
  EXPECT_LT(drift, 1e-3 * draft);
  EXPECT_LT(roll, 1e-6);
  EXPECT_LT(sway, 1e-6);
}

TEST(ShipDriver, HeeledAndHeldTheRollMomentIsTheWeightTimesGz) {
  Floating s = defaultHull(false);
  const geometry::HydrostaticModel hm(s.model.hull);
  const std::vector<double> heels{5 * kDeg, 10 * kDeg, 20 * kDeg};
  const auto gz = geometry::gzCurve(hm, s.hydro.volume, s.model.gravity_centre, heels, s.model.calm, false);
  DriverSpec d;
  d.stations = 60;
  d.dt = 0.01;
  d.free = {false, false, false, false};
  const double weight = s.model.mass * kG;
  const Vec3 g0 = s.model.calm.toEarth(s.model.gravity_centre);
  for (const auto& p : gz) {
    // The GZ position (constant displacement, trim held) as DOF about G: the same rotation, G moved.
    const Vec3 g1 = p.position.toEarth(s.model.gravity_centre);
    d.initial_position = Eigen::Vector4d(g1.y() - g0.y(), g1.z() - g0.z(), p.heel, 0);
    ShipDriver drv(s.model, d, quasiStatic(false));
    const double moment = drv.fluidLoads()(Roll);
    std::printf("heel %4.1f deg: roll moment %.5g N m, -GZ W %.5g N m (%+.3f %%), heave force / weight %.5f\n",
                p.heel / kDeg, moment, -p.gz * weight, 100 * (moment / (-p.gz * weight) - 1),
                drv.fluidLoads()(Heave) / weight);
    EXPECT_NEAR(moment, -p.gz * weight, 0.01 * std::abs(p.gz * weight));
  }
}

TEST(ShipDriver, NaturalRollPeriodFollowsStiffnessAndAddedInertia) {
  Floating s = defaultHull(false);
  DriverSpec d;
  d.stations = 30;
  d.spacing = geometry::Spacing::Cosine;
  d.dt = 0.005;
  d.free = {false, false, true, false};  // pure roll: no sway-roll coupling through A_13
  d.initial_position = Eigen::Vector4d(0, 0, 1 * kDeg, 0);
  ShipDriver drv(s.model, d, quasiStatic(true));
  double a44 = 0;
  for (const auto& st : drv.stations()) a44 += st.loads.added_mass(2, 2) * st.width;
  const double c44 = kRho * kG * s.hydro.volume * s.hydro.gm(s.kg);
  const double expected = 2 * std::numbers::pi * std::sqrt((s.model.roll_inertia + a44) / c44);
  // Period from the up-crossings of the roll record.
  std::vector<double> crossings;
  double prev = drv.state().position(Roll), tprev = 0;
  while (drv.time() < 4 * expected) {
    drv.step();
    const double r = drv.state().position(Roll);
    if (prev < 0 && r >= 0) crossings.push_back(tprev + (drv.time() - tprev) * (-prev) / (r - prev));
    prev = r, tprev = drv.time();
  }
  ASSERT_GE(crossings.size(), 3u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  std::printf("roll period %.4f s, 2 pi sqrt((I + A44) / (rho g V GM)) = %.4f s (A44 / I = %.3f)\n", period, expected,
              a44 / s.model.roll_inertia);
  EXPECT_GT(a44, 0);
  EXPECT_NEAR(period, expected, 0.02 * expected);
}

TEST(ShipDriver, PrismaticHullAtForwardSpeedReproducesZeroSpeed) {
  // A box barge: every plane inside the hull holds the same section, so passing planes change nothing.
  Floating s = floating(geometry::boxHull(2.0, 0.4, 0.3, 40, 20), 0.15, 0.12);
  auto run = [&](double speed) {
    DriverSpec d;
    d.stations = 20;
    d.dt = 0.01;
    d.speed = speed;
    d.margin_ahead = 0.2;
    d.margin_behind = 0.5;
    d.free = {true, true, true, false};  // pitch held: the lever arms of passing planes shift
    d.initial_position = Eigen::Vector4d(0, 0, 5 * kDeg, 0);
    ShipDriver drv(s.model, d, quasiStatic(true));
    std::vector<Eigen::Vector4d> q;
    std::size_t max_active = 0;
    while (drv.time() < 1.5 - 1e-9) {
      drv.step();
      q.push_back(drv.state().position);
      max_active = std::max(max_active, drv.stations().size());
    }
    return std::make_pair(q, max_active);
  };
  const auto [still, n0] = run(0.0);
  const auto [moving, n1] = run(2.0);  // 1.5 hull lengths in 1.5 s: every plane first inside the hull is retired
  ASSERT_EQ(still.size(), moving.size());
  double diff = 0, amp = 0;
  for (std::size_t i = 0; i < still.size(); ++i) {
    diff = std::max(diff, (still[i] - moving[i]).cwiseAbs().maxCoeff());
    amp = std::max(amp, std::abs(still[i](Roll)));
  }
  std::printf("prismatic hull, U = 2 m/s vs 0: max |dq| %.3g (roll amplitude %.3g rad), active planes %zu / %zu\n",
              diff, amp, n1, n0);
  EXPECT_LT(diff, 1e-3 * amp);
  EXPECT_GT(n1, n0);  // the margins hold planes outside the hull
}

TEST(ShipDriver, ResultsDoNotDependOnTheThreadCount) {
  Floating s = defaultHull();
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    DriverSpec d;
    d.stations = 16;
    d.dt = 0.01;
    d.initial_position = Eigen::Vector4d(0, 0, 8 * kDeg, 0.2 * kDeg);
    ShipDriver drv(s.model, d, quasiStatic(true));
    for (int n = 0; n < 100; ++n) drv.step();
    return std::make_pair(drv.state().position, drv.state().velocity);
  };
  const auto one = run(1), two = run(2), three = run(3);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one.first, two.first);
  EXPECT_EQ(one.second, two.second);
  EXPECT_EQ(one.first, three.first);
}

TEST(ShipDriver, RejectsBadSpecs) {
  Floating s = defaultHull();
  DriverSpec d;
  d.dt = 0;
  EXPECT_THROW(ShipDriver(s.model, d, quasiStatic()), InputError);
  d.dt = 0.01;
  s.model.calm.heel = 0.1;
  EXPECT_THROW(ShipDriver(s.model, d, quasiStatic()), InputError);
}

// A run whose roll passes 90 deg stops with a NumericalFault naming the step, instead of overflowing
// (a diverged viscous decay once ran on to 1e75 deg without a word): here a prescribed roll of 178 deg/s.
TEST(ShipDriver, RollBeyondARightAngleIsANumericalFault) {
  Floating s = defaultHull(false);
  DriverSpec d;
  d.stations = 10;
  d.dt = 0.01;
  d.free = {false, false, false, false};
  d.prescribed[Roll] = [](double t) { return DofState{std::numbers::pi * t / 1.01, std::numbers::pi / 1.01, 0}; };
  ShipDriver drv(s.model, d, quasiStatic(false));
  long steps = 0;
  try {
    for (; steps < 100; ++steps) drv.step();
    FAIL() << "no fault within 100 steps";
  } catch (const NumericalFault& f) {
    EXPECT_NE(std::string(f.what()).find("beyond 90 deg"), std::string::npos) << f.what();
  }
  EXPECT_EQ(steps, 50);  // 50 steps to t = 0.50 s; roll passes pi / 2 at t = 0.505 s, in the next
}
