// The DTC (1:89.11) straight ahead in shallow water, h = 2.0 T, heave and pitch free: FHR /
// MASHCON 2019 open data runs C1 (u 0.327 m/s) and C2 (u 0.872 m/s), ../shared/data/experiments/
// dtc_fhr_mashcon2019_ship_in_waves/ (SOURCES.md). The measured means come from the records by the
// same code that averages our runs (steadyMeans). The inviscid 2-D+t planes carry no longitudinal
// (return) flow under the hull, which is what makes a ship squat in subcritical shallow water (Tuck
// 1966; C2's depth Froude number is 0.49); each plane instead sends its section's growth away as long
// waves, the F -> infinity limit, which lifts the bow. Since 2026-12-14 (eighth session) the driver
// replaces that common part by Tuck's outer flow (numerics.shallow_water_outer, on;
// solver/ship/shallow_outer.hpp): C2 now sinks by its measured amount and trims by the bow as
// measured, too much. This test records the errors of the committed method and fails when any gets
// worse than the committed figure (issue 7): a regression guard, not a validation.
//
// Numerics here: 10 planes, 40 body panels, dt 0.08 s (CI's budget: C1 32 s, C2 20 s simulated,
// 650 steps, about 2 CPU minutes together on the shared machine). Convergence before the quadratic
// term (C2; sinkage mm, trim mm/m):
// 10 planes/40 panels/dt 0.08 -2.942, +11.516; 16/60/0.04 (the case file) -2.541, +11.636;
// 25/60/0.04 -2.535, +11.621. The case file is converged in planes (0.2 %); these cheap numerics
// are 16 % off in sinkage, 1 % in trim, far inside the errors held. C1 at the case file's numerics
// (40 s): +0.021 mm, +3.952 mm/m (here -0.072, +3.876); its sinkage swings +-0.6 mm as each plane
// is born at the bow (every 0.77 s), the size of the measured mean. Steady by 2 s (0.4 L/u) in
// every run; the window is 2 L/u to the end (straightRunWindow). What the strip quadrature alone
// gives as the planes pass (C2 with quasi-static planes, no flow): +0.448 mm, -0.718 mm/m.
// With the quadratic term and d V_n / dt, at the case files' numerics (16/60/0.04): C1 +0.383 mm,
// +3.900 mm/m; C2 +0.063 mm, +11.180 mm/m (here +0.294, +3.830 and -0.318, +11.147: C2's sinkage is
// now a residual of nearly cancelling terms, 0.4 mm apart between the two numerics).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "solver/cases/pmm_matrix.hpp"
#include "solver/cases/pmm_reference.hpp"
#include "solver/cases/ship_case.hpp"
#include "support/data_dir.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::cases;

TEST(StraightRunDtc, MeasuredMeansAsSourcesStates) {
  // SOURCES.md's derived means over pi-BEM's windows: C1 (125-175 s) u 0.327 m/s, heave 0.727 mm,
  // trim -0.074 mm/m; C2 (40-70 s) u 0.872, heave 6.67, trim -0.84 (to the digits given).
  struct Stated {
    const char* test;
    double u, heave_mm, trim_mm_per_m, digits;
  };
  for (const Stated& s : {Stated{"C1", 0.327, 0.727, -0.074, 1e-3}, Stated{"C2", 0.872, 6.67, -0.84, 1e-2}}) {
    const StraightRunReference* r = matchStraightRun(2.0, s.u);
    ASSERT_NE(r, nullptr) << s.test;
    SSFSRVM_REQUIRE_DATA(dat, r->file);
    const SteadyMeans m = steadyMeans(readMashconRecord(dat), r->t0, r->t1);
    std::printf("%s measured %.0f-%.0f s: u %.4f m/s, sinkage %+.4f mm, trim %+.4f mm/m (halves %+.3f %+.3f mm)\n",
                s.test, m.t0, m.t1, m.speed, m.sinkage_mm, m.trim_mm_per_m, m.sinkage_first_half_mm,
                m.sinkage_second_half_mm);
    EXPECT_NEAR(m.speed, s.u, 1e-3) << s.test;
    EXPECT_NEAR(m.sinkage_mm, s.heave_mm, 0.5 * s.digits) << s.test;
    EXPECT_NEAR(m.trim_mm_per_m, s.trim_mm_per_m, 0.5 * s.digits) << s.test;
  }
}

TEST(StraightRunDtc, C1AndC2ErrorsDoNotGrow) {
  SSFSRVM_REQUIRE_DATA(mesh, "hulls/DTC-scaled.stl.gz");
  struct Committed {
    const char* test;
    double t_end, sinkage_error, trim_error;  // |error| of the committed method, per cent, with a margin
  };
  // Measured (2026-12-14, with the quadratic body pressure and the deforming sections' d V_n / dt in
  // phi_t), sinkage + down, trim < 0 by the bow; measured means in brackets:
  // C1 sinkage +0.294 mm (+0.727), trim +3.830 mm/m (-0.074): errors -59.6 %, +5278 %;
  // C2 sinkage -0.318 mm (+6.665), trim +11.147 mm/m (-0.836): errors -104.8 %, +1433 %.
  // Steps of the physics (same numerics): linear body pressure alone C1 -0.072 mm, +3.876 mm/m;
  // C2 -2.942 mm, +11.516 mm/m (-144 %, +1478 %); with the quadratic term C1 +0.005, +3.904;
  // C2 -2.423, +11.640 (-136.4 %, +1492 %); with d V_n / dt too: the figures above.
  // Those were without the outer flow; with it (2026-12-14, eighth session): C1 sinkage +1.346 mm, trim
  // -1.045 mm/m (+85.1 %, -1312 %: the sinkage is worse, C1's 0.7 mm being of the size of the +-0.6 mm the
  // planes' births swing it by; Tuck's F^2 scaling from C2 would give 0.9 mm); C2 +6.842 mm, -1.517 mm/m
  // (+2.6 %, -81.5 %): both now by the bow. With the layer's finite-depth modes added to Tuck's flow
  // (2026-12-15, ninth session; shallow_outer.hpp): C1 +1.345 mm, -1.045 mm/m (the same); C2 +6.852 mm,
  // -1.480 mm/m (+2.8 %, -77.1 %): at h/T 2 the modes are a small part. Guards at these plus a margin.
  for (const Committed& k : {Committed{"C1", 32.0, 90, 1320}, Committed{"C2", 20.0, 8, 87}}) {
    ShipCase c;
    ParamTable t;
    declareShipCase(t, c);
    t.loadFile(std::filesystem::path(SSFSRVM_SOURCE_DIR) / "assets/cases" / (std::string("dtc_mashcon_") + k.test + ".toml"));
    t.assign("data.dir=" + test::dataDir().string());
    t.assign("stations.count=10");
    t.assign("numerics.body_panels=40");
    t.assign("numerics.dt=0.08");
    t.assign("numerics.t_end=" + std::to_string(k.t_end));
    recordParameters(t, c);
    const auto out = std::filesystem::temp_directory_path() / (std::string("ssfsrvm_straight_dtc_") + k.test);
    std::filesystem::remove_all(out);
    {
      auto run = makeShipRun(c, out);
      while (!run->finished()) run->step();
    }
    const StraightRunComparison r = compareStraightRun(out, test::dataDir());
    ASSERT_TRUE(r.reference && r.measured) << k.test;
    EXPECT_EQ(r.reference->test, k.test);
    std::printf("%s computed %.1f-%.1f s: sinkage %+.3f mm (halves %+.3f %+.3f), trim %+.3f mm/m; measured %+.3f mm, "
                "%+.3f mm/m; error sinkage %+.1f %%, trim %+.1f %%\n",
                k.test, r.computed.t0, r.computed.t1, r.computed.sinkage_mm, r.computed.sinkage_first_half_mm,
                r.computed.sinkage_second_half_mm, r.computed.trim_mm_per_m, r.measured->sinkage_mm,
                r.measured->trim_mm_per_m, *r.sinkage_error_pct, *r.trim_error_pct);
    EXPECT_LT(std::abs(*r.sinkage_error_pct), k.sinkage_error) << k.test;
    EXPECT_LT(std::abs(*r.trim_error_pct), k.trim_error) << k.test;
  }
}
