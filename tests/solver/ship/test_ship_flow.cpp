// The driver with the free-surface flow station (solver/section/flow_station), inviscid, zero speed:
// the natural roll period against the hydrostatic stiffness and the computed added inertia, and a
// hull released upright at its calm equilibrium that stays there.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <omp.h>

#include "solver/analysis/decay.hpp"
#include "solver/cases/ship_case.hpp"
#include "solver/geometry/default_hull.hpp"
#include "solver/geometry/hydrostatics.hpp"
#include "solver/section/flow_station.hpp"
#include "solver/section/forced_motion.hpp"
#include "solver/ship/ship_run.hpp"
#include "support/data_dir.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::ship;
using geometry::Vec3;

namespace {

constexpr double kRho = 1000.0, kG = 9.81, kDeg = std::numbers::pi / 180.0;

struct Hull {
  ShipModel model;
  geometry::Hydrostatics hydro;
  double kg = 0;
};

Hull defaultHull() {
  geometry::DefaultHull d = geometry::makeDefaultHull();
  Hull h;
  h.kg = d.kg;
  const geometry::Box3 b = d.mesh.bounds();
  h.model.calm.draft = d.design_draft;
  h.model.calm.x_ref = 0.5 * (b.lo.x() + b.hi.x());
  h.hydro = geometry::computeHydrostatics(d.mesh, h.model.calm);
  const Vec3 g(h.hydro.centre_of_buoyancy.x(), 0, d.kg);
  h.model.hull = std::move(d.mesh);
  h.model.centre = h.model.gravity_centre = g;
  h.model.mass = kRho * h.hydro.volume;
  const double kxx = 0.4 * h.hydro.waterline_beam, kyy = 0.25 * h.hydro.waterline_length;
  h.model.roll_inertia = h.model.mass * kxx * kxx;
  h.model.pitch_inertia = h.model.mass * kyy * kyy;
  return h;
}

// A tank per plane sized by the roll wavelength (as ship_case.cpp does).
StationFactory flow(double beam, double t_roll) {
  const double lam = kG * t_roll * t_roll / (2 * std::numbers::pi);
  section::StationSpec st;
  st.flow.rho = kRho;
  st.flow.g = kG;
  st.flow.domain.depth = std::max(lam / 2, 3 * beam);
  st.flow.domain.half_length = 0.5 * beam + 5 * lam;
  st.flow.domain.body_panels = 80;
  st.flow.domain.fs_dx = lam / 20;
  st.flow.domain.fs_dx_near = std::min(lam / 60, beam / 20);
  st.flow.domain.fs_growth = 1.15;
  st.flow.domain.closure_dx_max = lam / 8;
  st.flow.beach = {2 * lam, 2 * std::numbers::pi / t_roll};
  return [st](long id) {
    section::StationSpec s = st;
    s.seed = 1 + static_cast<std::uint64_t>(id);
    return section::makeFlowStation(s);
  };
}

std::vector<double> upCrossings(ShipDriver& drv, double t_end) {
  std::vector<double> c;
  double prev = drv.state().position(Roll), tprev = drv.time();
  while (drv.time() < t_end) {
    drv.step();
    const double r = drv.state().position(Roll);
    if (prev < 0 && r >= 0) c.push_back(tprev + (drv.time() - tprev) * (-prev) / (r - prev));
    prev = r, tprev = drv.time();
  }
  return c;
}

}  // namespace

TEST(ShipFlow, InviscidNaturalRollPeriodFollowsStiffnessAndAddedInertia) {
  Hull h = defaultHull();
  const double c44 = kRho * kG * h.hydro.volume * h.hydro.gm(h.kg);
  const double t_dry = 2 * std::numbers::pi * std::sqrt(h.model.roll_inertia / c44);
  DriverSpec d;
  d.stations = 12;
  d.spacing = geometry::Spacing::Cosine;
  d.dt = t_dry / 150;
  d.free = {false, false, true, false};  // roll alone: the period of the roll equation
  d.initial_position = Eigen::Vector4d(0, 0, 2 * kDeg, 0);
  ShipDriver drv(h.model, d, flow(h.hydro.waterline_beam, t_dry));
  double a44 = 0;
  for (const auto& st : drv.stations()) a44 += st.loads.added_mass(2, 2) * st.width;
  const double expected = 2 * std::numbers::pi * std::sqrt((h.model.roll_inertia + a44) / c44);
  const auto c = upCrossings(drv, 3.6 * expected);
  ASSERT_GE(c.size(), 3u);
  const double period = (c.back() - c.front()) / static_cast<double>(c.size() - 1);
  // The added inertia at the roll frequency: every station's section forced in roll at that period
  // (frequency-domain strip theory, section/forced_motion), summed over the strips.
  double a44_omega = 0;
  for (const auto& st : drv.stations()) {
    ASSERT_EQ(st.section.size(), 1u);
    section::ForcedMotionSpec f;
    f.mode = 2;
    f.amplitude = 2 * kDeg;
    f.period = period;
    f.cycles = 14;
    f.analysis_cycles = 6;
    f.ref = section::cplx(0, h.kg - h.model.calm.draft);
    a44_omega += section::runForcedMotion(st.section[0], f).added_mass(2) * st.width;
  }
  const double at_omega = 2 * std::numbers::pi * std::sqrt((h.model.roll_inertia + a44_omega) / c44);
  std::printf("flow stations, inviscid: roll period %.4f s; 2 pi sqrt((I + A44(omega)) / C44) = %.4f s (%+.2f %%); "
              "with A44(inf) %.4f s; A44(omega) / I = %.3f, A44(inf) / I = %.3f\n",
              period, at_omega, 100 * (period / at_omega - 1), expected, a44_omega / h.model.roll_inertia,
              a44 / h.model.roll_inertia);
  EXPECT_GT(a44, 0);
  EXPECT_NEAR(period, at_omega, 0.02 * at_omega);
}

TEST(ShipFlow, ReleasedUprightAtItsEquilibriumTheHullStays) {
  Hull h = defaultHull();
  DriverSpec d;
  d.stations = 21;  // as the default case: the strip equilibrium is then within 0.1 % of the mesh draft
  d.spacing = geometry::Spacing::Cosine;
  d.dt = 0.02;
  const Eigen::Vector2d eq = stripEquilibrium(h.model, d, kRho);
  d.initial_position = Eigen::Vector4d(0, eq(0), 0, eq(1));
  ShipDriver drv(h.model, d, flow(h.hydro.waterline_beam, 1.6));
  double drift = 0, about_eq = 0;
  while (drv.time() < 10.0 - 1e-9) {
    drv.step();
    drift = std::max(drift, std::abs(drv.state().position(Heave)));  // from the mesh's hydrostatic draft
    about_eq = std::max(about_eq, std::abs(drv.state().position(Heave) - eq(0)));
  }
  std::printf("flow stations: strip equilibrium %.3g m from the mesh draft, heave drift about it %.3g m\n", eq(0), about_eq);
  std::printf("flow stations: max |heave| from the hydrostatic draft over 10 s %.3g m = %.4f %% of the draft\n", drift,
              100 * drift / h.model.calm.draft);
  // The flow keeps the hull where it was released; the release point is the strip model's own equilibrium,
  // which differs from the mesh draft by the strip quadrature (0.13 % of the draft with 21 cosine
  // strips; 0.06 % with 40, test_ship_run.cpp).
  EXPECT_LT(about_eq, 1e-3 * h.model.calm.draft);
  EXPECT_LT(drift, 2e-3 * h.model.calm.draft);
}

TEST(ShipFlow, ResultsDoNotDependOnTheThreadCount) {
  Hull h = defaultHull();
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    DriverSpec d;
    d.stations = 8;
    d.dt = 0.02;
    d.initial_position = Eigen::Vector4d(0, 0, 8 * kDeg, 0.1 * kDeg);
    ShipDriver drv(h.model, d, flow(h.hydro.waterline_beam, 1.6));
    for (int n = 0; n < 25; ++n) drv.step();
    return std::make_pair(drv.state().position, drv.state().velocity);
  };
  const auto one = run(1), two = run(2);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one.first, two.first);
  EXPECT_EQ(one.second, two.second);
}

// KVLCC2 at 0 kn (SSPA 1:68, run 21338) through the shipped case file: the analyser on the computed
// and on the measured decay, natural period over the first five cycles within 3 %. The damping is
// printed, not checked: the inviscid stations radiate waves only (no eddy, friction or lift damping).
TEST(ShipFlow, Kvlcc2NaturalPeriodMatchesTheSspaDecay) {
  SSFSRVM_REQUIRE_DATA(measured, "experiments/kvlcc2_roll_decay_SSPA/model_test_21338.csv");
  cases::ShipCase c;
  cases::ParamTable t;
  cases::declareShipCase(t, c);
  t.loadFile(std::filesystem::path(SSFSRVM_SOURCE_DIR) / "assets/cases/kvlcc2_0kn.toml");
  c.data_dir = ssfsrvm::test::dataDir().string();
  c.t_end = 16.0;  // six periods: five full cycles after the first extremum
  auto run = cases::makeShipRun(c, {});
  while (!run->finished()) run->step();
  const cases::RunSnapshot s = run->snapshot();
  analysis::DecayRecord rec;
  rec.source = "computed";
  for (std::size_t i = 0; i < s.trace.size(); ++i) rec.t.push_back(s.trace[i].t), rec.phi.push_back(s.trace[i].position(Roll));
  const auto computed = analysis::analyseDecay(rec).firstCycles(5);
  const auto exp = analysis::analyseDecay(analysis::readDecayRecord(measured.string(), "time", "phi")).firstCycles(5);
  std::printf("KVLCC2 0 kn, first 5 cycles: period %.4f s computed, %.4f s measured (%+.2f %%); zeta %.4f computed, "
              "%.4f measured\n",
              computed.period, exp.period, 100 * (computed.period / exp.period - 1), computed.zeta, exp.zeta);
  EXPECT_NEAR(computed.period, exp.period, 0.03 * exp.period);
}
