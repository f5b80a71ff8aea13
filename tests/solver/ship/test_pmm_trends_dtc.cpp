// Seed 001's depth trends for the DTC in pure sway (tests D, E, F, G of its Table 5: u 0.872 m/s,
// h/T 1.2, 1.5, 3, 10): "the forces and moments all decreased as the UKC was increased ... the
// sinkage and trim also decreased" (its section 5; its Table 6 and Figure 16). Run through the
// matrix driver (runPmmMatrix, as `ssfsrvm pmm --matrix`) with cheap numerics that fit CI: 10
// planes, 40 body panels, dt 0.08 s, 40 s (the second 20 s period analysed). Test D at these
// numerics against the case-file-like 16 planes/60 panels/dt 0.04/60 s of test_pmm_dtc (in
// brackets; derivatives in this header in seed 001 section 4.1's L^2 form, the tables' form being
// L / T = 24.44 times them: analysis/pmm.hpp), with the quadratic body pressure and d V_n / dt: Y'v -0.0336 (-0.0331), N'v -0.00862
// (-0.00915), Y'vdot -0.0185 (-0.0192), N'vdot +0.00278 (+0.00296), sinkage' +6.3e-5 (-1.0e-4),
// trim' -0.0179 (-0.0164). Sinkage' is now a small residual (the linear and the two new terms
// nearly cancel) that these numerics do not resolve: it has the other sign at the finer ones.
// (Before the two terms: Y'v -0.0334 (-0.0334), N'v -0.0116 (-0.0121), Y'vdot -0.0189 (-0.0194),
// N'vdot +0.00275 (+0.0029), sinkage' +1.36e-3 (+1.20e-3), trim' -0.0181 (-0.0167).)
// The trends that hold are asserted; what does not is said so below and held as a guard: every
// value stays within 10 % of the committed one (a change of the method must be looked at).
// Cost: 4 x 500 steps, about 3.5 CPU minutes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "solver/cases/pmm_matrix.hpp"
#include "support/data_dir.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::cases;

TEST(PmmTrendsDtc, FiguresFallAsTheWaterDeepens) {
  SSFSRVM_REQUIRE_DATA(mesh, "hulls/DTC-scaled.stl.gz");
  PmmMatrixSpec spec;
  spec.case_file = std::filesystem::path(SSFSRVM_SOURCE_DIR) / "assets/cases/dtc_pmm_sway_D.toml";
  spec.sets = {"data.dir=" + test::dataDir().string(), "stations.count=10", "numerics.body_panels=40",
               "numerics.dt=0.08", "numerics.t_end=40"};
  spec.tests = {"D", "E", "F", "G"};
  spec.out = std::filesystem::temp_directory_path() / "ssfsrvm_pmm_trends_dtc";
  std::filesystem::remove_all(spec.out);
  std::ostringstream log;
  const auto rows = runPmmMatrix(spec, log);
  ASSERT_EQ(rows.size(), 4u);
  std::map<std::string, std::vector<double>> v;  // figure -> values at h/T 1.2, 1.5, 3, 10
  for (const auto& r : rows) {
    ASSERT_EQ(r.status, "finished") << r.condition.test;
    ASSERT_FALSE(r.computed.contains("error")) << r.computed.dump();
    for (const auto& [key, label] : pmmMatrixFigures()) v[key].push_back(r.computed[key].get<double>());
  }
  for (const auto& [key, label] : pmmMatrixFigures())
    std::printf("%-8s h/T 1.2 %+.5g  1.5 %+.5g  3 %+.5g  10 %+.5g\n", key.c_str(), v[key][0], v[key][1], v[key][2], v[key][3]);

  // Committed values (2026-12-14, eighth session, these numerics), h/T 1.2, 1.5, 3, 10: with the
  // body pressure's quadratic term, the deforming sections' d V_n / dt in phi_t (solver/section/README.md,
  // "Squat") and the shallow-water outer flow matched to the planes (numerics.shallow_water_outer,
  // solver/ship/shallow_outer.hpp), the derivatives in seed 001's tables' form (over 0.5 rho u L T,
  // analysis/pmm.hpp). Without the outer flow (same session): Yv -0.85067, -0.35947, -0.08367,
  // -0.035225; Yvdot -0.47698, -0.32298, -0.1762, -0.14197; Nv -0.22225, -0.1011, +0.0047631, +0.02784;
  // Nvdot +0.07289, +0.028131, +0.0025685, -0.0015933; sinkage +6.3992e-05, +0.0003391, +0.00027828,
  // -3.1043e-05; trim -0.01785, -0.016063, -0.012134, -0.0083148 (the planes' long waves lifting the bow).
  // (The values held before this session were of the 4.056 m waterline length, not rescaled when
  // pmm.lpp = 3.984 m came in: the 10 % band hid the (4.056 / 3.984)^k = 1.8-7.4 %.)
  // With the layer's finite-depth modes added to Tuck's depth-averaged flow (2026-12-15, ninth session;
  // shallow_outer.hpp; Tuck's alone, the eighth session's, in brackets where they differ): sinkage
  // -0.0031471, -0.0021391, -0.00088621, -0.00035709 (-0.00038204 at h/T 10); trim -0.001413, -0.0014203,
  // -0.0019532, -0.0029454 (-0.0013935, -0.0013919, -0.0018854, -0.0027411); the derivatives within 0.7 %.
  // At h/T 10 (h / L 0.41, where Tuck's flow does not hold) the modes take 7 % off the sinkage and add 7 %
  // to the trim: away from the paper's RANS (-0.49e-3, -0.79e-3): the planes' own deep-water error dominates.
  const std::map<std::string, std::vector<double>> committed = {
      {"Yv", {-0.70711, -0.30505, -0.079013, -0.036335}},
      {"Yvdot", {-0.50057, -0.32849, -0.17645, -0.14194}},
      {"Nv", {-0.23179, -0.10384, +0.0043838, +0.02788}},
      {"Nvdot", {+0.074972, +0.028191, +0.0024774, -0.0016298}},
      {"sinkage", {-0.0031471, -0.0021391, -0.00088621, -0.00035709}},
      {"trim", {-0.001413, -0.0014203, -0.0019532, -0.0029454}}};
  // Magnitudes fall from each depth to the next deeper one (seed 001): Yv, Yvdot, Nvdot and sinkage at
  // every step; Nv and trim NOT, which is left out of the trend check and held by the values: Nv changes
  // sign between h/T 1.5 and 3 (|N'v| 0.0044 at h/T 3 against 0.028 at 10), and trim' is flat from 1.2
  // to 1.5 (-1.41e-3 / -1.42e-3) and grows to -2.9e-3 at 10, by the stern (the paper's RANS: by the bow,
  // falling). Sinkage has the paper's sign and trend (its RANS: -4.86e-3, -3.01e-3, -1.14e-3, -0.49e-3
  // against -3.15e-3, -2.14e-3, -0.89e-3, -0.36e-3 here); N'vdot changes sign at h/T 10 (the paper gives
  // no value there). The values guard those.
  const std::set<std::pair<std::string, int>> not_falling = {{"Nv", 2}, {"trim", 0}, {"trim", 1}, {"trim", 2}};
  for (const char* key : {"Yv", "Yvdot", "Nv", "Nvdot", "sinkage", "trim"})
    for (int i = 0; i < 3; ++i) {
      if (not_falling.contains({key, i})) continue;
      EXPECT_GT(std::abs(v[key][i]), std::abs(v[key][i + 1])) << key << " between test " << rows[i].condition.test
                                                               << " and " << rows[i + 1].condition.test;
    }
  for (const auto& [key, values] : committed)
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(v[key][i], values[i], 0.10 * std::abs(values[i])) << key << " test " << rows[i].condition.test;
}
