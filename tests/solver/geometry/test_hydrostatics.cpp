// Hydrostatics of analytic shapes against their closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/common/error.hpp"
#include "solver/geometry/hydrostatics.hpp"
#include "solver/geometry/shapes.hpp"

using namespace ssfsrvm::geometry;

TEST(Hydrostatics, BoxMatchesClosedFormExactly) {
  // Box L x B x D at draft T: V = LBT, KB = T/2, BM_T = B^2/(12T), BM_L = L^2/(12T), wetted LB + 2T(L+B).
  const double L = 3, B = 0.8, D = 0.6, T = 0.25;
  const Hydrostatics h = computeHydrostatics(boxHull(L, B, D, 6, 6), FloatingPosition{T, 0, 0, 1.5});
  EXPECT_NEAR(h.volume, L * B * T, 1e-12);
  EXPECT_NEAR(h.centre_of_buoyancy.x(), L / 2, 1e-12);
  EXPECT_NEAR(h.centre_of_buoyancy.y(), 0, 1e-12);
  EXPECT_NEAR(h.kb, T / 2, 1e-12);
  EXPECT_NEAR(h.waterplane_area, L * B, 1e-12);
  EXPECT_NEAR(h.centre_of_flotation.x(), L / 2, 1e-12);
  EXPECT_NEAR(h.bm_transverse, B * B / (12 * T), 1e-12);
  EXPECT_NEAR(h.bm_longitudinal, L * L / (12 * T), 1e-11);
  EXPECT_NEAR(h.wetted_area, L * B + 2 * T * (L + B), 1e-12);
  EXPECT_NEAR(h.waterline_length, L, 1e-12);
  EXPECT_NEAR(h.waterline_beam, B, 1e-12);
  EXPECT_EQ(h.open_edges_under_water, 0u);
}

TEST(Hydrostatics, CylinderMetacentreIsOnTheAxis) {
  // Half-immersed circular cylinder (axis along x): KB = R - 4R/(3 pi), BM = 4R/(3 pi), so KM = R.
  // The 720-gon mesh differs from the circle by ~1e-5 relative.
  const double R = 0.5, L = 2.0;
  const TriMesh cyl = cylinderHull(L, R, R, 720, 4);
  const Hydrostatics h = computeHydrostatics(cyl, FloatingPosition{R, 0, 0, 1.0});
  EXPECT_NEAR(h.volume, M_PI * R * R / 2 * L, 1e-4 * h.volume);
  EXPECT_NEAR(h.kb, R - 4 * R / (3 * M_PI), 1e-4 * R);
  EXPECT_NEAR(h.bm_transverse, 4 * R / (3 * M_PI), 1e-4 * R);
  EXPECT_NEAR(h.km_transverse, R, 1e-4 * R);
  // G a below the axis: GZ = a sin(phi) at every heel (B stays on the vertical through the axis).
  const double a = 0.1;
  const auto gz = gzCurve(HydrostaticModel(cyl), h.volume, Vec3(1.0, 0, R - a), {0.2, 0.6, 1.0},
                          FloatingPosition{R, 0, 0, 1.0}, false);
  for (const auto& p : gz) EXPECT_NEAR(p.gz, a * std::sin(p.heel), 1e-4 * R) << p.heel;
}

TEST(Hydrostatics, WigleyHullToOnePartInAThousand) {
  // Wigley hull y = (B/2)(1 - xi^2)(1 - zeta^2): V = (4/9) L B T, KB = 5T/8, A_wp = (2/3) L B,
  // BM_T = I_T / V with I_T = (4/105) L B^3, i.e. BM_T = 3 B^2 / (35 T); LCB = LCF = L/2.
  const double L = 4.0, B = 0.4, T = 0.25, D = 0.4;
  const Hydrostatics h = computeHydrostatics(wigleyHull(L, B, T, D, 301, 91), FloatingPosition{T, 0, 0, L / 2});
  const double rel = 1e-3;
  EXPECT_NEAR(h.volume, 4.0 / 9.0 * L * B * T, rel * 4.0 / 9.0 * L * B * T);
  EXPECT_NEAR(h.kb, 5.0 * T / 8.0, rel * 5.0 * T / 8.0);
  EXPECT_NEAR(h.centre_of_buoyancy.x(), L / 2, rel * L);
  EXPECT_NEAR(h.waterplane_area, 2.0 / 3.0 * L * B, rel * 2.0 / 3.0 * L * B);
  EXPECT_NEAR(h.waterplane_i_transverse, 4.0 / 105.0 * L * B * B * B, rel * 4.0 / 105.0 * L * B * B * B);
  EXPECT_NEAR(h.bm_transverse, 3.0 * B * B / (35.0 * T), rel * 3.0 * B * B / (35.0 * T));
}

TEST(Hydrostatics, WallSidedBoxGzFormula) {
  // Wall-sided formula (exact for a box while deck and bilge stay clear):
  // GZ = sin(phi) (GM + BM tan^2(phi) / 2).
  const double L = 2, B = 1, D = 0.8, T = 0.3, KG = 0.35;
  const TriMesh box = boxHull(L, B, D, 4, 16);
  const HydrostaticModel model(box);
  const FloatingPosition upright{T, 0, 0, 1.0};
  const Hydrostatics h = model.at(upright);
  const double gm = h.gm(KG), bm = h.bm_transverse;
  std::vector<double> heels;
  for (double d : {2.0, 5.0, 10.0, 20.0, 25.0}) heels.push_back(d * M_PI / 180);
  for (const auto& p : gzCurve(model, h.volume, Vec3(1.0, 0, KG), heels, upright, false)) {
    const double t = std::tan(p.heel);
    EXPECT_NEAR(p.gz, std::sin(p.heel) * (gm + 0.5 * bm * t * t), 1e-10) << p.heel;
    EXPECT_NEAR(model.at(p.position).volume, h.volume, 1e-10 * h.volume);
  }
}

TEST(Hydrostatics, DraftForVolumeInvertsTheVolume) {
  const TriMesh w = wigleyHull(4.0, 0.4, 0.25, 0.4, 81, 31);
  const HydrostaticModel model(w);
  for (double t : {0.05, 0.17, 0.25, 0.33}) {
    FloatingPosition p{t, 0.1, 0.01, 2.0};
    const double v = model.volumeAt(p);
    p.draft = 0.2;
    EXPECT_NEAR(draftForVolume(model, v, p), t, 1e-9);
  }
  EXPECT_THROW(draftForVolume(model, 10.0, FloatingPosition{0.2, 0, 0, 2.0}), ssfsrvm::InputError);
}

TEST(Hydrostatics, EquilibriumPutsBUnderG) {
  const double L = 4, B = 1, D = 1, rho = 1025;
  const TriMesh box = boxHull(L, B, D, 8, 8);
  const HydrostaticModel model(box);
  MassProperties m;
  m.mass = rho * L * B * 0.3;
  m.centre_of_gravity = Vec3(2.1, 0, 0.4);  // 0.1 m forward of the middle: trims by the head
  const FloatingPosition p = equilibrium(model, m, rho, FloatingPosition{0.2, 0, 0, 2.0});
  const Hydrostatics h = model.at(p);
  EXPECT_NEAR(rho * h.volume, m.mass, 1e-9 * m.mass);
  EXPECT_NEAR(h.centre_of_buoyancy_earth.x(), p.toEarth(m.centre_of_gravity).x(), 1e-9 * L);
  EXPECT_GT(p.trim, 0);
  // Linear theory: tan(theta) = (x_G - x_B0) / GM_L, GM_L = KB + BM_L - KG (box at T = 0.3).
  const double gml = 0.15 + L * L / (12 * 0.3) - 0.4;
  EXPECT_NEAR(std::tan(p.trim), 0.1 / gml, 0.02 * 0.1 / gml);
  // G off the centre plane: the hull heels until B is under G.
  m.centre_of_gravity = Vec3(2.0, 0.02, 0.4);
  const FloatingPosition q = equilibrium(model, m, rho, FloatingPosition{0.2, 0, 0, 2.0});
  EXPECT_LT(q.heel, 0);  // G to port: port side goes down, a negative heel
  EXPECT_NEAR(model.at(q).centre_of_buoyancy_earth.y(), q.toEarth(m.centre_of_gravity).y(), 1e-9);
}

TEST(Hydrostatics, AHullAboveTheWaterIsAnError) {
  const TriMesh box = boxHull(2, 1, 0.5, 2, 2);
  EXPECT_THROW(computeHydrostatics(box, FloatingPosition{-0.1, 0, 0, 1.0}), ssfsrvm::InputError);
}
