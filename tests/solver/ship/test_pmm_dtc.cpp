// Seed 001 test D (DTC 1:89.11, pure sway, h/T 1.2, u 0.872 m/s, y_max 0.2 m, T 20 s) with inviscid
// flow planes, against the measured derivatives (seed 001 Table 4, EFD) and sinkage and trim (Table 6).
// The agreement is NOT there: the inviscid 2-D+t planes have no lift (no vortex shedding from the
// hull) and no longitudinal shallow-water flow (no squat). This test records the errors of the
// committed method and fails when any gets worse than the committed figure (issue 7): a regression
// guard, not a validation. Resolution as the shipped case but coarser (16 planes, 60 body panels,
// dt 0.04 s): a few CPU minutes (27 min wall on the shared machine). Measured (2026-12-14, with the
// body pressure's quadratic term and the deforming sections' d V_n / dt in phi_t: solver/section/
// README.md, "Squat"; error = (computed - measured) / |measured|): Y'v -0.0331 (+95.4 %), N'v -0.00915
// (+96.9 %), Y'vdot -0.0192 (-391 %), N'vdot +0.00296 (-97.3 %), sinkage' -1.00e-4 (+97.9 %: the sign
// of the measured -4.833e-3 now, 2 % of its size), trim' -0.0164 (-1223 %: against +1.464e-3, seed
// 001's Trim* -1.464e-3 in our sign, + bow down; pmm_reference.hpp says why. Until 2026-12-14 the
// paper's sign was compared as it is printed and this error read -1042 %). Before those two terms:
// Y'v -0.0334 (95.3 %), N'v -0.0121 (95.9 %), Y'vdot -0.0194 (394 %), N'vdot +0.0029 (97.4 %),
// sinkage' +1.20e-3 (125 %), trim' -0.0167 (1241 %): Y'v and N'v got worse by 0.1 and 1.0 points
// (inside their guards), the others better. Since 2026-12-14 the non-dimensional forms use seed
// 001's Lpp 3.984 m (pmm.lpp in the case file) instead of the mesh's waterline length 4.056 m; the
// loads are the same, the figures scale by (4.056 / 3.984)^k: Y'v -0.0343 (+95.2 %), N'v -0.00965
// (+96.8 %), Y'vdot -0.0203 (-407 %: its guard moved from 396 to 412 with the length, not the
// method), N'vdot +0.00318 (-97.1 %), sinkage' -1.02e-4 (+97.9 %), trim' unchanged.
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
    double measured, committed_error;  // |error| of the committed method, per cent, with a margin of ~5 points
  };
  const Figure figures[] = {{"Yv", *d->yv, 100},       {"Nv", *d->nv, 100},          {"Yvdot", *d->yvdot, 412},
                            {"Nvdot", *d->nvdot, 100}, {"sinkage", *d->sinkage, 103}, {"trim", *d->trim, 1228}};
  for (const auto& f : figures) {
    const double v = p[f.key].get<double>(), err = 100 * (v - f.measured) / std::abs(f.measured);
    std::printf("test D %-8s computed %+.5g measured %+.5g error %+.1f %%\n", f.key, v, f.measured, err);
    EXPECT_LT(std::abs(err), f.committed_error) << f.key;
  }
}
