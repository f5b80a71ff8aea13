// The public hull meshes of ../shared/data/hulls against their documented particulars
// (../shared/data/SOURCES.md gives the scale and axes of each file). Tolerance 1% as the
// foundation issue asks; the meshes are coarse or rebuilt, so a few tenths of a percent is typical.
#include <gtest/gtest.h>

#include "solver/geometry/hydrostatics.hpp"
#include "solver/geometry/mesh_io.hpp"
#include "support/data_dir.hpp"

using namespace ssfsrvm::geometry;

TEST(SharedHulls, DtcModelScale) {
  // DTC-scaled.stl.gz: OpenFOAM's DTC at 1:59.407, x from the AP forward, z up from the baseline.
  // Documented: Lpp 5.976 m, T 0.244 m, displacement 173467 m^3 full scale = 0.8274 m^3 at 1:59.407;
  // the centre of mass in OpenFOAM's DTCHullMoving case (even keel) is x = 2.929541 m, so LCB = 2.9295 m.
  SSFSRVM_REQUIRE_DATA(file, "hulls/DTC-scaled.stl.gz");
  const LoadedHull h = loadHull(file);
  EXPECT_EQ(h.report.boundary_edges, 0u);
  const Hydrostatics hs = computeHydrostatics(h.mesh, FloatingPosition{0.244, 0, 0, 2.988});
  const double lpp = 5.976;
  EXPECT_NEAR(hs.volume, 173467.0 / std::pow(59.407, 3), 0.01 * 0.8274);
  EXPECT_NEAR(hs.centre_of_buoyancy.x(), 2.929541, 0.01 * lpp);
  EXPECT_NEAR(hs.centre_of_buoyancy.y(), 0.0, 1e-6);
}

TEST(SharedHulls, DtcAtTheMashconScale) {
  // The same mesh scaled to the FHR/MASHCON 1:89.11 model: seed 001, Table 2 gives Lpp 3.984 m,
  // B 0.572 m, d 0.163 m, displacement 0.2458 m^3.
  SSFSRVM_REQUIRE_DATA(file, "hulls/DTC-scaled.stl.gz");
  ImportOptions o;
  o.scale = 59.407 / 89.11;
  const LoadedHull h = loadHull(file, o);
  const Hydrostatics hs = computeHydrostatics(h.mesh, FloatingPosition{0.163, 0, 0, 1.992});
  EXPECT_NEAR(hs.volume, 0.2458, 0.01 * 0.2458);
  EXPECT_NEAR(hs.waterline_beam, 0.572, 0.01 * 0.572);
}

TEST(SharedHulls, Dtmb5415FullScale) {
  // dtmb5415_fullscale_navaltoolbox.stl: metres, x forward from the AP, baseline z = 0.
  // SIMMAN 2014: T 6.15 m, displacement 8424.4 m^3, LCB -0.683% Lpp (forward positive) from
  // midships, Lpp 142 m, so LCB = 71 - 0.00683 * 142 = 70.03 m from the AP.
  SSFSRVM_REQUIRE_DATA(file, "hulls/dtmb5415_fullscale_navaltoolbox.stl");
  const LoadedHull h = loadHull(file);
  const Hydrostatics hs = computeHydrostatics(h.mesh, FloatingPosition{6.15, 0, 0, 71.0});
  EXPECT_NEAR(hs.volume, 8424.4, 0.01 * 8424.4);
  EXPECT_NEAR(hs.centre_of_buoyancy.x(), 71.0 - 0.00683 * 142.0, 0.01 * 142.0);
  EXPECT_NEAR(hs.waterline_beam, 19.06, 0.01 * 19.06);
}

TEST(SharedHulls, Dtmb5415ModelScaleHalfHullFromIges) {
  // The half hull evaluated from the Gothenburg 2000 IGES (open at the centre plane and the deck):
  // bow toward -x, z = 0 at the design waterline. Mirrored on import and lifted by T = 0.248 m so
  // that the baseline is z = 0. INSEAN model (SIMMAN 2014): displacement 0.554 m^3, Bwl 0.768 m.
  SSFSRVM_REQUIRE_DATA(file, "hulls/dtmb5415_gothenburg2000_modelscale_halfhull_from_iges.stl");
  ImportOptions o;
  o.forward = "-x";
  o.offset = Vec3(0, 0, 0.248);
  const LoadedHull h = loadHull(file, o);
  EXPECT_TRUE(h.report.mirrored);
  const Hydrostatics hs = computeHydrostatics(h.mesh, FloatingPosition{0.248, 0, 0, 0.0});
  EXPECT_NEAR(hs.volume, 0.554, 0.01 * 0.554);
  EXPECT_NEAR(hs.waterline_beam, 0.768, 0.01 * 0.768);
}

TEST(SharedHulls, Kvlcc2FullScale) {
  // KVLCC2 (NMRI grids, closed underwater hull): SSPA model-test parameters (kvlcc2_roll_decay_SSPA/
  // model_test_parameters.csv, full scale): T 20.8 m, displacement 312653 m^3, KG 18.6 m, GM 5.73 m;
  // LCB 11.267 m forward of midships (CONDITIONS.md), x forward from the AP so midships is 160 m.
  SSFSRVM_REQUIRE_DATA(file, "hulls/kvlcc2_fullscale_nmri_underwater_closed.stl");
  const LoadedHull h = loadHull(file);
  const Hydrostatics hs = computeHydrostatics(h.mesh, FloatingPosition{20.8, 0, 0, 160.0});
  EXPECT_NEAR(hs.volume, 312653.0, 0.01 * 312653.0);
  EXPECT_NEAR(hs.centre_of_buoyancy.x(), 160.0 + 11.267, 0.01 * 320.0);
  EXPECT_NEAR(hs.gm(18.6), 5.73, 0.01 * 5.73);
}
