// A PMM test as a case ([pmm] keys of solver/cases/ship_case): the prescribed motion, the loads, the
// first-harmonic analysis and seed 001's non-dimensional forms end to end, on a half-immersed
// circular cylinder whose planes carry the infinite-frequency added mass (quasi-static stations):
// then Y = -A22 L v_dot and N = -A22 sum(L^2 dL) r_dot with A22 = 2 rho a^2 / pi (the half-immersed
// circle, tests/solver/section/test_added_mass.cpp), and Y_v, N_v vanish (no memory, fore-aft symmetric).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "solver/cases/ship_case.hpp"
#include "solver/common/error.hpp"
#include "solver/geometry/mesh_io.hpp"
#include "solver/geometry/shapes.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::cases;

namespace {

constexpr double kPi = std::numbers::pi, kRadius = 0.2, kLength = 2.0;

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("ssfsrvm_pmm_run_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

ShipCase cylinderPmm(const std::filesystem::path& dir, const std::string& motion) {
  const auto mesh = dir / "cylinder.stl";
  geometry::writeBinaryStl(geometry::cylinderHull(kLength, kRadius, kRadius, 120, 4), mesh);
  ShipCase c;
  ParamTable t;
  declareShipCase(t, c);
  t.assign("hull.file=" + mesh.string());
  t.assign("condition.draft=0.2");
  t.assign("condition.kg=0.1");
  t.assign("stations.count=20");
  t.assign("numerics.station_model=quasi-static");
  t.assign("numerics.dt=0.02");
  t.assign("numerics.t_end=3.6");  // three periods, the first left out
  t.assign("motion.speed=1.0");
  t.assign("motion.roll=false");
  t.assign("initial.heel=0");
  t.assign("pmm.motion=" + motion);
  t.assign("pmm.y_max=0.02");
  t.assign("pmm.period=1.2");
  recordParameters(t, c);
  return c;
}

nlohmann::json runToEnd(const ShipCase& c, const std::filesystem::path& out) {
  auto run = makeShipRun(c, out);
  while (!run->finished()) run->step();
  run.reset();
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in)["pmm"];
}

}  // namespace

TEST(PmmRun, PureSwayOfACylinderGivesItsAddedMassAsYvdot) {
  const auto dir = scratch("sway");
  const nlohmann::json p = runToEnd(cylinderPmm(dir, "sway"), dir / "out");
  ASSERT_FALSE(p.contains("error")) << p.dump();
  const double a22 = 2 * 1000.0 * kRadius * kRadius / kPi;
  // Seed 001's tables' form (analysis/pmm.hpp): over 0.5 rho L^2 T, T the draft (= the radius here).
  const double yvdot = -a22 * kLength / (0.5 * 1000.0 * std::pow(kLength, 2) * kRadius);
  std::printf("pure sway: Yvdot' %.6f (closed form %.6f, %+.2f %%), Yv' %.3g, Nvdot' %.3g, Nv' %.3g\n",
              p["Yvdot"].get<double>(), yvdot, 100 * (p["Yvdot"].get<double>() / yvdot - 1), p["Yv"].get<double>(),
              p["Nvdot"].get<double>(), p["Nv"].get<double>());
  EXPECT_EQ(p["motion"], "pure_sway");
  // 2 %: the 120-facet polygon and the planes passing the cylinder's flat ends (one plane of 20
  // enters or leaves at a time).
  EXPECT_NEAR(p["Yvdot"].get<double>(), yvdot, 0.02 * std::abs(yvdot));
  EXPECT_LT(std::abs(p["Yv"].get<double>()), 0.01 * std::abs(yvdot));
  EXPECT_LT(std::abs(p["Nvdot"].get<double>()), 0.01 * std::abs(yvdot));
  // The traces carry the yaw moment as their last column.
  std::ifstream csv(dir / "out" / "traces.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",N_yaw"), std::string::npos) << header;
}

// pmm.lpp is the length of the non-dimensional forms (seed 001 uses Lpp, not the waterline length):
// the same run with lpp = 2.5 m gives Yvdot' = Yvdot / (0.5 rho Lpp^2 T), the load being the same; and
// pmm.draft likewise for T.
TEST(PmmRun, TheStatedLppAndDraftAreTheLengthsOfTheNonDimensionalForms) {
  const auto dir = scratch("lpp");
  ShipCase c = cylinderPmm(dir, "sway");
  const nlohmann::json wl = runToEnd(c, dir / "waterline");
  c.pmm_lpp = 2.5;
  const nlohmann::json lpp = runToEnd(c, dir / "lpp");
  ASSERT_FALSE(wl.contains("error") || lpp.contains("error"));
  EXPECT_NEAR(lpp["Yvdot"].get<double>(), wl["Yvdot"].get<double>() * std::pow(kLength / 2.5, 2),
              1e-9 * std::abs(wl["Yvdot"].get<double>()));
  EXPECT_DOUBLE_EQ(wl["draft_m"].get<double>(), kRadius);  // 0: the hull's draft
  c.pmm_draft = 0.1;
  const nlohmann::json draft = runToEnd(c, dir / "draft");
  EXPECT_NEAR(draft["Yvdot"].get<double>(), lpp["Yvdot"].get<double>() * kRadius / 0.1, 1e-9 * std::abs(lpp["Yvdot"].get<double>()));
}

TEST(PmmRun, PureYawOfACylinderGivesItsAddedInertiaAsNrdot) {
  const auto dir = scratch("yaw");
  const nlohmann::json p = runToEnd(cylinderPmm(dir, "yaw"), dir / "out");
  ASSERT_FALSE(p.contains("error")) << p.dump();
  const double a22 = 2 * 1000.0 * kRadius * kRadius / kPi;
  // sum(L^2 dL) -> L^3 / 12 over the length for fine strips.
  const double nrdot = -a22 * std::pow(kLength, 3) / 12 / (0.5 * 1000.0 * std::pow(kLength, 4) * kRadius);
  std::printf("pure yaw: Nrdot' %.6f (closed form %.6f, %+.2f %%), Nr' %.3g, Yrdot' %.3g\n", p["Nrdot"].get<double>(),
              nrdot, 100 * (p["Nrdot"].get<double>() / nrdot - 1), p["Nr"].get<double>(), p["Yrdot"].get<double>());
  EXPECT_EQ(p["motion"], "pure_yaw");
  EXPECT_NEAR(p["Nrdot"].get<double>(), nrdot, 0.03 * std::abs(nrdot));
  EXPECT_LT(std::abs(p["Yrdot"].get<double>()), 0.02 * std::abs(nrdot) * 12);
}

TEST(PmmRun, ATestWithoutAmplitudeOrYawWithoutSpeedIsAnInputError) {
  const auto dir = scratch("bad");
  ShipCase c = cylinderPmm(dir, "sway");
  c.pmm_y_max = 0;
  EXPECT_THROW(makeShipRun(c, {}), InputError);
  c = cylinderPmm(dir, "yaw");
  c.speed = 0;
  EXPECT_THROW(makeShipRun(c, {}), InputError);
}
