// Seed 001 test D (DTC 1:89.11, pure sway, h/T 1.2, u 0.872 m/s, y_max 0.2 m, T 20 s) with inviscid
// flow planes, against the measured derivatives (seed 001 Table 4, EFD) and sinkage and trim (Table 6).
// Non-dimensional as seed 001's tables (forces over 0.5 rho u^2 Lpp T: analysis/pmm.hpp says why not
// its section 4.1's Lpp^2). This test records the errors of the committed method and fails when any
// gets worse than the committed figure (issue 7): a regression guard, not a validation. Resolution as
// the shipped case but coarser (16 planes, 60 body panels, dt 0.04 s): a few CPU minutes (14 min wall
// at load 7 on the shared machine). Measured (2026-12-14, eighth session, with the shallow-water outer
// flow matched to the planes: numerics.shallow_water_outer, solver/ship/shallow_outer.hpp; error =
// (computed - measured) / |measured|): Y'v -0.6912 (+3.4 %; the paper's RANS +8.3 %), N'v -0.2454
// (+17.5 %; RANS 16.4 %), N'vdot +0.0796 (-27.1 %; RANS 20.9 %), Y'vdot -0.5190 against +0.0066
// (-7963 %: the measured value is near zero at this speed, -0.1461 at 0.599 m/s; the strip theory's
// shallow-water sway added mass has no 3-D relief; RANS +0.0016), sinkage' -3.31e-3 (+31.5 %, against
// -4.833e-3), trim' +9.0e-5 (-93.9 %: by the bow as measured, +1.464e-3, a sixteenth of it; seed 001's
// Trim* -1.464e-3 in our sign, + bow down; pmm_reference.hpp says why). Without the outer flow (same
// session): Y'v -0.8387 (-17.2 %), N'v -0.2360 (+20.7 %), N'vdot +0.0776 (-28.9 %), Y'vdot -0.4952
// (-7603 %), sinkage' -1.02e-4 (+97.9 %), trim' -0.0164 (-1223 %, the planes' long waves lifting the
// bow). At test C's speed (0.599 m/s, the cheap numerics of test_pmm_trends_dtc) the planes gave Y'v
// -0.845 against -0.2186 without the outer flow: the measured derivative triples from 0.599 to 0.872
// m/s at h/T 1.2; so the agreement at D is not a validation. With the layer's finite-depth modes added to
// Tuck's flow (2026-12-15, ninth session; shallow_outer.hpp) every figure is the same to the printed digit
// but trim' +7.26e-5 (-95.0 %): at h/T 1.2 the modes are O((k h)^2). Until this session the section 4.1 form
// was compared (Y'v -0.0343, +95.2 %; the loads the same, the figures L / T = 24.44 times smaller); the
// guards below are the errors above plus ~5 points (Y'vdot: ~1 % of its size).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "solver/cases/pmm_reference.hpp"
#include "solver/cases/ship_case.hpp"
#include "support/data_dir.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::cases;

TEST(PmmDtc, TestDErrorsDoNotGrow) {
  SSFSRVM_REQUIRE_DATA(mesh, "hulls/DTC-scaled.stl.gz");
  ShipCase c;
  ParamTable t;
  declareShipCase(t, c);
  t.loadFile(std::filesystem::path(SSFSRVM_SOURCE_DIR) / "assets/cases/dtc_pmm_sway_D.toml");
  t.assign("data.dir=" + test::dataDir().string());
  t.assign("stations.count=16");
  t.assign("numerics.body_panels=60");
  t.assign("numerics.dt=0.04");
  recordParameters(t, c);
  const auto out = std::filesystem::temp_directory_path() / "ssfsrvm_pmm_dtc_D";
  std::filesystem::remove_all(out);
  {
    auto run = makeShipRun(c, out);
    while (!run->finished()) run->step();
  }
  std::ifstream in(out / "summary.json");
  const auto p = nlohmann::json::parse(in)["pmm"];
  ASSERT_FALSE(p.contains("error")) << p.dump();
  const PmmReference* d = matchPmmReference(1.2, 0.872, analysis::PmmMotion::PureSway);
  ASSERT_NE(d, nullptr);
  struct Figure {
    const char* key;
    double measured, committed_error;  // |error| of the committed method, per cent, with the margin above
  };
  const Figure figures[] = {{"Yv", *d->yv, 9},        {"Nv", *d->nv, 23},          {"Yvdot", *d->yvdot, 8050},
                            {"Nvdot", *d->nvdot, 32}, {"sinkage", *d->sinkage, 37}, {"trim", *d->trim, 99}};
  for (const auto& f : figures) {
    const double v = p[f.key].get<double>(), err = 100 * (v - f.measured) / std::abs(f.measured);
    std::printf("test D %-8s computed %+.5g measured %+.5g error %+.1f %%\n", f.key, v, f.measured, err);
    EXPECT_LT(std::abs(err), f.committed_error) << f.key;
  }
}
